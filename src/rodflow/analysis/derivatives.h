// Shear rate dv_x/dz from slice data, three ways (docs/analysis-file.md, `--derivative`), and the
// exponential creep fit (paper Sec. III, Fig. 2a: v decays exponentially away from the shear zone).
//
//   - LinearSums: the ordinary least-squares line y = a + b x from additive sums (n, sum x,
//     sum y, sum xx, sum xy, sum yy). `inslice` pools every body of a slice over the window and
//     fits v_x against z: b = (n Sxy - Sx Sy)/(n Sxx - Sx^2). Exact for a linear field.
//   - central_differences: (y[k+1] - y[k-1])/(x[k+1] - x[k-1]) over the slices' mean heights,
//     one-sided at the ends.
//   - SmoothingSpline: the cubic smoothing spline minimising
//       sum_i w_i (y_i - f(x_i))^2 + lambda int f''(x)^2 dx
//     (Reinsch, Numer. Math. 10 (1967) 177; Green & Silverman, Nonparametric Regression and
//     Generalized Linear Models, 1994, Ch. 2-3) in the GSL cubic B-spline basis (gsl_bspline,
//     uniform breakpoints, as many coefficients as points), with the penalty matrix
//     Omega_ij = int B_i'' B_j'' integrated exactly (two-point Gauss per knot interval: B'' is
//     piecewise linear) and lambda chosen on a log grid by the unbiased risk estimate (UBRE,
//     Mallows' C_p; Craven & Wahba, Numer. Math. 31 (1979) 377, Sec. 4): the weights are
//     inverse variances (1/v_err^2 of the slice means), so RSS_w + 2 tr(H) - n estimates the
//     prediction error; GCV, which does not use the known variance, undersmooths on the ~10
//     points of a profile. A straight line has no penalty, so linear data
//     are reproduced exactly for every lambda.
//   - fit_exponential: v = v_c exp(-(x - x_c)/lambda) by weighted least squares on ln v with
//     sigma(ln v) = v_err / v (points with v <= 0 are skipped). Averaging exp(-z/lambda) over
//     slices of width h multiplies every slice mean by the same sinh(h/2lambda)/(h/2lambda), so
//     lambda is unbiased (docs/reference-values.md, "Profiles from slices").
#pragma once
#include <cstddef>
#include <span>
#include <vector>

namespace rodflow::analysis {

struct LinearSums {
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
  void add(double x, double y) {
    n += 1.0;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  // NaN when fewer than 2 points or no spread in x.
  double slope() const;
  double intercept() const;
  double mean_x() const;
  double mean_y() const;
};
// The same slope from the five sums (as stored in block records).
double least_squares_slope(double n, double sx, double sy, double sxx, double sxy);

// dy/dx at each x; non-finite entries are skipped (their neighbours are used). NaN where fewer
// than two finite points exist.
std::vector<double> central_differences(std::span<const double> x, std::span<const double> y);

class SmoothingSpline {
 public:
  // Fits (x sorted increasing, at least 3 finite points; w > 0, non-finite w or y are skipped).
  // lambda < 0 chooses it by UBRE (w must then be 1/variance). Throws DataError with too few points.
  SmoothingSpline(std::span<const double> x, std::span<const double> y, std::span<const double> w,
                  double lambda = -1.0);
  double lambda() const { return lambda_; }
  double value(double x) const;
  double derivative(double x) const;

 private:
  double eval(double x, int order) const;
  double lo_ = 0.0, hi_ = 1.0, lambda_ = 0.0;
  std::size_t nbreak_ = 2;
  std::vector<double> coeffs_;
};

struct ExponentialFit {
  bool ok = false;          // at least 2 usable points and a finite slope
  double lambda = 0.0;      // decay length (negative when v grows with x)
  double lambda_err = 0.0;
  double v_c = 0.0;         // v at x_c
  double v_c_err = 0.0;
  double x_c = 0.0;
  double rms_log = 0.0;     // rms residual of ln v (unweighted)
  double chi2_dof = 0.0;    // weighted, when errors are given
  std::size_t points = 0;
};
// v_err may be empty (unweighted). x_c: the reference position of v_c.
ExponentialFit fit_exponential(std::span<const double> x, std::span<const double> v, std::span<const double> v_err,
                               double x_c);

}  // namespace rodflow::analysis
