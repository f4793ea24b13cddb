// The Ceres path of the fit module: minimise a ceres::Problem over one parameter block and
// compute that block's covariance. The global collapse fit of the paper's Eq. 2 (one exponent b
// in alpha = 1 - S^b for every case, collapse_fit.h) and the NIST StRD nonlinear test
// (tests/fit/test_least_squares_nist.cpp, Misra1a) go through this same function, with the same
// solver settings.
//
// Covariance: ceres::Covariance (dense SVD) of the block, i.e. (J^T J)^{-1} of the residuals as
// the problem defines them (robust losses included, as Ceres applies them). With residuals
// normalised by known errors it is the covariance of the estimate; with unit weights multiply by
// chi2/dof (the NIST "standard deviation of the estimate").
#pragma once
#include <Eigen/Dense>
#include <string>

namespace ceres {
class Problem;
}

namespace rodflow::fit {

struct SolverSettings {
  int max_iterations = 200;
  // Tight defaults: the NIST certified values need ~10 digits; these problems are tiny.
  double function_tolerance = 1e-15;
  double gradient_tolerance = 1e-15;
  double parameter_tolerance = 1e-15;
  bool IsValid(std::string* why) const;
};

struct LeastSquaresSummary {
  bool converged = false;      // Ceres terminated with CONVERGENCE
  bool covariance_ok = false;  // ceres::Covariance succeeded (J of full rank)
  std::string message;         // Ceres's termination message (or the covariance failure)
  std::string full_report;     // ceres::Solver::Summary::FullReport()
  int iterations = 0;
  int n_residuals = 0;
  double chi2 = 0;             // sum of squared residuals without the robust loss
  Eigen::MatrixXd covariance;  // p x p, unscaled (see above)
};

// Solves problem over params[0..p) (already added to problem as one block of size p; other
// blocks, if any, are solved too but their covariance is not computed).
LeastSquaresSummary solve_least_squares(ceres::Problem& problem, double* params, int p,
                                        const SolverSettings& settings = {});

}  // namespace rodflow::fit
