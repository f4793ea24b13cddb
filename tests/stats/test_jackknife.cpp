// The delete-one jackknife standard error (stats/jackknife.h): exactly sd/sqrt(n) for a mean,
// and no result from fewer than two units or a non-finite leave-one-out estimate.
#include "rodflow/stats/jackknife.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace rodflow::stats {
namespace {

constexpr double kRoundOff = 1e-14;  // sums of five O(1) doubles

TEST(Jackknife, MeanGivesTheStandardErrorOfTheMean) {
  const std::vector<double> x = {1.0, 2.0, 4.0, 7.0, 11.0};
  const double n = 5, mean = 5.0;
  double ss = 0;
  for (double v : x) ss += (v - mean) * (v - mean);
  std::vector<double> without;
  for (std::size_t i = 0; i < x.size(); ++i) without.push_back((n * mean - x[i]) / (n - 1));
  const JackknifeResult r = delete_one_jackknife(without);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.units, 5);
  EXPECT_NEAR(r.mean, mean, kRoundOff);
  EXPECT_NEAR(r.se, std::sqrt(ss / (n - 1) / n), kRoundOff);
}

TEST(Jackknife, NeedsTwoFiniteUnits) {
  EXPECT_FALSE(delete_one_jackknife(std::vector<double>{1.0}).ok);
  EXPECT_FALSE(delete_one_jackknife(std::vector<double>{}).ok);
  EXPECT_FALSE(delete_one_jackknife(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}).ok);
  const JackknifeResult same = delete_one_jackknife(std::vector<double>{2.0, 2.0, 2.0});
  ASSERT_TRUE(same.ok);
  EXPECT_EQ(same.se, 0.0);
}

}  // namespace
}  // namespace rodflow::stats
