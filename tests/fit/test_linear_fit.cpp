// The GSL path of the fit module (linear_fit.h) against NIST StRD Norris, and the per-case slope
// of the paper's Eq. 2 (case_fit.h) against closed forms and synthetic cases.
//
// Provenance: NIST/ITL Statistical Reference Datasets, linear least squares regression,
// "Norris" (lower level of difficulty), https://www.itl.nist.gov/div898/strd/lls/data/Norris.shtml,
// data file https://www.itl.nist.gov/div898/strd/lls/data/LINKS/DATA/Norris.dat.
// Reference: Norris, J., NIST, Calibration of Ozone Monitors. Model y = B0 + B1 x, 36 observations.
// Certified values (NIST, 15 significant digits):
//   B0 = -0.262323073774029   std. dev. 0.232818234301152
//   B1 =  1.00211681802045    std. dev. 0.429796848199937E-03
//   residual standard deviation 0.884796396144373, R^2 0.999993745883712,
//   residual sum of squares 26.6173985294224 (34 dof).
// Typed in from the NIST page as recalled; the data pairs and certified values were checked
// against independent public copies (GSL's own fit/test.c uses the same data and values).
#include "rodflow/fit/linear_fit.h"

#include <array>
#include <cmath>
#include <random>

#include "rodflow/common/error.h"
#include "rodflow/fit/case_fit.h"
#include "test_util.h"

namespace rodflow::fit {
namespace {

constexpr double kPullSd = 0.1;  // sd of a sample sd of 400 pulls is ~3.5%: ~3 sd
constexpr double kChi2Dof199 = 0.35;  // chi2/dof of 199 dof has sd 0.1: 3.5 sd
constexpr double kInverseRoundOff = 1e-14;  // S = (1 - 2k)^(1/b) inverts alpha = 1 - S^b up to rounding
constexpr double kFiniteDifference = 1e-9;  // central differences with h = 1e-6: error ~1e-10

constexpr std::array<double, 36> kNorrisY = {
    0.1,   338.8, 118.1, 888.0, 9.2,   228.1, 668.5, 998.5, 449.1, 778.9, 559.2, 0.3,
    0.1,   778.1, 668.8, 339.3, 448.9, 10.8,  557.7, 228.3, 998.0, 888.8, 119.6, 0.3,
    0.6,   557.6, 339.3, 888.0, 998.5, 778.9, 10.2,  117.6, 228.9, 668.4, 449.2, 0.2};
constexpr std::array<double, 36> kNorrisX = {
    0.2,   337.4, 118.2, 884.6, 10.1,  226.5, 666.3, 996.3, 448.6, 777.0, 558.2, 0.4,
    0.6,   775.5, 666.9, 338.0, 447.5, 11.6,  556.0, 228.1, 995.8, 887.6, 120.2, 0.3,
    0.3,   556.8, 339.1, 887.2, 999.0, 779.0, 11.1,  118.3, 229.2, 669.1, 448.9, 0.5};

// Norris is well conditioned (cond ~ 1e3); an SVD solve in double keeps 12+ of the certified
// 15 digits (GSL's own test asks 1e-10). 1e-12 relative: 12 significant digits.
constexpr double kNorrisEstimateTol = 1e-12;
// Standard deviations involve the covariance and the residual variance: 11 digits.
constexpr double kNorrisStdErrTol = 1e-11;

TEST(LinearFit, NistNorrisCertifiedValues) {
  Eigen::MatrixXd X(36, 2);
  std::vector<double> y(36), w(36, 1.0);
  for (int i = 0; i < 36; ++i) {
    X(i, 0) = 1.0;
    X(i, 1) = kNorrisX[static_cast<std::size_t>(i)];
    y[static_cast<std::size_t>(i)] = kNorrisY[static_cast<std::size_t>(i)];
  }
  const LinearFitResult r = weighted_linear_fit(X, y, w);
  EXPECT_EQ(r.dof, 34);
  EXPECT_EQ(r.rank, 2);
  EXPECT_NEAR(r.coefficients(0) / -0.262323073774029, 1.0, kNorrisEstimateTol) << r.coefficients(0);
  EXPECT_NEAR(r.coefficients(1) / 1.00211681802045, 1.0, kNorrisEstimateTol) << r.coefficients(1);
  EXPECT_NEAR(r.standard_error(0, true) / 0.232818234301152, 1.0, kNorrisStdErrTol);
  EXPECT_NEAR(r.standard_error(1, true) / 0.429796848199937E-03, 1.0, kNorrisStdErrTol);
  EXPECT_NEAR(r.chi2 / 26.6173985294224, 1.0, kNorrisStdErrTol);
  EXPECT_NEAR(std::sqrt(r.residual_variance()) / 0.884796396144373, 1.0, kNorrisStdErrTol);
  std::printf("Norris: B0 = %.15g, B1 = %.15g, sd = %.15g, %.15g, RSS = %.15g\n", r.coefficients(0),
              r.coefficients(1), r.standard_error(0, true), r.standard_error(1, true), r.chi2);
}

TEST(LinearFit, WeightedThroughOriginMatchesClosedForm) {
  // k = sum w x y / sum w x^2, var k = 1 / sum w x^2 for y = k x with weights w.
  Eigen::MatrixXd X(5, 1);
  std::vector<double> y = {1.1, 1.9, 3.2, 3.9, 5.3}, w = {1, 4, 0.5, 2, 1};
  double sxy = 0, sxx = 0;
  for (int i = 0; i < 5; ++i) {
    X(i, 0) = i + 1.0;
    sxy += w[static_cast<std::size_t>(i)] * X(i, 0) * y[static_cast<std::size_t>(i)];
    sxx += w[static_cast<std::size_t>(i)] * X(i, 0) * X(i, 0);
  }
  const LinearFitResult r = weighted_linear_fit(X, y, w);
  // Rounding only: 1e-13 relative.
  EXPECT_TRUE(test::near_relative(r.coefficients(0), sxy / sxx, 1e-13));
  EXPECT_TRUE(test::near_relative(r.covariance(0, 0), 1 / sxx, 1e-13));
}

TEST(LinearFit, RejectsBadInput) {
  Eigen::MatrixXd X(2, 2);
  X.setOnes();
  EXPECT_THROW(weighted_linear_fit(X, {1, 2}, {1, 1}), DataError);  // n <= p
  Eigen::MatrixXd X1(3, 1);
  X1.setOnes();
  EXPECT_THROW(weighted_linear_fit(X1, {1, 2, 3}, {1, 0, 1}), DataError);  // zero weight
  EXPECT_THROW(weighted_linear_fit(X1, {1, 2}, {1, 1, 1}), DataError);     // sizes
}

// A case whose slices lie on omega = -k gdot with Gaussian noise of known sigma.
CaseProfile synthetic_case(double k, double sigma, int n, std::uint64_t seed, bool with_errors) {
  CaseProfile c;
  c.name = "synthetic";
  c.source = "synthetic";
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int i = 0; i < n; ++i) {
    c.z.push_back(2.0 * i + 1);
    c.gdot.push_back(0.02 + 0.5 * std::exp(-0.3 * i));
    c.omega_paper.push_back(-k * c.gdot.back() + noise(rng));
    if (with_errors) c.omega_err.push_back(sigma);
    c.S.push_back(0.6);
  }
  return c;
}

TEST(CaseFit, RecoversSlopeAndItsError) {
  // Over 400 synthetic cases the pull (k - k_true)/k_err must be a unit normal: mean within
  // 4 sigma of 0 (4/sqrt(400) = 0.2) and sd within 10% of 1 (the sd of a sample sd of 400 is
  // ~3.5%, so 10% is ~3 sigma).
  const double k_true = 0.37;
  double sum = 0, sum2 = 0;
  const int runs = 400;
  for (int s = 0; s < runs; ++s) {
    const CaseFitSummary f = fit_case_slope(synthetic_case(k_true, 0.004, 12, 1000 + s, true));
    ASSERT_TRUE(f.ok) << f.message;
    ASSERT_TRUE(f.weighted);
    const double pull = (f.k - k_true) / f.k_err;
    sum += pull;
    sum2 += pull * pull;
  }
  const double mean = sum / runs, sd = std::sqrt(sum2 / runs - mean * mean);
  EXPECT_LT(std::abs(mean), 0.2);
  EXPECT_NEAR(sd, 1.0, kPullSd);
}

TEST(CaseFit, UnweightedUsesScatterAndSkipsBadSlices) {
  CaseProfile c = synthetic_case(0.4, 0.003, 10, 7, false);
  c.kinematic_ok.assign(c.size(), 1);
  c.kinematic_ok[0] = 0;
  c.omega_paper[0] = 100.0;  // an outlier in a slice that is not kinematic-ok: must not matter
  c.gdot[1] = std::nan("");  // an empty slice
  const CaseFitSummary f = fit_case_slope(c);
  ASSERT_TRUE(f.ok);
  EXPECT_FALSE(f.weighted);
  EXPECT_EQ(f.n_points, 8);
  // 8 points of 0.003 noise on gdot ~ 0.02-0.4: k within 5 standard errors of 0.4.
  EXPECT_LT(std::abs(f.k - 0.4), 5 * f.k_err);
  EXPECT_GT(f.k_err, 0);
}

TEST(CaseFit, EffectiveVarianceIncludesShearRateErrors) {
  // With gdot errors only (omega_err tiny), the weights are 1/(k^2 gdot_err^2): the fit must
  // iterate (k enters sigma) and its chi2/dof must come out near 1 for consistent noise.
  CaseProfile c;
  c.source = "gdot-noise";
  std::mt19937_64 rng(3);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double k = 0.3, gerr = 0.01;
  for (int i = 0; i < 200; ++i) {
    const double g = 0.05 + 0.002 * i;
    c.z.push_back(i);
    c.gdot.push_back(g + gerr * unit(rng));  // measured gdot is noisy
    c.gdot_err.push_back(gerr);
    c.omega_paper.push_back(-k * g);
    c.omega_err.push_back(1e-6);
    c.S.push_back(0.5);
  }
  const CaseFitSummary f = fit_case_slope(c);
  ASSERT_TRUE(f.ok);
  EXPECT_GT(f.iterations, 1);
  // chi2/dof of 199 dof has sd 0.1: within 0.35 (3.5 sd) of 1.
  EXPECT_NEAR(f.chi2_dof, 1.0, kChi2Dof199);
  CaseFitOptions no_gdot;
  no_gdot.use_gdot_errors = false;
  EXPECT_GT(fit_case_slope(c, no_gdot).chi2_dof, 100.0);  // ignoring them is visibly wrong
}

TEST(CaseFit, TooFewSlicesIsNotOk) {
  CaseProfile c = synthetic_case(0.4, 0.003, 3, 1, true);
  c.kinematic_ok = {1, 0, 0};
  const CaseFitSummary f = fit_case_slope(c);
  EXPECT_FALSE(f.ok);
  EXPECT_NE(f.message.find("kinematic-ok"), std::string::npos);
}

TEST(CaseFit, ImpliedOrderInvertsEq2) {
  // alpha = 1 - S^b with S = 0.7, b = 2.6: alpha = 0.6044 (docs/reference-values.md), k = alpha / 2.
  const double b = 2.6, S = 0.7, k = (1 - std::pow(S, b)) / 2;
  const ImpliedOrder o = implied_order(k, 0.001, b);
  EXPECT_NEAR(o.S, S, kInverseRoundOff);  // exact inverse up to rounding
  // dS/dk = -(2/b)(1 - 2k)^(1/b - 1) by finite differences (h = 1e-6: error ~1e-10).
  const double h = 1e-6;
  const double fd = (implied_order(k + h, 0, b).S - implied_order(k - h, 0, b).S) / (2 * h);
  EXPECT_NEAR(o.S_err, std::abs(fd) * 0.001, kFiniteDifference);
  EXPECT_EQ(implied_order(0.6, 0.01, b).S, 0.0);  // alpha > 1: no hampering
  EXPECT_EQ(implied_order(-0.1, 0.01, b).S, 1.0);
}

}  // namespace
}  // namespace rodflow::fit
