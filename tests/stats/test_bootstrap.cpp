// The percentile bootstrap (stats/bootstrap.h): quantiles, the normal interval, the resampling
// (reproducible by seed, covering a known mean), the small-sample widening and the minimum of
// converged samples.
#include "rodflow/stats/bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "test_util.h"

namespace rodflow::stats {
namespace {

constexpr double kRoundOff = 1e-14;  // a few operations on O(1) doubles

TEST(Bootstrap, QuantileType7) {
  const std::vector<double> v = {1, 2, 3, 4, 5};
  EXPECT_NEAR(quantile_sorted(v, 0.0), 1.0, kRoundOff);
  EXPECT_NEAR(quantile_sorted(v, 0.5), 3.0, kRoundOff);
  EXPECT_NEAR(quantile_sorted(v, 0.1), 1.4, kRoundOff);  // h = 0.4
  EXPECT_NEAR(quantile_sorted(v, 1.0), 5.0, kRoundOff);
  EXPECT_TRUE(std::isnan(quantile_sorted({}, 0.5)));
}

TEST(Bootstrap, NormalInterval) {
  EXPECT_NEAR(std::erf(kNormalQuantile95TwoSided / std::sqrt(2.0)), 0.95, kRoundOff);  // Phi(q) - Phi(-q)
  const auto ci = normal_interval95(2.0, 0.5);
  EXPECT_NEAR(ci[0], 2.0 - 0.5 * kNormalQuantile95TwoSided, kRoundOff);
  EXPECT_NEAR(ci[1], 2.0 + 0.5 * kNormalQuantile95TwoSided, kRoundOff);
}

// The mean of 30 normal values, bootstrapped over the values themselves.
struct MeanCase {
  std::vector<double> x;
  std::vector<std::vector<int>> units;
  double mean = 0;
  MeanCase() {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(1.0, 2.0);
    for (int i = 0; i < 30; ++i) {
      x.push_back(g(rng));
      units.push_back({i});
    }
    mean = std::accumulate(x.begin(), x.end(), 0.0) / 30.0;
  }
  std::optional<double> operator()(const std::vector<int>& use) const {
    double s = 0;
    for (int i : use) s += x[static_cast<std::size_t>(i)];
    return s / static_cast<double>(use.size());
  }
};

TEST(Bootstrap, IntervalOfAMean) {
  const MeanCase c;
  BootstrapOptions o;
  o.samples = 2000;
  o.small_sample_correction = false;
  const BootstrapResult r = percentile_bootstrap(c.units, c.mean, o, c);
  ASSERT_TRUE(r.enough);
  EXPECT_EQ(r.used, 2000);
  // The bootstrap sd of a mean of 30 values is sd(x) sqrt(29/30)/sqrt(30); sd(x) ~ 2: ~0.36.
  constexpr double kBootstrapNoise = 0.05;  // sd of a 2000-sample sd estimate (~2%) plus sd(x) sampling
  double ss = 0;
  for (double v : c.x) ss += (v - c.mean) * (v - c.mean);
  const double expected_sd = std::sqrt(ss / 30.0) / std::sqrt(30.0);
  EXPECT_NEAR(r.sd, expected_sd, kBootstrapNoise);
  EXPECT_NEAR(r.mean, c.mean, kBootstrapNoise);
  EXPECT_LT(r.interval[0], c.mean);
  EXPECT_GT(r.interval[1], c.mean);
  // Same seed, same samples; the widening scales the interval about the estimate.
  o.small_sample_correction = true;
  const BootstrapResult w = percentile_bootstrap(c.units, c.mean, o, c);
  const double widen = std::sqrt(30.0 / 29.0);
  EXPECT_NEAR(w.interval[0] - c.mean, widen * (r.interval[0] - c.mean), kRoundOff);
  EXPECT_NEAR(w.interval[1] - c.mean, widen * (r.interval[1] - c.mean), kRoundOff);
  EXPECT_EQ(w.sd, r.sd);
}

TEST(Bootstrap, TooFewConvergedSamples) {
  const MeanCase c;
  BootstrapOptions o;
  o.samples = 100;
  int calls = 0;
  const BootstrapResult r = percentile_bootstrap(c.units, c.mean, o, [&](const std::vector<int>& use) -> std::optional<double> {
    ++calls;
    if (calls % 10 != 0) return std::nullopt;  // 10 of 100 converge, below min_converged = 20
    return c(use);
  });
  EXPECT_EQ(calls, 100);
  EXPECT_EQ(r.used, 10);
  EXPECT_FALSE(r.enough);
}

}  // namespace
}  // namespace rodflow::stats
