// Shear-rate derivatives and the creep fit with exact answers: an in-slice least-squares slope
// on a linear field, central differences on a quadratic, the smoothing spline reproducing a line
// for every lambda and following a smooth curve, and the exponential fit of slice-averaged
// exp(-z/lambda) giving lambda exactly with the amplitude inflated by sinh(h/2l)/(h/2l)
// (docs/reference-values.md: 1.0186 at lambda = 3d, h = 2d).
#include "rodflow/analysis/derivatives.h"

#include <cmath>
#include <random>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::analysis {
namespace {

constexpr double kFiveDigits = 1e-4;  // the value printed (to 5 digits) in the comment

constexpr double kSolveRoundOff = 1e-10;  // least squares and spline solves on exact polynomial data

TEST(Derivatives, InSliceSlopeOfALinearField) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> z(4.0, 6.0);
  LinearSums s;
  for (int i = 0; i < 50; ++i) {
    const double zi = z(rng);
    s.add(zi, 0.8 - 0.13 * zi);
  }
  EXPECT_NEAR(s.slope(), -0.13, kSolveRoundOff);
  EXPECT_NEAR(s.intercept(), 0.8, kSolveRoundOff);
  EXPECT_NEAR(least_squares_slope(s.n, s.sx, s.sy, s.sxx, s.sxy), -0.13, kSolveRoundOff);
  LinearSums one;
  one.add(1, 2);
  EXPECT_TRUE(std::isnan(one.slope()));
}

TEST(Derivatives, CentralDifferences) {
  const std::vector<double> x{1, 3, 5, 7, 9};
  std::vector<double> y;
  for (double xi : x) y.push_back(2 * xi * xi - xi);  // y' = 4x - 1
  const auto d = central_differences(x, y);
  for (std::size_t k = 1; k + 1 < x.size(); ++k) EXPECT_NEAR(d[k], 4 * x[k] - 1, kSolveRoundOff);
  EXPECT_NEAR(d[0], (y[1] - y[0]) / 2, kSolveRoundOff);  // one-sided ends
  EXPECT_NEAR(d[4], (y[4] - y[3]) / 2, kSolveRoundOff);
  // A missing slice is skipped: its neighbours are differenced across it.
  std::vector<double> y2 = y;
  y2[2] = std::nan("");
  const auto d2 = central_differences(x, y2);
  EXPECT_TRUE(std::isnan(d2[2]));
  EXPECT_NEAR(d2[1], (y[3] - y[0]) / 6, kSolveRoundOff);
}

TEST(Derivatives, SplineReproducesALine) {
  std::vector<double> x, y, w;
  for (int k = 0; k < 10; ++k) {
    x.push_back(1 + 2 * k);
    y.push_back(0.7 - 0.05 * x.back());
    w.push_back(1.0 + k);
  }
  for (double lambda : {-1.0, 1e-6, 1.0, 1e4}) {
    SmoothingSpline s(x, y, w, lambda);
    for (double xi : {1.0, 4.0, 10.5, 19.0}) {
      EXPECT_NEAR(s.derivative(xi), -0.05, 1e-8) << lambda;
      EXPECT_NEAR(s.value(xi), 0.7 - 0.05 * xi, 1e-8) << lambda;
    }
  }
  EXPECT_THROW(SmoothingSpline(std::vector<double>{1, 2}, std::vector<double>{1, 2}, std::vector<double>{1, 1}),
               DataError);
}

TEST(Derivatives, SplineFollowsASmoothNoisyCurve) {
  // v = exp(-z/4) at 12 slice centres with 1% noise, weights 1/sigma^2; over 200 noise draws the
  // spline derivative at the interior slices is unbiased (mean relative error < 2%; central
  // differences at this spacing are biased by sinh(1/4)/(1/4) - 1 = +1.0%) and its rms relative
  // error stays below 10%.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.01);
  double bias = 0, rms = 0;
  int count = 0;
  for (int rep = 0; rep < 200; ++rep) {
    std::vector<double> x, y, w;
    for (int k = 0; k < 12; ++k) {
      x.push_back(1 + 2 * k);
      y.push_back(std::exp(-x.back() / 4) * (1 + g(rng)));
      w.push_back(1.0 / std::pow(0.01 * std::exp(-x.back() / 4), 2));
    }
    SmoothingSpline s(x, y, w);
    EXPECT_GT(s.lambda(), 0.0);
    for (int k = 1; k < 10; ++k) {
      const double rel = s.derivative(x[k]) / (-std::exp(-x[k] / 4) / 4) - 1;
      bias += rel;
      rms += rel * rel;
      ++count;
    }
  }
  EXPECT_LT(std::abs(bias / count), 0.02);
  EXPECT_LT(std::sqrt(rms / count), 0.10);
}

TEST(Derivatives, ExponentialFitOfSliceMeansIsUnbiased) {
  // Exact slice means of exp(-z/l) over [2k, 2k+2): l (e^{-2k/l} - e^{-(2k+2)/l}) / 2.
  const double l = 3.0, h = 2.0;
  std::vector<double> z, v, e;
  for (int k = 0; k < 8; ++k) {
    z.push_back(h * k + 1);
    v.push_back(l * (std::exp(-h * k / l) - std::exp(-(h * k + h) / l)) / h);
    e.push_back(0.01 * v.back());
  }
  const ExponentialFit f = fit_exponential(z, v, e, 0.0);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.lambda, l, test::kRoundOff);
  EXPECT_NEAR(f.v_c, std::sinh(h / (2 * l)) / (h / (2 * l)), test::kRoundOff);  // 1.0186
  EXPECT_NEAR(f.v_c, 1.0186, kFiveDigits);
  EXPECT_NEAR(f.rms_log, 0.0, test::kRoundOff);
  EXPECT_GT(f.lambda_err, 0.0);
  // Unweighted, shifted reference, and a non-positive point skipped.
  v.push_back(-0.001);
  z.push_back(17);
  const ExponentialFit g = fit_exponential(z, v, {}, 5.0);
  EXPECT_EQ(g.points, 8u);
  EXPECT_NEAR(g.lambda, l, test::kRoundOff);
  EXPECT_NEAR(g.v_c, std::sinh(h / (2 * l)) / (h / (2 * l)) * std::exp(-5.0 / l), test::kRoundOff);
}

}  // namespace
}  // namespace rodflow::analysis
