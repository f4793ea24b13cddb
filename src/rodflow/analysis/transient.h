// The transient of the order (paper Fig. 5a inset, App. B Fig. 10c): S of all bulk bodies per
// driven frame (the three definitions of orientation.h, paper Eq. 1) against the global strain
// gamma_g = |V| (t - t_shear) / L_z (L_z: top wall minus bottom reference, or the highest body
// + d/2) and the minimum local strain gamma_min = min_k(gdot_k) (t - t_shear). Accumulate /
// reduce / reset.
#pragma once
#include <span>

#include "rodflow/analysis/case_result.h"
#include "rodflow/analysis/orientation.h"

namespace rodflow::analysis {

class TransientOrder {
 public:
  explicit TransientOrder(OrderParameter order = OrderParameter::kPlanar) : order_(order) {}
  // One driven frame: its time, the cell height L_z and the moments of every bulk body.
  void accumulate(double time, double height, const OrientationMoments& all);
  // gamma_g from the drive velocity V; gamma_min from the smallest gdot of the usable slices.
  Transient reduce(double shear_start, double drive_velocity, std::span<const double> gdot,
                   std::span<const int> usable) const;
  void reset() { series_ = Transient{}; }

 private:
  OrderParameter order_;
  Transient series_;
};

}  // namespace rodflow::analysis
