// The drift test (analysis/drift_test.h): on plain series, a linear drift is flagged and
// stationary correlated noise is flagged at about the nominal 5% rate (400 fixed-seed series, a
// binomial band); the z is NaN when a half is too short, the noise is zero or the estimator has no
// value; the verdict rules; and through the case analysis on synthetic trajectories: slices whose
// S drifts are flagged and stationary ones are not, k is not tested where the shear rate is not
// resolved from zero, and a window too short for the test leaves every slice untested (not steady).
#include "rodflow/analysis/drift_test.h"

#include <cmath>
#include <limits>
#include <random>

#include "rodflow/analysis/case_analysis.h"
#include "synthetic_trajectory.h"
#include "test_util.h"

namespace rodflow::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A series of records [frames, sum x] and the estimator x / frames (the window mean of x).
BlockSeries scalar_series(const std::vector<double>& x) {
  BlockSeries s(2);
  for (double v : x) {
    auto r = s.begin_frame();
    r[0] += 1.0;
    r[1] += v;
  }
  return s;
}
const Estimator kMean = [](std::span<const double> r) { return std::vector<double>{r[1] / r[0]}; };

// AR(1) noise x_t = rho x_{t-1} + sqrt(1 - rho^2) e_t (unit variance, tau_int = 1/2 + rho/(1 - rho)).
std::vector<double> ar1(std::mt19937_64& rng, std::size_t n, double rho) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(n);
  double prev = g(rng);
  for (double& v : x) v = prev = rho * prev + std::sqrt(1.0 - rho * rho) * g(rng);
  return x;
}

TEST(DriftTest, LinearDriftIsFlagged) {
  std::mt19937_64 rng(11);
  std::vector<double> x = ar1(rng, 400, 0.5);
  // S-like: 0.6 rising by 0.2 over the window, noise sd 0.1. The halves' means differ by 0.1;
  // their errors are ~0.012 without the trend (sd sqrt(2 tau_int / 200 frames)) and larger with
  // it (the trend inside each half adds to the block spread), so z ~ 4-6: well past 2.
  for (std::size_t t = 0; t < x.size(); ++t) x[t] = 0.1 * x[t] + 0.6 + 0.2 * static_cast<double>(t) / 400.0;
  const auto c = compare_window_halves(scalar_series(x), kMean, 8);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_GT(c[0].z, 3.0);
  EXPECT_FALSE(drift_verdict(c[0].z, kNaN, 2.0).steady);
  EXPECT_GT(c[0].second.value, c[0].first.value);
  EXPECT_GE(c[0].first.blocks, 8u);
  EXPECT_GE(c[0].second.blocks, 8u);
}

TEST(DriftTest, StationarySeriesAreFlaggedAtTheNominalRate) {
  // 400 stationary AR(1) series (rho = 0.5: correlated, as DEM frames are). Under stationarity z
  // is close to a standard normal, P(|z| > 2) = 4.6% (a little more with ~20 blocks per half:
  // Student t). Binomial sd of the rate over 400 series: sqrt(0.05 * 0.95 / 400) = 1.1%; the band
  // [1.5%, 9.5%] is the nominal rate -3 sd to +4 sd (the upper side leaves room for the t tails).
  constexpr std::size_t kSeries = 400;
  constexpr double kLowRate = 0.015, kHighRate = 0.095;
  std::mt19937_64 rng(2026);
  std::size_t flagged = 0, finite = 0;
  double sum_z2 = 0.0;
  for (std::size_t i = 0; i < kSeries; ++i) {
    const auto c = compare_window_halves(scalar_series(ar1(rng, 400, 0.5)), kMean, 8);
    if (!std::isfinite(c[0].z)) continue;
    ++finite;
    sum_z2 += c[0].z * c[0].z;
    flagged += drift_verdict(c[0].z, kNaN, 2.0).steady ? 0 : 1;
  }
  ASSERT_EQ(finite, kSeries);
  const double rate = static_cast<double>(flagged) / kSeries;
  std::printf("stationary series flagged: %zu of %zu (%.1f%%), <z^2> = %.2f\n", flagged, kSeries, 100 * rate,
              sum_z2 / kSeries);
  EXPECT_GE(rate, kLowRate);
  EXPECT_LE(rate, kHighRate);
}

TEST(DriftTest, NotComputableIsNaN) {
  std::mt19937_64 rng(5);
  // Halves of 7 base blocks, fewer than min_blocks = 8.
  EXPECT_TRUE(std::isnan(compare_window_halves(scalar_series(ar1(rng, 15, 0.0)), kMean, 8)[0].z));
  // Exactly 8 per half is enough.
  EXPECT_TRUE(std::isfinite(compare_window_halves(scalar_series(ar1(rng, 16, 0.0)), kMean, 8)[0].z));
  // No noise: zero errors, nothing to judge a difference against.
  EXPECT_TRUE(std::isnan(compare_window_halves(scalar_series(std::vector<double>(64, 0.3)), kMean, 8)[0].z));
  // An estimator without a value.
  const Estimator none = [](std::span<const double>) { return std::vector<double>{kNaN}; };
  EXPECT_TRUE(std::isnan(compare_window_halves(scalar_series(ar1(rng, 64, 0.0)), none, 8)[0].z));
  // An empty series.
  EXPECT_TRUE(compare_window_halves(BlockSeries(2), kMean, 8).empty() ||
              std::isnan(compare_window_halves(BlockSeries(2), kMean, 8)[0].z));
  BlockResult a, b;
  a.value = 1.0, a.error = kNaN, b.value = 2.0, b.error = 0.1;
  EXPECT_TRUE(std::isnan(drift_z_score(a, b)));
  a.error = 0.1;
  EXPECT_NEAR(drift_z_score(a, b), 1.0 / std::sqrt(0.02), 1e-12);
}

TEST(DriftTest, VerdictRules) {
  const DriftVerdict both_nan = drift_verdict(kNaN, kNaN, 2.0);
  EXPECT_FALSE(both_nan.tested);
  EXPECT_FALSE(both_nan.steady);  // untested does not pass as steady
  EXPECT_TRUE(drift_verdict(1.9, kNaN, 2.0).steady);
  EXPECT_TRUE(drift_verdict(kNaN, -2.0, 2.0).steady);
  EXPECT_FALSE(drift_verdict(0.1, -2.1, 2.0).steady);
  EXPECT_TRUE(drift_verdict(0.1, -2.1, 2.0).tested);
  EXPECT_FALSE(drift_verdict(2.5, 0.0, 2.0).steady);
  EXPECT_TRUE(drift_verdict(2.5, 0.0, 3.0).steady);
}

// Through the case analysis: 10 slices of 40 bodies (2 d each), a linear shear v_x = 1 - z/20
// with noise, spins omega_y = dv_x/dz / 2 with noise (k = 1/2), axes at +-a about the flow.
constexpr std::size_t kPerSlice = 40;
constexpr std::size_t kSlices = 10;

struct DriftCase {
  std::size_t frames = 96;
  double shear = -1.0 / 20.0;  // dv_x/dz
  // The half-angle a of the axes' spread in slice k at frame f (degrees).
  std::function<double(std::size_t k, std::size_t f)> spread = [](std::size_t, std::size_t) { return 30.0; };
};

CaseResult run_drift_case(const DriftCase& dc) {
  test::SyntheticScene scene;
  scene.aspect_ratio = 2.0;
  const auto h = test::make_header(scene, kSlices * kPerSlice);
  std::vector<double> times;
  for (std::size_t f = 0; f < dc.frames; ++f) times.push_back(static_cast<double>(f));
  AnalysisOptions o;
  o.strain_kinematic = 0.0;
  o.strain_orientation = 0.0;
  o.window_start = 0.0;
  CaseAnalysis a(h, times, o);
  std::mt19937_64 rng(77);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t f = 0; f < dc.frames; ++f)
    a.accumulate(test::make_frame(h, scene, times[f], [&](std::size_t i, test::BodyState& b) {
      const std::size_t k = i / kPerSlice, j = i % kPerSlice;
      const double z = 2.0 * static_cast<double>(k) + (static_cast<double>(j) + 0.5) * 2.0 / kPerSlice;
      b.position = {0.37 * static_cast<double>(i % 31), 2.0 + 6.0 * static_cast<double>((i * 7) % 13) / 12.0, z};
      b.velocity = {1.0 + dc.shear * z + 0.05 * g(rng), 0.0, 0.0};
      b.omega = {0.0, dc.shear / 2 + 0.05 * g(rng), 0.0};
      const double sign = j % 2 == 0 ? 1.0 : -1.0;
      b.axis = test::in_plane_axis(sign * dc.spread(k, f) + 8.0 * g(rng));
    }));
  return a.reduce();
}

TEST(DriftTest, CaseAnalysisFlagsDriftingSlicesOnly) {
  DriftCase dc;
  // Slices 0-4: the spread opens from 20 to 40 degrees over the window (S_planar falls from
  // about 0.85 to 0.5); slices 5-9: a fixed 30 degrees.
  dc.spread = [&](std::size_t k, std::size_t f) {
    return k < 5 ? 20.0 + 20.0 * static_cast<double>(f) / static_cast<double>(dc.frames) : 30.0;
  };
  const CaseResult r = run_drift_case(dc);
  const Profiles& P = r.profiles;
  ASSERT_EQ(P.S_drift_z.size(), kSlices);
  for (std::size_t k = 0; k < kSlices; ++k) {
    EXPECT_EQ(P.drift_tested[k], 1) << k;
    ASSERT_TRUE(std::isfinite(P.k_drift_z[k])) << k;
    // Stationary spins: 4 sd is a false alarm in 6e-5 of slices.
    EXPECT_LT(std::abs(P.k_drift_z[k]), 4.0) << k;
    if (k < 5) {
      EXPECT_LT(P.S_drift_z[k], -5.0) << k;  // S falls
      EXPECT_EQ(P.steady_ok[k], 0) << k;
    } else {
      EXPECT_LT(std::abs(P.S_drift_z[k]), 4.0) << k;
    }
  }
  const DriftSummary& D = r.global.drift;
  EXPECT_EQ(D.tested, kSlices);
  EXPECT_GE(D.flagged, 5u);
  EXPECT_EQ(D.admitted_tested, kSlices);  // thresholds 0: every slice is admitted
  EXPECT_GT(D.max_abs_z, 5.0);
  EXPECT_EQ(D.max_abs_z, D.admitted_max_abs_z);
}

TEST(DriftTest, UnresolvedShearLeavesKUntested) {
  DriftCase dc;
  dc.shear = 0.0;  // plug flow: k = omega_y / (dv_x/dz) is undefined
  const CaseResult r = run_drift_case(dc);
  for (std::size_t k = 0; k < kSlices; ++k) {
    EXPECT_TRUE(std::isnan(r.profiles.k_drift_z[k])) << k;
    EXPECT_TRUE(std::isfinite(r.profiles.S_drift_z[k])) << k;
    EXPECT_EQ(r.profiles.drift_tested[k], 1) << k;
  }
}

TEST(DriftTest, ShortWindowIsUntestedNotSteady) {
  DriftCase dc;
  dc.frames = 12;  // halves of 6 frames < min_blocks = 8
  const CaseResult r = run_drift_case(dc);
  for (std::size_t k = 0; k < kSlices; ++k) {
    EXPECT_TRUE(std::isnan(r.profiles.S_drift_z[k]) && std::isnan(r.profiles.k_drift_z[k])) << k;
    EXPECT_EQ(r.profiles.drift_tested[k], 0) << k;
    EXPECT_EQ(r.profiles.steady_ok[k], 0) << k;
  }
  EXPECT_EQ(r.global.drift.tested, 0u);
  EXPECT_EQ(r.global.drift.flagged, 0u);
  EXPECT_TRUE(std::isnan(r.global.drift.max_abs_z));
}

}  // namespace
}  // namespace rodflow::analysis
