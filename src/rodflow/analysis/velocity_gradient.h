// The shear rate dv_x/dz per slice by the two methods that work on the slice means (the third,
// the in-slice least-squares slope, comes with slice_profiles.h), with block errors over the shared
// series (derivatives.h for the methods):
//   central  central differences of the slice means v over the slices' mean heights;
//   spline   the derivative of a smoothing spline through them, lambda fixed by the fit to the
//            whole window (weights 1/v_err^2) and kept for every block.
// Then the chosen one gives dvdz, gdot = |dv_x/dz| and omega_paper (mirror.h), and the strain
// criterion (strain_criterion.h) gives kinematic_ok and orientation_ok (paper Sec. II).
#pragma once
#include "rodflow/analysis/case_result.h"
#include "rodflow/analysis/slice_profiles.h"

namespace rodflow::analysis {

class VelocityGradient {
 public:
  // Fills dvdz_central(_err) and dvdz_spline(_err); needs z_mean, v and v_err (SliceProfiles).
  static void reduce(const SliceSeries& s, Profiles* profiles, CaseSetup* setup);
};

// The chosen method's dv_x/dz per slice of one record of sums (the spline with the weights and
// smoothing of the whole-window fit, from profiles' z_mean, v and v_err; NaN everywhere with
// fewer than 3 usable slices). The estimator keeps copies of what it needs.
Estimator dvdz_estimator(const SliceSeries& s, const Profiles& profiles, DerivativeMethod method);

// dvdz, gdot, omega_paper, strain, kinematic_ok, orientation_ok, theta_bar mirrored, S and
// talbot_rate from the chosen derivative and order parameter. The strain thresholds used (the
// options', else automatic: strain_criterion.h), the largest local strain and a notice per
// threshold that leaves slices with data out go to *setup.
void apply_derivative_and_criteria(const AnalysisOptions& options, CaseSetup* setup, std::span<const int> usable,
                                   Profiles* profiles);

}  // namespace rodflow::analysis
