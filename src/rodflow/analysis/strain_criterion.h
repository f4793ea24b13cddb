// The local-strain criterion of the paper (Sec. II, App. B): a slice's averages are used only once
// the slice itself has been sheared enough by the start of the averaging window. With the local
// strain gamma_k = gdot_k (t_window - t_shear), a slice counts for the kinematics (v, omega, the
// slope k) once gamma_k >= strain_kinematic (paper: 5) and for the orientation (S, theta_bar,
// pdf(theta)) once gamma_k >= strain_orientation (paper: 10). A threshold of 0 accepts every
// slice with data.
#pragma once
#include <algorithm>

namespace rodflow::analysis {

// The time the slices have been sheared when the window starts (0 when it starts earlier).
inline double shear_duration(double window_start, double shear_start) { return std::max(0.0, window_start - shear_start); }

// gamma_k = gdot_k * duration.
inline double local_strain(double gdot, double duration) { return gdot * duration; }

// A slice with data whose strain reached the threshold.
inline bool strain_reached(bool has_data, double strain, double threshold) { return has_data && strain >= threshold; }

}  // namespace rodflow::analysis
