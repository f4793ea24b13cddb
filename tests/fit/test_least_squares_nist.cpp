// The Ceres path of the fit module (least_squares.h, the machinery of the collapse fit) against
// a NIST StRD nonlinear regression dataset with certified values.
//
// Provenance: NIST/ITL Statistical Reference Datasets, nonlinear regression, "Misra1a"
// (lower level of difficulty), https://www.itl.nist.gov/div898/strd/nls/data/misra1a.shtml,
// data file https://www.itl.nist.gov/div898/strd/nls/data/LINKS/DATA/Misra1a.dat.
// Reference: Misra, D., NIST (1978), Dental Research Monomolecular Adsorption Study.
// Model y = b1 (1 - exp(-b2 x)), 14 observations, certified values (computed by NIST to
// 11 significant digits, printed to 11):
//   b1 = 2.3894212918E+02   std. dev. 2.7070075241E+00
//   b2 = 5.5015643181E-04   std. dev. 7.2668688436E-06
//   residual sum of squares 1.2455138894E-01, residual std. dev. 1.0187876330E-01, 12 dof.
// Starting values: start 1 (b1, b2) = (500, 1e-4), start 2 = (250, 5e-4).
// The data and certified values were typed in from the NIST page as recalled, and every value
// was checked against two independent copies of Misra1a.dat in public repositories (the data
// pairs and the certified numbers agree digit for digit). The fit reproducing the certified
// values to 9+ digits below is itself the check that no digit of the data is wrong.
#include <ceres/ceres.h>

#include <array>

#include "rodflow/fit/least_squares.h"
#include "test_util.h"

namespace rodflow::fit {
namespace {

constexpr std::array<double, 14> kY = {10.07, 14.73, 17.94, 23.93, 29.61, 35.18, 40.02,
                                       44.82, 50.76, 55.05, 61.01, 66.40, 75.47, 81.78};
constexpr std::array<double, 14> kX = {77.6,  114.9, 141.1, 190.8, 239.9, 289.0, 332.8,
                                       378.4, 434.8, 477.3, 536.8, 593.1, 689.1, 760.0};

struct Misra1aResidual {
  double x, y;
  template <class T>
  bool operator()(const T* const b, T* r) const {
    using std::exp;
    r[0] = y - b[0] * (1.0 - exp(-b[1] * x));
    return true;
  }
};

// NIST's certified estimates are good to about 11 digits; a well-converged double-precision
// fit agrees to 9 or more (log relative error, LRE >= 9). 1e-9 relative on the estimates
// asks for 9 significant digits; the brief's minimum is 6.
constexpr double kEstimateTol = 1e-9;
// Standard deviations come from the Jacobian at the solution (Ceres covariance, dense SVD):
// 1e-6 relative is 6 digits, twice the brief's minimum of 3.
constexpr double kStdErrTol = 1e-6;
// The residual sum of squares is flat at the minimum: 10 digits.
constexpr double kRssTol = 1e-10;

void check_start(double b1, double b2) {
  double b[2] = {b1, b2};
  ceres::Problem problem;
  for (std::size_t i = 0; i < kX.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Misra1aResidual, 1, 2>(new Misra1aResidual{kX[i], kY[i]}), nullptr, b);
  const LeastSquaresSummary s = solve_least_squares(problem, b, 2);
  ASSERT_TRUE(s.converged) << s.full_report;
  ASSERT_TRUE(s.covariance_ok) << s.message;
  const int dof = static_cast<int>(kX.size()) - 2;
  const double s2 = s.chi2 / dof;  // unit weights: scale the covariance by the residual variance
  EXPECT_TRUE(test::near_relative(b[0], 2.3894212918E+02, kEstimateTol * 2.3894212918E+02));
  EXPECT_NEAR(b[1] / 5.5015643181E-04, 1.0, kEstimateTol) << b[1];
  EXPECT_NEAR(std::sqrt(s.covariance(0, 0) * s2) / 2.7070075241E+00, 1.0, kStdErrTol);
  EXPECT_NEAR(std::sqrt(s.covariance(1, 1) * s2) / 7.2668688436E-06, 1.0, kStdErrTol);
  EXPECT_NEAR(s.chi2 / 1.2455138894E-01, 1.0, kRssTol) << s.chi2;
  EXPECT_NEAR(std::sqrt(s2) / 1.0187876330E-01, 1.0, kRssTol);
  std::printf("Misra1a from (%g, %g): b1 = %.12g, b2 = %.12g, sd = %.10g, %.10g, RSS = %.12g\n", b1, b2, b[0], b[1],
              std::sqrt(s.covariance(0, 0) * s2), std::sqrt(s.covariance(1, 1) * s2), s.chi2);
}

TEST(LeastSquaresNist, Misra1aFromStart1) { check_start(500, 1e-4); }
TEST(LeastSquaresNist, Misra1aFromStart2) { check_start(250, 5e-4); }

TEST(LeastSquaresNist, SettingsValidation) {
  SolverSettings s;
  std::string why;
  EXPECT_TRUE(s.IsValid(&why));
  s.max_iterations = 0;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("max_iterations"), std::string::npos);
}

}  // namespace
}  // namespace rodflow::fit
