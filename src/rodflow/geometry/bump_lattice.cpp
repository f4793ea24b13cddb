#include "rodflow/geometry/bump_lattice.h"

#include <cmath>
#include <string>

#include "rodflow/common/error.h"

namespace rodflow::geometry {

BumpLattice make_bump_lattice(double lx, double ly, bool periodic_y) {
  BumpLattice b;
  const double periods = lx / kBumpSpacing;
  b.per_row = static_cast<int>(std::lround(periods));
  if (b.per_row < 1 || std::abs(periods - b.per_row) > 1e-6)
    throw UsageError("bumpy wall: Lx = " + std::to_string(lx) + " is not a whole number of 1.5 d lattice periods");
  double y0 = 0.0;
  if (periodic_y) {
    const double rows = ly / kBumpRowSpacing;
    b.rows = static_cast<int>(std::lround(rows));
    if (b.rows < 2 || b.rows % 2 != 0 || std::abs(rows - b.rows) > 1e-6)
      throw UsageError("bumpy wall: periodic Ly = " + std::to_string(ly) + " is not an even number of lattice rows (" +
                       std::to_string(kBumpRowSpacing) + " d apart)");
    y0 = 0.5 * kBumpRowSpacing;
  } else {
    b.rows = static_cast<int>(std::floor(ly / kBumpRowSpacing + 1e-9));
    if (b.rows < 1) throw UsageError("bumpy wall: Ly = " + std::to_string(ly) + " holds no lattice row");
    y0 = 0.5 * (ly - (b.rows - 1) * kBumpRowSpacing);
  }
  for (int j = 0; j < b.rows; ++j)
    for (int i = 0; i < b.per_row; ++i) {
      b.x.push_back((i + 0.5 * (j % 2)) * kBumpSpacing);
      b.y.push_back(y0 + j * kBumpRowSpacing);
    }
  return b;
}

}  // namespace rodflow::geometry
