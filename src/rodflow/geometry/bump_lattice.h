// Bumpy walls (paper Sec. II): fixed spheres of diameter d on a triangular lattice of spacing
// 1.5 d in the xy plane. Rows run along x, 1.5 d * sqrt(3)/2 apart in y, odd rows shifted by
// half a spacing. Lx must hold whole periods (the scene rounds it). With sidewalls the rows are
// centred between y = 0 and Ly (floor(Ly / row spacing) rows); with periodic y, Ly must hold an
// even number of rows and the rows sit at (j + 1/2) row spacings.
#pragma once
#include <vector>

namespace rodflow::geometry {

inline constexpr double kBumpSpacing = 1.5;
inline constexpr double kBumpRowSpacing = 1.5 * 0.86602540378443864676;

struct BumpLattice {
  std::vector<double> x, y;  // sphere centres (z is the wall's)
  int per_row = 0;
  int rows = 0;
};

// Throws UsageError when lx is not a whole number of spacings, or (periodic_y) ly not an even
// number of rows (within 1e-6 d).
BumpLattice make_bump_lattice(double lx, double ly, bool periodic_y);

}  // namespace rodflow::geometry
