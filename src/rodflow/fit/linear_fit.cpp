// GSL general weighted linear least squares (linear_fit.h).
#include "rodflow/fit/linear_fit.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>

#include <cmath>
#include <memory>

#include "rodflow/common/error.h"

namespace rodflow::fit {
namespace {

struct GslDeleter {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
  void operator()(gsl_vector* v) const { gsl_vector_free(v); }
  void operator()(gsl_multifit_linear_workspace* w) const { gsl_multifit_linear_free(w); }
};

}  // namespace

double LinearFitResult::standard_error(int j, bool scale_by_residuals) const {
  const double var = covariance(j, j) * (scale_by_residuals ? residual_variance() : 1.0);
  return std::sqrt(std::max(var, 0.0));
}

LinearFitResult weighted_linear_fit(const Eigen::MatrixXd& X, const std::vector<double>& y,
                                    const std::vector<double>& w) {
  const std::size_t n = static_cast<std::size_t>(X.rows()), p = static_cast<std::size_t>(X.cols());
  if (y.size() != n || w.size() != n)
    throw DataError("linear fit: " + std::to_string(n) + " rows but " + std::to_string(y.size()) + " values and " +
                    std::to_string(w.size()) + " weights");
  if (p == 0 || n <= p)
    throw DataError("linear fit: " + std::to_string(n) + " points for " + std::to_string(p) + " coefficients");
  for (double wi : w)
    if (!(wi > 0) || !std::isfinite(wi)) throw DataError("linear fit: weight " + std::to_string(wi) + " is not positive");

  // GSL's default handler aborts; errors are reported through return codes instead.
  gsl_error_handler_t* previous = gsl_set_error_handler_off();
  std::unique_ptr<gsl_matrix, GslDeleter> gx(gsl_matrix_alloc(n, p)), gcov(gsl_matrix_alloc(p, p));
  std::unique_ptr<gsl_vector, GslDeleter> gy(gsl_vector_alloc(n)), gw(gsl_vector_alloc(n)), gc(gsl_vector_alloc(p));
  std::unique_ptr<gsl_multifit_linear_workspace, GslDeleter> work(gsl_multifit_linear_alloc(n, p));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < p; ++j) gsl_matrix_set(gx.get(), i, j, X(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
    gsl_vector_set(gy.get(), i, y[i]);
    gsl_vector_set(gw.get(), i, w[i]);
  }
  double chi2 = 0;
  std::size_t rank = 0;
  // gsl_multifit_wlinear_tsvd with tol = machine epsilon is gsl_multifit_wlinear that also
  // reports the effective rank.
  const int status = gsl_multifit_wlinear_tsvd(gx.get(), gw.get(), gy.get(), GSL_DBL_EPSILON, gc.get(), gcov.get(),
                                               &chi2, &rank, work.get());
  gsl_set_error_handler(previous);
  if (status != GSL_SUCCESS) throw DataError(std::string("linear fit: GSL failed: ") + gsl_strerror(status));

  LinearFitResult r;
  r.coefficients.resize(static_cast<Eigen::Index>(p));
  r.covariance.resize(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
  for (std::size_t j = 0; j < p; ++j) {
    r.coefficients(static_cast<Eigen::Index>(j)) = gsl_vector_get(gc.get(), j);
    for (std::size_t k = 0; k < p; ++k)
      r.covariance(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) = gsl_matrix_get(gcov.get(), j, k);
  }
  r.chi2 = chi2;
  r.n = static_cast<int>(n);
  r.dof = static_cast<int>(n - p);
  r.rank = static_cast<int>(rank);
  return r;
}

}  // namespace rodflow::fit
