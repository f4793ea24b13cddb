#include "rodflow/analysis/derivatives.h"

#include <gsl/gsl_bspline.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "rodflow/common/error.h"

namespace rodflow::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct BsplineDeleter {
  void operator()(gsl_bspline_workspace* w) const { gsl_bspline_free(w); }
};
struct MatrixDeleter {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};
using Bspline = std::unique_ptr<gsl_bspline_workspace, BsplineDeleter>;
using Matrix = std::unique_ptr<gsl_matrix, MatrixDeleter>;

constexpr std::size_t kOrder = 4;  // cubic

Bspline make_basis(double lo, double hi, std::size_t nbreak) {
  Bspline b(gsl_bspline_alloc(kOrder, nbreak));
  gsl_bspline_knots_uniform(lo, hi, b.get());
  return b;
}

// Row of basis values (order 0) or derivatives at x.
Eigen::VectorXd basis_row(gsl_bspline_workspace* w, gsl_matrix* db, double x, int order) {
  gsl_bspline_deriv_eval(x, 2, db, w);  // columns: value, first and second derivative
  const std::size_t nc = db->size1;
  Eigen::VectorXd r(nc);
  for (std::size_t j = 0; j < nc; ++j) r(static_cast<Eigen::Index>(j)) = gsl_matrix_get(db, j, static_cast<std::size_t>(order));
  return r;
}
}  // namespace

double least_squares_slope(double n, double sx, double sy, double sxx, double sxy) {
  if (n < 2.0) return kNaN;
  const double den = n * sxx - sx * sx;
  if (!(den > 1e-14 * std::max(1.0, n * sxx))) return kNaN;
  return (n * sxy - sx * sy) / den;
}

double LinearSums::slope() const { return least_squares_slope(n, sx, sy, sxx, sxy); }
double LinearSums::intercept() const {
  const double b = slope();
  return std::isfinite(b) ? (sy - b * sx) / n : kNaN;
}
double LinearSums::mean_x() const { return n > 0.0 ? sx / n : kNaN; }
double LinearSums::mean_y() const { return n > 0.0 ? sy / n : kNaN; }

std::vector<double> central_differences(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<std::size_t> ok;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) ok.push_back(i);
  std::vector<double> d(n, kNaN);
  if (ok.size() < 2) return d;
  for (std::size_t j = 0; j < ok.size(); ++j) {
    const std::size_t a = ok[j == 0 ? 0 : j - 1];
    const std::size_t b = ok[j + 1 == ok.size() ? j : j + 1];
    if (x[b] != x[a]) d[ok[j]] = (y[b] - y[a]) / (x[b] - x[a]);
  }
  return d;
}

SmoothingSpline::SmoothingSpline(std::span<const double> xs, std::span<const double> ys, std::span<const double> ws,
                                 double lambda) {
  std::vector<double> x, y, w;
  for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
    const double wi = i < ws.size() ? ws[i] : 1.0;
    if (std::isfinite(xs[i]) && std::isfinite(ys[i]) && std::isfinite(wi) && wi > 0.0) {
      x.push_back(xs[i]);
      y.push_back(ys[i]);
      w.push_back(wi);
    }
  }
  const std::size_t n = x.size();
  if (n < 3) throw DataError("smoothing spline: at least 3 finite points are needed (got " + std::to_string(n) + ")");
  lo_ = *std::min_element(x.begin(), x.end());
  hi_ = *std::max_element(x.begin(), x.end());
  if (!(hi_ > lo_)) throw DataError("smoothing spline: the points have no spread");
  nbreak_ = std::max<std::size_t>(2, n - 2);  // ncoeffs = nbreak + 2 = n
  Bspline basis = make_basis(lo_, hi_, nbreak_);
  const std::size_t nc = gsl_bspline_ncoeffs(basis.get());
  Matrix db(gsl_matrix_alloc(nc, 3));
  Eigen::MatrixXd B(n, nc);
  for (std::size_t i = 0; i < n; ++i) B.row(static_cast<Eigen::Index>(i)) = basis_row(basis.get(), db.get(), x[i], 0).transpose();
  // Omega = int B'' B''^T: exact with 2-point Gauss on each knot interval.
  Eigen::MatrixXd omega = Eigen::MatrixXd::Zero(nc, nc);
  const double g = 1.0 / std::sqrt(3.0);
  for (std::size_t k = 0; k + 1 < nbreak_; ++k) {
    const double a = gsl_bspline_breakpoint(k, basis.get()), b = gsl_bspline_breakpoint(k + 1, basis.get());
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (double s : {-g, g}) {
      const Eigen::VectorXd r = basis_row(basis.get(), db.get(), mid + s * half, 2);
      omega += half * r * r.transpose();
    }
  }
  Eigen::VectorXd W(n), Y(n);
  for (std::size_t i = 0; i < n; ++i) {
    W(static_cast<Eigen::Index>(i)) = w[i];
    Y(static_cast<Eigen::Index>(i)) = y[i];
  }
  const Eigen::MatrixXd BtWB = B.transpose() * W.asDiagonal() * B;
  const Eigen::VectorXd BtWy = B.transpose() * (W.asDiagonal() * Y);
  const double scale = BtWB.trace() / std::max(omega.trace(), 1e-300);
  auto solve = [&](double lam, Eigen::VectorXd* c, double* gcv) {
    const Eigen::MatrixXd A = BtWB + lam * omega;
    Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
    *c = ldlt.solve(BtWy);
    if (gcv) {
      const double trace_h = (ldlt.solve(BtWB)).trace();
      const Eigen::VectorXd r = Y - B * (*c);
      const double rss = r.dot(W.asDiagonal() * r);
      // UBRE / Mallows C_p: the weights are inverse variances, so the expected prediction
      // error is estimated by RSS_w + 2 tr(H) - n.
      *gcv = rss + 2.0 * trace_h - static_cast<double>(n);
    }
  };
  Eigen::VectorXd c;
  if (lambda < 0.0) {
    double best = std::numeric_limits<double>::infinity();
    double best_lam = scale;
    for (double e = -8.0; e <= 4.0 + 1e-9; e += 0.25) {
      const double lam = scale * std::pow(10.0, e);
      double gcv = 0.0;
      solve(lam, &c, &gcv);
      if (gcv < best) {
        best = gcv;
        best_lam = lam;
      }
    }
    lambda = best_lam;
  }
  lambda_ = lambda;
  solve(lambda_, &c, nullptr);
  coeffs_.assign(c.data(), c.data() + c.size());
}

double SmoothingSpline::eval(double x, int order) const {
  Bspline basis = make_basis(lo_, hi_, nbreak_);
  const std::size_t nc = gsl_bspline_ncoeffs(basis.get());
  Matrix db(gsl_matrix_alloc(nc, 3));
  const double xc = std::clamp(x, lo_, hi_);
  const Eigen::VectorXd r = basis_row(basis.get(), db.get(), xc, order);
  double s = 0.0;
  for (std::size_t j = 0; j < nc; ++j) s += r(static_cast<Eigen::Index>(j)) * coeffs_[j];
  return s;
}

double SmoothingSpline::value(double x) const { return eval(x, 0); }
double SmoothingSpline::derivative(double x) const { return eval(x, 1); }

ExponentialFit fit_exponential(std::span<const double> x, std::span<const double> v, std::span<const double> v_err,
                               double x_c) {
  ExponentialFit f;
  f.x_c = x_c;
  const bool weighted = !v_err.empty();
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  std::vector<double> xs, ls, ws;
  for (std::size_t i = 0; i < x.size() && i < v.size(); ++i) {
    if (!(v[i] > 0.0) || !std::isfinite(x[i])) continue;
    double w = 1.0;
    if (weighted) {
      const double e = i < v_err.size() ? v_err[i] : kNaN;
      if (!(e > 0.0) || !std::isfinite(e)) continue;
      w = (v[i] / e) * (v[i] / e);
    }
    const double xi = x[i] - x_c, li = std::log(v[i]);
    xs.push_back(xi);
    ls.push_back(li);
    ws.push_back(w);
    S += w;
    Sx += w * xi;
    Sy += w * li;
    Sxx += w * xi * xi;
    Sxy += w * xi * li;
  }
  f.points = xs.size();
  if (f.points < 2) return f;
  const double den = S * Sxx - Sx * Sx;
  if (!(den > 0.0)) return f;
  const double b = (S * Sxy - Sx * Sy) / den;
  const double a = (Sxx * Sy - Sx * Sxy) / den;
  double rss_w = 0.0, rss = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double r = ls[i] - a - b * xs[i];
    rss_w += ws[i] * r * r;
    rss += r * r;
  }
  const double dof = static_cast<double>(f.points) - 2.0;
  f.rms_log = std::sqrt(rss / static_cast<double>(f.points));
  f.chi2_dof = dof > 0 ? rss_w / dof : kNaN;
  // Parameter variances: from the given errors (weighted) or from the scatter (unweighted).
  const double s2 = weighted ? 1.0 : (dof > 0 ? rss / dof : kNaN);
  const double var_b = s2 * S / den, var_a = s2 * Sxx / den;
  if (!(b != 0.0) || !std::isfinite(b)) return f;
  f.ok = true;
  f.lambda = -1.0 / b;
  f.lambda_err = std::sqrt(var_b) / (b * b);
  f.v_c = std::exp(a);
  f.v_c_err = f.v_c * std::sqrt(var_a);
  return f;
}

}  // namespace rodflow::analysis
