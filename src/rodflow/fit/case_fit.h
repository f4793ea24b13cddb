// Per-case slope of the paper's Eq. 2: omega_paper = -k gdot, a straight line through the origin
// fitted over the case's kinematic-ok slices with GSL (linear_fit.h, the column -gdot), weighted
// by the slice errors. Eq. 2 reads omega = -(alpha/2) gdot, so alpha = 2k, and alpha = 1 - S^b
// gives the order parameter the slope implies, S = (1 - 2k)^(1/b).
//
// Weights: sigma_i^2 = omega_err_i^2 + k^2 gdot_err_i^2 (the effective variance of a line through
// the origin with errors in both coordinates); k enters sigma, so the fit is repeated with the
// latest k until k stops changing (Orear, Am. J. Phys. 50 (1982) 912). When any used slice has
// no usable omega_err (absent, NaN or 0) the case is fitted unweighted and k_err comes from the
// scatter (covariance times chi2/dof).
#pragma once
#include <string>

#include "rodflow/fit/case_profile.h"

namespace rodflow::fit {

struct CaseFitOptions {
  bool use_gdot_errors = true;  // include k^2 gdot_err^2 in the slice variance
  int max_iterations = 50;      // effective-variance iterations
  double tolerance = 1e-12;     // relative change of k that stops them
  bool IsValid(std::string* why) const;
};

struct CaseFitSummary {
  bool ok = false;
  std::string message;  // why not ok, or "" when ok
  int n_points = 0;     // slices used (kinematic_ok, finite gdot and omega)
  bool weighted = false;
  double k = CaseProfile::kUnknown;
  double k_err = CaseProfile::kUnknown;         // from the stated errors (or the scatter when unweighted)
  double k_err_scaled = CaseProfile::kUnknown;  // k_err * max(1, sqrt(chi2/dof)) (Birge ratio)
  double chi2 = CaseProfile::kUnknown;
  double chi2_dof = CaseProfile::kUnknown;
  int iterations = 0;
  double alpha() const { return 2 * k; }
  double alpha_err() const { return 2 * k_err; }
};

// Fits one case. Returns ok = false (with a message) when fewer than two slices qualify.
CaseFitSummary fit_case_slope(const CaseProfile& profile, const CaseFitOptions& options = {});

// The order parameter implied by alpha = 2k through alpha = 1 - S^b (paper Eq. 2):
// S = (1 - alpha)^(1/b), clamped to [0, 1] (alpha >= 1 gives 0: no hampering; alpha <= 0 gives 1),
// with its error propagated linearly from k_err (0 where clamped).
struct ImpliedOrder {
  double S = CaseProfile::kUnknown;
  double S_err = CaseProfile::kUnknown;
};
ImpliedOrder implied_order(double k, double k_err, double b);

}  // namespace rodflow::fit
