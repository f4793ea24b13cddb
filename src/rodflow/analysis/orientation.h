// Orientation statistics of rods in the xz (shear) plane: the long-axis angle theta, its axial
// (circular, period 180 deg) mean theta_bar and the nematic order S with three definitions.
//
// Conventions (docs/conventions.md; paper Sec. II, Eq. 1):
//   - u = R(q) e_x: the body x axis (the rod axis, geometry/clump_template.h) rotated by the unit
//     body-to-space quaternion q = (w, x, y, z), scalar first.
//   - theta = atan2(u_z, u_x), counter-clockwise positive with x to the right and z up, folded
//     into (-90, 90] deg. Reports mirror it (theta -> -theta, i.e. u_z -> -u_z) when dv_x/dz > 0.
//   - theta_bar = 0.5 atan2(sum sin 2theta, sum cos 2theta) (axial mean of axial data; Mardia &
//     Jupp, Directional Statistics, Wiley 2000, Sec. 9.3), folded into (-90, 90].
//   - planar S (paper Eq. 1 read literally, theta_p = theta - theta_bar): (1/2N) sum(3cos^2 theta_p - 1)
//     = (1 + 3 S2D) / 4 with S2D = |<exp(2i theta)>|; 0.25 for a random medium.
//   - director3d S: theta_p the 3D angle between u and n = (cos theta_bar, 0, sin theta_bar):
//     S = (3 <(u.n)^2> - 1)/2; 0 for isotropic 3D axes.
//   - qtensor S: the largest eigenvalue of Q = (3<u u> - I)/2 (de Gennes & Prost, The Physics of
//     Liquid Crystals, 1993, Sec. 2.1); 0 for isotropic axes, biased up by ~1/sqrt(N).
// All three are computed from additive sums (OrientationMoments), so they can be accumulated
// frame by frame, per slice, per time block, and mirrored after the fact.
#pragma once
#include <array>
#include <span>
#include <string>

#include "rodflow/analysis/order_parameter.h"

namespace rodflow::analysis {

inline constexpr double kRadToDeg = 57.295779513082320876798;

// u = R(q) e_x for q = (w, x, y, z); q need not be exactly unit (it is normalised).
std::array<double, 3> long_axis(std::span<const double, 4> q);
// atan2(u_z, u_x) in degrees folded into (-90, 90].
double theta_deg(const std::array<double, 3>& u);
// Folds an axial angle in degrees into (-90, 90].
double fold_axial_deg(double theta);

// Additive sums over a set of unit axes: count, sum cos 2theta, sum sin 2theta (theta the xz
// projection angle) and the six second moments sum u_i u_j (xx, yy, zz, xy, xz, yz).
struct OrientationMoments {
  double n = 0.0;
  double c2 = 0.0;
  double s2 = 0.0;
  std::array<double, 6> uu{};

  void add(const std::array<double, 3>& u);
  void merge(const OrientationMoments& o);
  // The moments of the mirrored set (theta -> -theta, u_z -> -u_z).
  OrientationMoments mirrored() const;

  // S2D = |<exp 2i theta>| (Talbot et al. 2024's 2D order); NaN when empty.
  double s2d() const;
  // theta_bar in degrees, (-90, 90]; NaN when empty.
  double theta_bar_deg() const;
  double S(OrderParameter d) const;
  double S_planar() const;
  double S_director3d() const;
  double S_qtensor() const;
};

}  // namespace rodflow::analysis
