// The order transient against strain (transient.h).
#include "rodflow/analysis/transient.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rodflow::analysis {

void TransientOrder::accumulate(double time, double height, const OrientationMoments& all) {
  series_.time.push_back(time);
  series_.height.push_back(height);
  series_.S_planar.push_back(all.S_planar());
  series_.S_director3d.push_back(all.S_director3d());
  series_.S_qtensor.push_back(all.S_qtensor());
  series_.S.push_back(all.S(order_));
}

Transient TransientOrder::reduce(double shear_start, double drive_velocity, std::span<const double> gdot,
                                 std::span<const int> usable) const {
  Transient t = series_;
  double gmin = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < gdot.size(); ++k)
    if (usable[k] && std::isfinite(gdot[k])) gmin = std::min(gmin, gdot[k]);
  if (!std::isfinite(gmin)) gmin = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < t.time.size(); ++i) {
    const double dt = t.time[i] - shear_start;
    t.gamma_g.push_back(std::abs(drive_velocity) * dt / t.height[i]);
    t.gamma_min.push_back(gmin * dt);
  }
  return t;
}

}  // namespace rodflow::analysis
