// Per-case weighted slope through the origin (case_fit.h).
#include "rodflow/fit/case_fit.h"

#include <cmath>

#include "rodflow/fit/linear_fit.h"

namespace rodflow::fit {

bool CaseFitOptions::IsValid(std::string* why) const {
  if (max_iterations < 1) {
    *why = "case fit: max_iterations must be at least 1";
    return false;
  }
  if (!(tolerance > 0)) {
    *why = "case fit: tolerance must be positive";
    return false;
  }
  return true;
}

CaseFitSummary fit_case_slope(const CaseProfile& c, const CaseFitOptions& options) {
  CaseFitSummary s;
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.kinematic(i) && std::isfinite(c.gdot[i]) && std::isfinite(c.omega_paper[i])) used.push_back(i);
  s.n_points = static_cast<int>(used.size());
  if (used.size() < 2) {
    s.message = c.source + ": " + std::to_string(used.size()) + " kinematic-ok slice(s); the slope needs at least 2";
    return s;
  }
  const std::size_t n = used.size();
  s.weighted = !c.omega_err.empty();
  for (std::size_t i : used) s.weighted = s.weighted && std::isfinite(c.omega_err[i]) && c.omega_err[i] > 0;
  const bool gdot_errors = s.weighted && options.use_gdot_errors && !c.gdot_err.empty();

  Eigen::MatrixXd X(static_cast<Eigen::Index>(n), 1);
  std::vector<double> y(n), w(n, 1.0);
  for (std::size_t r = 0; r < n; ++r) {
    X(static_cast<Eigen::Index>(r), 0) = -c.gdot[used[r]];
    y[r] = c.omega_paper[used[r]];
  }
  LinearFitResult fit;
  double k_previous = 0;
  for (int it = 0; it < options.max_iterations; ++it) {
    for (std::size_t r = 0; r < n && s.weighted; ++r) {
      const std::size_t i = used[r];
      double var = c.omega_err[i] * c.omega_err[i];
      if (gdot_errors && std::isfinite(c.gdot_err[i])) var += k_previous * k_previous * c.gdot_err[i] * c.gdot_err[i];
      w[r] = 1.0 / var;
    }
    fit = weighted_linear_fit(X, y, w);
    s.iterations = it + 1;
    const double k = fit.coefficients(0);
    const bool done = !gdot_errors || (it > 0 && std::abs(k - k_previous) <= options.tolerance * (1 + std::abs(k)));
    k_previous = k;
    if (done) break;
  }
  s.k = fit.coefficients(0);
  s.chi2 = fit.chi2;
  s.chi2_dof = fit.residual_variance();
  s.k_err = fit.standard_error(0, /*scale_by_residuals=*/!s.weighted);
  s.k_err_scaled = s.weighted ? s.k_err * std::max(1.0, std::sqrt(s.chi2_dof)) : s.k_err;
  s.ok = std::isfinite(s.k);
  if (!s.ok) s.message = c.source + ": the slope fit did not give a finite k";
  return s;
}

ImpliedOrder implied_order(double k, double k_err, double b) {
  ImpliedOrder o;
  if (!std::isfinite(k) || !(b > 0)) return o;
  const double one_minus_alpha = 1 - 2 * k;
  if (one_minus_alpha <= 0) return {0.0, 0.0};
  if (one_minus_alpha >= 1) return {1.0, 0.0};
  o.S = std::pow(one_minus_alpha, 1 / b);
  // dS/dk = -(2/b) (1 - 2k)^(1/b - 1)
  o.S_err = std::isfinite(k_err) ? (2 / b) * std::pow(one_minus_alpha, 1 / b - 1) * k_err : CaseProfile::kUnknown;
  return o;
}

}  // namespace rodflow::fit
