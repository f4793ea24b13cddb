// Orientation statistics over the shared block series (paper Sec. III, Figs. 3 and 5):
//   GlobalOrientation    S (paper Eq. 1; the three definitions of orientation.h), theta_bar and
//                        S2D of every body of the orientation_ok slices under one director,
//                        each slice mirrored where dv_x/dz > 0 (mirror.h); Jeffery's orbit
//                        average and Talbot et al.'s rate (theory.h) at that order.
//   OrientationHistogram pdf(theta) over the orientation_ok slices (mirrored per slice) and
//                        omega_theta(theta) = bin average of omega_paper / gdot(z_p), z_p the
//                        body's slice; Jeffery's omega/gdot at the bin centres.
// Both with block-averaged errors (block_average.h).
#pragma once
#include "rodflow/analysis/case_result.h"
#include "rodflow/analysis/slice_profiles.h"

namespace rodflow::analysis {

class GlobalOrientation {
 public:
  // Needs orientation_ok and dvdz of the profiles.
  static void reduce(const SliceSeries& s, const Profiles& profiles, OrderParameter order, double aspect_ratio,
                     GlobalResult* global);
};

class OrientationHistogram {
 public:
  // The body's count and omega_y into its theta bin (theta_axis over (-90, 90]).
  static void accumulate(std::span<double> slice_sums, double theta, double wy, const UniformAxis& theta_axis);
  // Needs orientation_ok, gdot and dvdz of the profiles.
  static void reduce(const SliceSeries& s, const Profiles& profiles, const UniformAxis& theta_axis, double aspect_ratio,
                     OrientationResult* orientation);
};

}  // namespace rodflow::analysis
