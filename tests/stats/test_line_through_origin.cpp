// The closed-form line through the origin (stats/line_through_origin.h): exact on exact data,
// the textbook errors on known data, and the degenerate cases.
#include "rodflow/stats/line_through_origin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_util.h"

namespace rodflow::stats {
namespace {

constexpr double kRoundOff = 1e-14;  // a handful of products and one division of O(1) doubles
constexpr double kSqrtRoundOff = 1e-7;  // the sqrt of a round-off chi2: ~sqrt(1e-16) = 1e-8

TEST(LineThroughOrigin, ExactLine) {
  const std::vector<double> x = {0.5, 1.0, 2.0, 4.0}, w = {1, 1, 1, 1};
  std::vector<double> y;
  for (double xi : x) y.push_back(-0.3 * xi);
  const LineThroughOriginFit f = fit_line_through_origin(x, y, w, /*known_errors=*/false);
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.points, 4u);
  EXPECT_TRUE(test::near_relative(f.slope, -0.3, kRoundOff));
  EXPECT_NEAR(f.chi2_dof, 0.0, kRoundOff);
  EXPECT_NEAR(f.slope_err, 0.0, kSqrtRoundOff);
}

TEST(LineThroughOrigin, KnownErrorsAndBirgeRatio) {
  // y = 2x + (+1, -1) at x = 1, 1 with sigma = 1: slope 2, chi2 = 2, dof = 1, so the known-error
  // slope error 1/sqrt(2) is scaled by sqrt(2) to 1.
  const std::vector<double> x = {1.0, 1.0}, y = {3.0, 1.0}, w = {1.0, 1.0};
  const LineThroughOriginFit f = fit_line_through_origin(x, y, w, /*known_errors=*/true);
  ASSERT_TRUE(f.ok);
  EXPECT_TRUE(test::near_relative(f.slope, 2.0, kRoundOff));
  EXPECT_TRUE(test::near_relative(f.chi2_dof, 2.0, kRoundOff));
  EXPECT_TRUE(test::near_relative(f.slope_err, 1.0, kRoundOff));
}

TEST(LineThroughOrigin, SinglePointAndNoPoint) {
  const std::vector<double> one = {2.0}, y = {1.0};
  const LineThroughOriginFit known = fit_line_through_origin(one, y, one, true);
  ASSERT_TRUE(known.ok);
  EXPECT_TRUE(test::near_relative(known.slope, 0.5, kRoundOff));
  EXPECT_TRUE(std::isnan(known.chi2_dof));
  EXPECT_TRUE(test::near_relative(known.slope_err, 1.0 / std::sqrt(8.0), kRoundOff));  // 1/sqrt(w x^2)
  const std::vector<double> unit = {1.0};
  EXPECT_TRUE(std::isnan(fit_line_through_origin(one, y, unit, false).slope_err));  // no scatter from one point
  const LineThroughOriginFit none = fit_line_through_origin({}, {}, {}, false);
  EXPECT_FALSE(none.ok);
  EXPECT_TRUE(std::isnan(none.slope));
  const std::vector<double> zero = {0.0};
  EXPECT_FALSE(fit_line_through_origin(zero, y, unit, false).ok);  // sum w x^2 = 0
}

}  // namespace
}  // namespace rodflow::stats
