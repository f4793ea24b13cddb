// The local-strain criterion of the paper (Sec. II, App. B): a slice's averages are used only once
// the slice itself has been sheared enough by the start of the averaging window. With the local
// strain gamma_k = gdot_k (t_window - t_shear), a slice counts for the kinematics (v, omega, the
// slope k) once gamma_k >= strain_kinematic (paper: 5) and for the orientation (S, theta_bar,
// pdf(theta)) once gamma_k >= strain_orientation (paper: 10). A threshold of 0 accepts every
// slice with data.
//
// Automatic thresholds (an option left unset): the paper's value when at least one slice with data
// reaches it; otherwise, in a run too short for it, kAutoStrainFraction of the largest local
// strain of the run, so that the most-sheared slices (the shear band) are used and the analysis
// says so (excluded_slices_notice). Automatic orientation thresholds are never below the
// kinematic one. The analysis file records the thresholds used and how each was chosen.
#pragma once
#include <algorithm>
#include <optional>
#include <span>
#include <string>

#include "rodflow/analysis/analysis_options.h"

namespace rodflow::analysis {

inline constexpr double kPaperStrainKinematic = 5.0;     // paper Sec. II
inline constexpr double kPaperStrainOrientation = 10.0;  // paper Sec. II, App. B
// Automatic thresholds of a short run: this fraction of its largest local strain, i.e. the slices
// sheared at least half as much as the most-sheared one.
inline constexpr double kAutoStrainFraction = 0.5;

// The time the slices have been sheared when the window starts (0 when it starts earlier).
inline double shear_duration(double window_start, double shear_start) { return std::max(0.0, window_start - shear_start); }

// gamma_k = gdot_k * duration.
inline double local_strain(double gdot, double duration) { return gdot * duration; }

// A slice with data whose strain reached the threshold.
inline bool strain_reached(bool has_data, double strain, double threshold) { return has_data && strain >= threshold; }

struct StrainThreshold {
  double value = 0.0;
  StrainThresholdSource source = StrainThresholdSource::kOption;
  bool raised = false;  // an automatic orientation threshold raised to the kinematic one
};

// The given threshold, else the paper's when max_strain reaches it, else kAutoStrainFraction x
// max_strain (0 when no slice has data).
StrainThreshold resolve_strain_threshold(std::optional<double> given, double paper, double max_strain);

// One line for the slices with data (has_data[k]) that a threshold leaves out, "" when none: how
// the threshold was chosen, how many slices it admits, and for each left-out slice its height,
// the local strain it reached and the option value that admits it, e.g.
//   "kinematic strain threshold 0.42 (auto: no slice reached the paper's 5; half the largest local
//    strain 0.84): admits 2 of 11 slices with data; below it: z = 5 d at strain 0.31
//    (--strain-kinematic 0.31 admits it), z = 7 d at 0.12 (--strain-kinematic 0.12), ..."
// which: "kinematic" | "orientation"; option: "--strain-kinematic" | "--strain-orientation".
std::string excluded_slices_notice(const std::string& which, const std::string& option, const StrainThreshold& threshold,
                                   double paper, double max_strain, std::span<const double> z,
                                   std::span<const double> strain, std::span<const int> has_data);

}  // namespace rodflow::analysis
