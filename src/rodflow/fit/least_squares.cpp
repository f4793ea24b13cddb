// Ceres solve and covariance of one parameter block (least_squares.h).
#include "rodflow/fit/least_squares.h"

#include <ceres/ceres.h>

namespace rodflow::fit {

bool SolverSettings::IsValid(std::string* why) const {
  if (max_iterations < 1) {
    *why = "solver: max_iterations must be at least 1";
    return false;
  }
  if (!(function_tolerance >= 0) || !(gradient_tolerance >= 0) || !(parameter_tolerance >= 0)) {
    *why = "solver: function_tolerance, gradient_tolerance and parameter_tolerance must be >= 0";
    return false;
  }
  return true;
}

LeastSquaresSummary solve_least_squares(ceres::Problem& problem, double* params, int p,
                                        const SolverSettings& settings) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.max_num_iterations = settings.max_iterations;
  options.function_tolerance = settings.function_tolerance;
  options.gradient_tolerance = settings.gradient_tolerance;
  options.parameter_tolerance = settings.parameter_tolerance;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;

  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  LeastSquaresSummary out;
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.message = summary.message;
  out.full_report = summary.FullReport();
  out.iterations = static_cast<int>(summary.iterations.size());
  out.n_residuals = problem.NumResiduals();

  ceres::Problem::EvaluateOptions eval;
  eval.apply_loss_function = false;
  double cost = 0;
  problem.Evaluate(eval, &cost, nullptr, nullptr, nullptr);
  out.chi2 = 2 * cost;

  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.num_threads = 1;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{params, params}};
  out.covariance = Eigen::MatrixXd::Constant(p, p, std::numeric_limits<double>::quiet_NaN());
  if (covariance.Compute(blocks, &problem)) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(p, p);
    out.covariance_ok = covariance.GetCovarianceBlock(params, params, c.data());
    if (out.covariance_ok) out.covariance = c;
  }
  if (!out.covariance_ok) out.message += "; covariance failed (rank-deficient Jacobian)";
  return out;
}

}  // namespace rodflow::fit
