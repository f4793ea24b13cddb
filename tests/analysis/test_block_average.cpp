// Block averaging: the autocorrelation time of white noise (0.5) and of an AR(1) series
// ((1+a)/(2(1-a))), error bars that shrink as 1/sqrt(T) on uncorrelated noise and match
// sigma/sqrt(N), the correct error of a correlated series, and BlockSeries' pair merging.
#include "rodflow/analysis/block_average.h"

#include <cmath>
#include <random>

#include "test_util.h"

namespace rodflow::analysis {
namespace {

constexpr double kWhiteTau = 0.05;  // mean of 20 tau_int of 4000 white samples: sd ~0.01, 5 sd
constexpr double kAr1Tau = 0.45;  // 10% of 4.5: Sokal's window truncates a little of the tail
constexpr double kErrorRatio = 0.2;  // 10% of 2: each mean error of 40 seeds is ~4% uncertain
constexpr double kRatioOfSums = 0.02;  // a ratio of sums over the whole series: sd ~0.5%, 4 sd

std::vector<double> white(std::size_t n, unsigned seed, double sigma = 1.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> x(n);
  for (double& v : x) v = 3.0 + g(rng);
  return x;
}

std::vector<double> ar1(std::size_t n, double a, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<double> x(n);
  double v = 0.0;
  for (std::size_t i = 0; i < 1000; ++i) v = a * v + g(rng);  // burn in
  for (double& xi : x) xi = v = a * v + g(rng);
  return x;
}

TEST(BlockAverage, WhiteNoiseTau) {
  double mean_tau = 0;
  for (unsigned s = 0; s < 20; ++s) mean_tau += integrated_autocorrelation_time(white(4000, s)) / 20;
  EXPECT_NEAR(mean_tau, 0.5, kWhiteTau);
}

TEST(BlockAverage, Ar1Tau) {
  const double a = 0.8;  // tau_int = (1 + a)/(2(1 - a)) = 4.5
  double mean_tau = 0;
  for (unsigned s = 0; s < 20; ++s) mean_tau += integrated_autocorrelation_time(ar1(20000, a, s)) / 20;
  EXPECT_NEAR(mean_tau, 4.5, kAr1Tau);  // 10%: Sokal's window truncates a little of the tail
}

TEST(BlockAverage, ErrorShrinksAsOneOverSqrtT) {
  // Over 40 seeds the mean error at 4T must be half that at T, and both equal sigma/sqrt(N)
  // (sd of a block-averaged error estimate with >= 8 blocks is ~25%; 40 seeds bring it to ~4%).
  const double sigma = 2.0;
  double e1 = 0, e4 = 0;
  for (unsigned s = 0; s < 40; ++s) {
    e1 += block_average(white(500, 100 + s, sigma)).error / 40;
    e4 += block_average(white(2000, 200 + s, sigma)).error / 40;
  }
  EXPECT_NEAR(e1 / e4, 2.0, kErrorRatio);
  EXPECT_NEAR(e1, sigma / std::sqrt(500.0), 0.12 * sigma / std::sqrt(500.0));
  EXPECT_NEAR(e4, sigma / std::sqrt(2000.0), 0.12 * sigma / std::sqrt(2000.0));
}

TEST(BlockAverage, CorrelatedSeriesError) {
  // The true standard error of the mean of AR(1) with unit innovations: sd(x) sqrt(2 tau / N),
  // sd(x)^2 = 1/(1 - a^2). A naive sigma/sqrt(N) would be 3x too small at a = 0.8.
  const double a = 0.8, n = 8000;
  const double truth = std::sqrt(1.0 / (1 - a * a)) * std::sqrt(2 * 4.5 / n);
  double e = 0;
  for (unsigned s = 0; s < 30; ++s) {
    const auto r = block_average(ar1(8000, a, 300 + s));
    EXPECT_GE(r.block_length, 20u);  // ceil(6 * ~4.5)
    EXPECT_FALSE(r.capped);
    e += r.error / 30;
  }
  EXPECT_NEAR(e, truth, 0.15 * truth);
}

TEST(BlockAverage, BlockLengthRule) {
  bool capped = false;
  EXPECT_EQ(block_length(0.5, 1000, 8, &capped), 3u);
  EXPECT_FALSE(capped);
  EXPECT_EQ(block_length(10.0, 1000, 8, &capped), 60u);
  EXPECT_EQ(block_length(10.0, 100, 8, &capped), 12u);
  EXPECT_TRUE(capped);
}

TEST(BlockSeries, MergesPairsAndKeepsSums) {
  BlockSeries s(2, 8);
  double total0 = 0, total1 = 0;
  for (int f = 0; f < 37; ++f) {
    auto rec = s.begin_frame();
    rec[0] += f;
    rec[1] += 1.0;
    total0 += f;
    total1 += 1.0;
  }
  EXPECT_EQ(s.frames(), 37u);
  EXPECT_LE(s.blocks(), 8u);
  EXPECT_EQ(s.frames_per_block(), 8u);  // 37 frames in at most 8 blocks
  const auto t = s.total();
  EXPECT_DOUBLE_EQ(t[0], total0);
  EXPECT_DOUBLE_EQ(t[1], total1);
  // Block 0 holds frames 0..7.
  EXPECT_DOUBLE_EQ(s.block(0)[0], 28.0);
  EXPECT_DOUBLE_EQ(s.block(0)[1], 8.0);
}

TEST(BlockSeries, RatioEstimatorError) {
  // Per frame: n_t ~ Poisson-ish counts and sum of n_t values of sd sigma; the ratio estimator
  // sum/n has standard error sigma/sqrt(sum n).
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(1.5, 0.5);
  std::uniform_int_distribution<int> cnt(5, 15);
  double e = 0, n_total = 0;
  for (int rep = 0; rep < 20; ++rep) {
    BlockSeries s(2);
    n_total = 0;
    for (int f = 0; f < 400; ++f) {
      auto rec = s.begin_frame();
      const int n = cnt(rng);
      for (int i = 0; i < n; ++i) rec[0] += g(rng);
      rec[1] += n;
      n_total += n;
    }
    const auto r = block_estimate(s, [](std::span<const double> x) { return std::vector<double>{x[0] / x[1]}; });
    ASSERT_EQ(r.size(), 1u);
    EXPECT_NEAR(r[0].value, 1.5, kRatioOfSums);
    e += r[0].error / 20;
  }
  EXPECT_NEAR(e, 0.5 / std::sqrt(n_total), 0.15 * 0.5 / std::sqrt(n_total));
}

// A range of base blocks is estimated as a series holding only those blocks would be, bit for
// bit (the drift test's halves, read in place); a range reaching the series' partial last block
// leaves that block out as the whole series does.
TEST(BlockSeries, RangeEstimatesAsASeriesOfItsBlocks) {
  const std::vector<double> x = ar1(300, 0.8, 11);
  BlockSeries whole(2), second_half(2);
  for (std::size_t f = 0; f < x.size(); ++f) {
    for (BlockSeries* s : {&whole, f >= 150 ? &second_half : nullptr})
      if (s) {
        auto rec = s->begin_frame();
        rec[0] += x[f];
        rec[1] += 1.0;
      }
  }
  const Estimator mean = [](std::span<const double> r) { return std::vector<double>{r[0] / r[1]}; };
  auto expect_same = [](const BlockResult& a, const BlockResult& b) {
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ(a.error, b.error);
    EXPECT_EQ(a.tau_int, b.tau_int);
    EXPECT_EQ(a.block_length, b.block_length);
    EXPECT_EQ(a.blocks, b.blocks);
  };
  expect_same(block_estimate(whole, mean, 8, {150, 150})[0], block_estimate(second_half, mean)[0]);
  expect_same(block_estimate(whole, mean, 8, {0, 1000})[0], block_estimate(whole, mean)[0]);  // clamped
  EXPECT_EQ(whole.frames(150, 150), 150u);
  EXPECT_EQ(whole.total(150, 150), second_half.total());
  // 301 frames in blocks of 2 (200 base blocks at most, merged once): the last block holds one
  // frame, and a range ending there leaves it out.
  BlockSeries merged(1, 200);
  for (std::size_t f = 0; f < 301; ++f) merged.begin_frame()[0] += 1.0;
  ASSERT_EQ(merged.frames_per_block(), 2u);
  ASSERT_EQ(merged.blocks(), 151u);
  const Estimator sum = [](std::span<const double> r) { return std::vector<double>{r[0]}; };
  EXPECT_EQ(block_estimate(merged, sum, 8, {100, 51})[0].value, 101.0);  // the total of the range
  EXPECT_EQ(block_estimate(merged, sum, 8, {100, 51})[0].blocks, block_estimate(merged, sum, 8, {100, 50})[0].blocks);
}

}  // namespace
}  // namespace rodflow::analysis
