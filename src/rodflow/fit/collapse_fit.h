// The global collapse fit of the paper's Eq. 2: omega_paper = -(alpha/2) gdot, alpha = 1 - S^b,
// with one exponent b for every case (paper: b = 2.6, Fig. 4). Ceres minimises
//     sum over cases, slices of rho( r_i(b)^2 ),   (rho: none, Huber or Cauchy)
// over b with automatic derivatives (least_squares.h), where r_i is one of
//   absolute  r = (omega_i + (1 - S_i^b) gdot_i / 2) / sigma_i                 (the default)
//   relative  r = (omega_i + (1 - S_i^b) gdot_i / 2) / (gdot_i / 2)  — the residual of the
//             collapsed data -2 omega/gdot against alpha, every slice weighted alike (slice
//             errors unused; the covariance is scaled by chi2/dof)
//   log       r = (ln(-omega_i) - ln((1 - S_i^b) gdot_i / 2)) / sigma_ln,i — Fig. 4's log-log
//             inset; slices with omega_i >= 0 or S_i >= 1 are left out
// with the slice variance propagated from the omega, S and gdot errors through the model m:
//     sigma_i^2 = omega_err^2 + (dm/dS S_err)^2 + (dm/dgdot gdot_err)^2,
//     dm/dS = b S^(b-1) gdot / 2,  dm/dgdot = -(1 - S^b) / 2,
//     sigma_ln,i^2 = (omega_err/omega)^2 + ((dm/dS S_err)^2 + (dm/dgdot gdot_err)^2) / m^2.
// b-dependence of sigma: sigma is held fixed during each Ceres solve and re-evaluated at the new
// b between solves, until b changes by less than reweighting_tolerance (iteratively reweighted,
// Orear's effective variance). Letting autodiff see sigma(b) would reward a b that inflates the
// errors. When any used slice lacks omega_err, every sigma is 1 and the errors come from the
// scatter (covariance times chi2/dof).
//
// Uncertainty: b_err from the Ceres covariance at the solution; a 95% percentile interval from a
// bootstrap (stats/bootstrap.h) that resamples whole cases with replacement (slices within a case are correlated
// through the case's S and flow; with a single case it resamples slices and says so), widened
// about b by sqrt(n/(n-1)) for n resampled units (bootstrap_small_sample_correction); chi2/dof
// with dof = points - 1; per-case residual RMS. fixed_b evaluates the same quantities at a given
// b without fitting. Slices used: kinematic_ok and (by default) orientation_ok, finite values,
// gdot > 0 and 0 <= S <= 1; cases with R = 1 take S = 0 (spheres: the paper's alpha = 1).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/fit/case_profile.h"
#include "rodflow/fit/least_squares.h"
#include "rodflow/fit/types.h"

namespace rodflow::fit {

struct CollapseFitOptions {
  OrderParameter order_parameter = OrderParameter::kPlanar;
  bool allow_unlabelled_S = true;  // a case with one S column of unstated definition uses it
  LossKind loss = LossKind::kNone;
  double loss_scale = 1.0;  // in units of the normalised residual r
  ResidualKind residual = ResidualKind::kAbsolute;
  std::optional<double> fixed_b;  // evaluate at this b only (no fit, no bootstrap)
  double initial_b = 2.6;         // the paper's value as the starting point
  double min_b = 1e-3;            // bounds keep S^b defined and finite
  double max_b = 100;
  bool require_orientation_ok = true;
  bool spheres_have_zero_order = true;
  int max_reweighting_iterations = 30;
  double reweighting_tolerance = 1e-10;  // relative change of b
  int bootstrap_samples = 1000;          // 0: no bootstrap (the interval is b +- 1.96 b_err)
  // Widen the percentile interval about b by sqrt(n/(n-1)), n = resampled units: the bootstrap
  // variance of a mean over n units is (n-1)/n of the unbiased one, which matters for a handful
  // of cases. Measured 95% coverage over 100 synthetic sets of 6 cases: 87% without, 89% with it
  // (b +- 1.96 b_err: 96%); few cases make any case bootstrap imprecise (test_collapse_fit.cpp).
  bool bootstrap_small_sample_correction = true;
  std::uint64_t seed = 1;
  SolverSettings solver;
  bool IsValid(std::string* why) const;
};

// One slice as the collapse fit sees it (errors: 0 when unknown, omega_err NaN when unknown).
struct CollapsePoint {
  int case_index = 0;
  int slice = 0;
  double gdot = 0, gdot_err = 0, omega = 0, omega_err = 0, S = 0, S_err = 0;
};

struct CaseResidual {
  std::string name;
  int n_points = 0;
  double chi2 = 0;            // sum of r^2 over the case's slices
  double residual_rms = 0;    // sqrt(mean r^2): in sigma units (absolute, log) or of gdot/2 (relative)
  double residual_mean = 0;   // mean r: a case-level offset from the master curve
  double omega_rms = 0;       // sqrt(mean (omega - m)^2), in omega units
};

struct CollapseFitSummary {
  bool ok = false;
  std::string message;      // why not ok, or Ceres's termination message
  std::string full_report;  // Ceres's FullReport of the last solve ("" for fixed b)
  OrderParameter order_parameter = OrderParameter::kPlanar;
  ResidualKind residual = ResidualKind::kAbsolute;
  LossKind loss = LossKind::kNone;
  bool fixed = false;
  bool weighted = false;  // slice errors used
  double b = CaseProfile::kUnknown;
  double b_err = CaseProfile::kUnknown;         // Ceres covariance (scaled by chi2/dof when unweighted)
  double b_err_scaled = CaseProfile::kUnknown;  // b_err * max(1, sqrt(chi2/dof))
  std::array<double, 2> ci95 = {CaseProfile::kUnknown, CaseProfile::kUnknown};
  std::optional<CiMethod> ci_method;  // unset when the fit failed
  double chi2 = CaseProfile::kUnknown;
  int dof = 0;
  double chi2_dof = CaseProfile::kUnknown;
  int n_cases = 0;
  int n_points = 0;
  int n_excluded = 0;  // slices left out (flags, non-finite, gdot <= 0, S outside [0,1], log domain)
  int reweighting_iterations = 0;
  int bootstrap_requested = 0;
  int bootstrap_used = 0;  // samples whose fit converged inside the bounds
  double bootstrap_mean = CaseProfile::kUnknown;
  double bootstrap_sd = CaseProfile::kUnknown;
  std::vector<CaseResidual> cases;
  std::vector<std::string> notes;

  // "b = 2.61 ± 0.05 (95% CI 2.50–2.72), chi2/dof 1.3, 12 cases, 143 points"
  std::string BriefReport() const;
  // Several lines: options, estimate and both error measures, bootstrap, per-case residuals, notes.
  std::string FullReport() const;
};

// The slices the fit uses, in case order; excluded counts the rest, notes says why in words.
std::vector<CollapsePoint> collapse_points(const std::vector<CaseProfile>& cases, const CollapseFitOptions& options,
                                           int* excluded, std::vector<std::string>* notes);

class CollapseFit {
 public:
  // Throws UsageError when !options.IsValid().
  explicit CollapseFit(CollapseFitOptions options);
  // Throws DataError when a case has no S for the chosen definition; returns ok = false when
  // fewer than two slices qualify or Ceres fails.
  CollapseFitSummary compute(const std::vector<CaseProfile>& cases) const;
  const CollapseFitOptions& options() const { return options_; }

 private:
  CollapseFitOptions options_;
};

// b for the chosen definition first, then for each other definition that every case carries.
std::vector<CollapseFitSummary> fit_by_definition(const std::vector<CaseProfile>& cases,
                                                  const CollapseFitOptions& options);

// Formats value +- error with the error's two leading digits when they start with 1 or 2,
// one otherwise ("2.61 ± 0.05", "2.612 ± 0.023"). Used by BriefReport and the report.
std::string format_value_error(double value, double error);

}  // namespace rodflow::fit
