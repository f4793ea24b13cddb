// Weighted linear least squares through GSL's general linear fit (gsl_multifit_wlinear, SVD
// with column balancing): minimise sum_i w_i (y_i - sum_j X_ij c_j)^2.
//
// This is the one linear path of the fit module: the per-case slope of the paper's Eq. 2 data,
// omega_paper = -k gdot (case_fit.h), is this fit with the single column X_i0 = -gdot_i, and the
// NIST StRD Norris test (tests/fit/test_linear_fit.cpp) fits y = b0 + b1 x through it.
//
// Errors: covariance = (X^T W X)^{-1}. With weights w_i = 1/sigma_i^2 from known errors it is
// the covariance of c; with unit weights (unknown errors) multiply it by the residual variance
// s^2 = chi2/dof, which is what standard_error(j, true) does (the NIST convention).
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace rodflow::fit {

struct LinearFitResult {
  Eigen::VectorXd coefficients;
  Eigen::MatrixXd covariance;  // (X^T W X)^{-1}
  double chi2 = 0;             // sum w_i r_i^2 at the solution
  int n = 0;                   // points
  int dof = 0;                 // n - p
  int rank = 0;                // effective rank GSL used (p when well conditioned)

  double residual_variance() const { return dof > 0 ? chi2 / dof : 0.0; }
  // sqrt(covariance(j, j)), times sqrt(chi2/dof) when scale_by_residuals.
  double standard_error(int j, bool scale_by_residuals) const;
};

// X is n x p with n > p; y and w have n entries; w_i > 0 (pass all ones for an unweighted fit).
// Throws DataError when sizes disagree, n <= p, a weight is not positive and finite, or GSL fails.
LinearFitResult weighted_linear_fit(const Eigen::MatrixXd& X, const std::vector<double>& y,
                                    const std::vector<double>& w);

}  // namespace rodflow::fit
