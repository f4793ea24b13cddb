// The global collapse fit of the paper's Eq. 2: omega_paper = -(alpha/2) gdot, alpha = 1 - S^b,
// with one exponent b for every case (paper: b = 2.6, Fig. 4). Ceres minimises
//     sum over realisations, slices of rho( r_i(b)^2 ),   (rho: none, Huber or Cauchy)
// over b (collapse_model.h: the absolute, relative and log residuals, the effective variance of
// each slice from the omega, S and gdot errors, reweighted between solves). When any used slice
// lacks omega_err, every sigma is 1 and the errors come from the scatter.
//
// Units of information: each CaseProfile is one realisation (one run; replicas of a case share
// its `group`). Spheres (R = 1, S = 0 and alpha = 1 for every b) carry no information on b: their
// slices are left out of the fit's points, its degrees of freedom (dof = points - 1) and its
// resampling units, and reported instead by their slope k against 1/2 (sphere_rotation.h).
//
// Uncertainty, one method for the printed ± and the interval (ci_method):
//   jackknife-t (default)  the delete-one-realisation jackknife standard error se of b
//                          (stats/jackknife.h: each realisation left out in turn, b refitted),
//                          95% interval b ± t se with t the Student-t quantile on
//                          (realisations - 1) dof;
//   bootstrap-t            se = the standard deviation of b over a bootstrap that resamples
//                          realisations with replacement (stats/bootstrap.h), widened by
//                          sqrt(n/(n-1)); the same t interval;
//   covariance             fewer than two realisations carry information on b (or bootstrap with
//                          0 samples): b ± 1.96 x the Ceres error scaled by max(1, sqrt(chi2/dof)),
//                          with a note that the slices are then taken as independent;
//   fixed                  --fixed-b: evaluated, no interval.
// The printed ± (b_err) is the interval's half-width / 1.96, so that b ± 1.96 b_err is the
// interval. Resampling realisations carries every correlation inside a run (slices share the
// run's S and flow) and the scatter between runs that the stated errors leave out. Measured 95%
// coverage: tests/fit/test_collapse_coverage.cpp (400 synthetic campaigns shaped like the real
// ones). The Ceres covariance error is kept as a diagnostic (b_err_covariance, FullReport).
//
// Slices used: kinematic_ok and (by default) orientation_ok, not flagged by the drift test
// (CaseProfile::steady; unless keep_drifting; untested slices are kept and counted in a note), finite values, gdot > 0 and 0 <= S <= 1. The same slices are also fitted with
// two other hampering laws and compared by AIC (functional_forms.h).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/fit/case_profile.h"
#include "rodflow/fit/collapse_model.h"
#include "rodflow/fit/functional_forms.h"
#include "rodflow/fit/least_squares.h"
#include "rodflow/fit/sphere_rotation.h"
#include "rodflow/fit/types.h"

namespace rodflow::fit {

struct CollapseFitOptions {
  OrderParameter order_parameter = OrderParameter::kPlanar;
  bool allow_unlabelled_S = true;  // a case with one S column of unstated definition uses it
  LossKind loss = LossKind::kNone;
  double loss_scale = 1.0;  // in units of the normalised residual r
  ResidualKind residual = ResidualKind::kAbsolute;
  std::optional<double> fixed_b;  // evaluate at this b only (no fit, no interval)
  double initial_b = 2.6;         // the paper's value as the starting point
  double min_b = 1e-3;            // bounds keep S^b defined and finite
  double max_b = 100;
  bool require_orientation_ok = true;
  bool keep_drifting = false;  // use slices with steady_ok = 0 too
  bool spheres_have_zero_order = true;
  int max_reweighting_iterations = 30;
  double reweighting_tolerance = 1e-10;  // relative change of b
  CiMethod interval = CiMethod::kJackknifeT;  // jackknife-t or bootstrap-t
  int bootstrap_samples = 1000;  // bootstrap-t only; 0: the covariance interval
  // bootstrap-t: widen the bootstrap sd by sqrt(n/(n-1)), n = realisations (the bootstrap variance
  // of a mean over n units is (n-1)/n of the unbiased one).
  bool bootstrap_small_sample_correction = true;
  bool compare_forms = true;  // also fit (1 - S)^p and 1 - c S (functional_forms.h)
  std::uint64_t seed = 1;
  SolverSettings solver;
  bool IsValid(std::string* why) const;
};

// One slice as the collapse fit sees it (errors: 0 when unknown, omega_err NaN when unknown).
struct CollapsePoint {
  int case_index = 0;
  int slice = 0;
  bool sphere = false;  // R = 1: S = 0, no information on b
  double gdot = 0, gdot_err = 0, omega = 0, omega_err = 0, S = 0, S_err = 0;
};

struct CaseResidual {
  std::string name;
  int n_points = 0;
  double chi2 = 0;            // sum of r^2 over the case's slices
  double residual_rms = 0;    // sqrt(mean r^2): in sigma units (absolute, log) or of gdot/2 (relative)
  double residual_mean = 0;   // mean r: a case-level offset from the master curve
  double omega_rms = 0;       // sqrt(mean (omega - m)^2), in omega units
  double b_without = CaseProfile::kUnknown;  // jackknife-t: b refitted without this realisation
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
  double b_err = CaseProfile::kUnknown;  // the interval's half-width / 1.96 (the printed ±)
  double b_se = CaseProfile::kUnknown;   // the method's standard error (jackknife se, bootstrap sd)
  double t_quantile = CaseProfile::kUnknown;  // t (or 1.96 for covariance) of the interval
  int ci_dof = 0;                             // its degrees of freedom (realisations - 1)
  std::array<double, 2> ci95 = {CaseProfile::kUnknown, CaseProfile::kUnknown};
  std::optional<CiMethod> ci_method;  // unset when the fit failed
  double b_err_covariance = CaseProfile::kUnknown;         // Ceres (x chi2/dof when unweighted)
  double b_err_covariance_scaled = CaseProfile::kUnknown;  // x max(1, sqrt(chi2/dof)) when weighted
  double chi2 = CaseProfile::kUnknown;
  int dof = 0;
  double chi2_dof = CaseProfile::kUnknown;
  int n_cases = 0;         // case files given (spheres included)
  int n_realisations = 0;  // realisations with slices in the fit (the resampling units)
  int n_groups = 0;        // distinct groups among them
  int n_points = 0;        // slices in the fit of b (spheres not counted)
  int n_sphere_points = 0;
  int n_excluded = 0;  // slices left out (flags, drift, non-finite, gdot <= 0, S outside [0,1], log domain)
  int n_drifting = 0;  // of which for steady_ok = 0 alone
  int reweighting_iterations = 0;
  int bootstrap_requested = 0;
  int bootstrap_used = 0;  // samples whose fit converged inside the bounds
  double bootstrap_mean = CaseProfile::kUnknown;
  double bootstrap_sd = CaseProfile::kUnknown;
  std::vector<CaseResidual> cases;
  SphereRotation spheres;
  FormComparison forms;  // empty unless compare_forms and the fit converged
  std::vector<std::string> notes;

  // "b = 2.61 ± 0.05 (95% CI 2.50–2.72, jackknife-t over 12 realisations), chi2/dof 1.3,
  //  143 points in 12 realisations of 4 cases"
  std::string BriefReport() const;
  // Several lines: options, estimate, the interval's method, the covariance diagnostic,
  // per-realisation residuals and leave-one-out b, spheres, functional forms, notes.
  std::string FullReport() const;
};

// The slices the fit uses, in case order (sphere slices flagged), excluded counts the rest,
// drifting those left out for steady_ok = 0 alone; notes says why in words.
std::vector<CollapsePoint> collapse_points(const std::vector<CaseProfile>& cases, const CollapseFitOptions& options,
                                           int* excluded, std::vector<std::string>* notes, int* drifting = nullptr);

// The model settings of the options (form: power, the paper's Eq. 2).
ModelSettings model_settings(const CollapseFitOptions& options);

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
// The decimals format_value_error uses for this error.
int decimals_for(double error);

}  // namespace rodflow::fit
