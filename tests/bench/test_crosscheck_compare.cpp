// The 2 sigma verdict of the cross-check (rodflow/bench/crosscheck_compare.h) on constructed
// realisations: the statistics of one engine's realisations, agreement judged on the realisation
// spread (two engines that agree although their block errors would say not, and two that do
// not), the single-realisation fallback to block errors with its boundary |Δ| = 2 σ_c, missing
// values, and the rows built from per-realisation analyses.
#include "rodflow/bench/crosscheck_compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rodflow::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRoundOff = 1e-12;  // sums, one sqrt and a few products of O(1) numbers

RealisationEstimate one(double value, double error) { return {{value}, {error}}; }
ComparisonRow row(RealisationEstimate a, RealisationEstimate b) { return {"q", 1.0, std::move(a), std::move(b)}; }

TEST(CrosscheckCompare, RealisationStatistics) {
  const RealisationEstimate e{{1.0, 2.0, 3.0, kNaN}, {0.1, 0.2, 0.3, 0.4}};  // the NaN realisation is left out
  EXPECT_EQ(e.count(), 3u);
  EXPECT_NEAR(e.mean(), 2.0, kRoundOff);
  EXPECT_NEAR(e.spread(), 1.0, kRoundOff);  // n - 1 in the denominator
  EXPECT_NEAR(e.standard_error(), 1.0 / std::sqrt(3.0), kRoundOff);
  EXPECT_NEAR(e.mean_block_error(), 0.2, kRoundOff);  // not the NaN realisation's 0.4
  EXPECT_NEAR(e.spread_ratio(), 5.0, kRoundOff);
  EXPECT_NEAR(e.error(), e.standard_error(), kRoundOff);
}

TEST(CrosscheckCompare, OneRealisationHasNoSpreadAndFallsBackToItsBlockError) {
  const RealisationEstimate e = one(0.5, 0.03);
  EXPECT_TRUE(std::isnan(e.spread()));
  EXPECT_TRUE(std::isnan(e.spread_ratio()));
  EXPECT_NEAR(e.error(), 0.03, kRoundOff);
  const RealisationEstimate none{{kNaN}, {0.1}};
  EXPECT_EQ(none.count(), 0u);
  EXPECT_TRUE(std::isnan(none.mean()));
  EXPECT_TRUE(std::isnan(none.error()));
}

TEST(CrosscheckCompare, TheRealisationSpreadDecidesNotTheBlockErrors) {
  // Issue 13's two minimal_dem seeds of the CS R = 2 scene (S 0.367 and 0.337) and a third, each
  // with a block error of 0.005: they spread over 3 block errors. Another engine's three
  // realisations are 0.02 lower. On the standard errors of the means the engines agree (1.6
  // sigma_c); the single-run rule on block errors alone would call the same 0.02 a disagreement.
  const RealisationEstimate a{{0.367, 0.337, 0.352}, {0.005, 0.005, 0.005}};
  const RealisationEstimate b{{0.347, 0.317, 0.332}, {0.004, 0.004, 0.004}};
  const ComparisonRow r = row(a, b);
  EXPECT_EQ(r.basis(), RuleBasis::kRealisations);
  EXPECT_NEAR(a.spread(), 0.015, kRoundOff);
  EXPECT_NEAR(a.spread_ratio(), 3.0, 1e-9);
  EXPECT_NEAR(r.sigma(), std::sqrt(2.0) * 0.015 / std::sqrt(3.0), kRoundOff);
  EXPECT_NEAR(r.difference(), 0.02, kRoundOff);
  EXPECT_EQ(r.verdict(), "agree");
  const ComparisonRow single = row(one(0.352, 0.005), one(0.332, 0.004));  // 0.02 / 0.0064 = 3.1
  EXPECT_EQ(single.basis(), RuleBasis::kBlockErrors);
  EXPECT_EQ(single.verdict(), "DISAGREE");
}

TEST(CrosscheckCompare, MeansFurtherApartThanTheirStandardErrorsDisagree) {
  const RealisationEstimate a{{0.367, 0.337, 0.352}, {0.010, 0.010, 0.010}};
  const RealisationEstimate b{{0.317, 0.287, 0.302}, {0.010, 0.010, 0.010}};  // 0.05 lower: 4.1 sigma_c
  const ComparisonRow r = row(a, b);
  EXPECT_NEAR(r.score(), 0.05 / (std::sqrt(2.0) * 0.015 / std::sqrt(3.0)), 1e-9);
  EXPECT_EQ(r.verdict(), "DISAGREE");
}

TEST(CrosscheckCompare, SingleRealisationRuleAndItsBoundary) {
  // sigma_c = 0.5 exactly (0.3, 0.4): |Δ| = 1.0 agrees, 1.0 + 1e-9 does not, whatever the sign.
  const ComparisonRow r = row(one(1.0, 0.3), one(0.0, 0.4));
  EXPECT_EQ(r.basis(), RuleBasis::kBlockErrors);
  EXPECT_NEAR(r.sigma(), 0.5, kRoundOff);
  EXPECT_NEAR(r.score(), 2.0, kRoundOff);
  EXPECT_EQ(r.verdict(), "agree");
  EXPECT_EQ(row(one(1.0 + 1e-9, 0.3), one(0.0, 0.4)).verdict(), "DISAGREE");
  EXPECT_EQ(row(one(-1.0 - 1e-9, 0.3), one(0.0, 0.4)).verdict(), "DISAGREE");
}

TEST(CrosscheckCompare, MixedWhenOneEngineHasASingleFiniteRealisation) {
  const ComparisonRow r = row({{1.0, kNaN, kNaN}, {0.3, 0.1, 0.1}}, {{0.0, 0.6, -0.6}, {0.1, 0.1, 0.1}});
  EXPECT_EQ(r.basis(), RuleBasis::kMixed);
  // a: its one block error 0.3; b: sd 0.6 over three realisations, sem 0.6 / sqrt(3).
  EXPECT_NEAR(r.sigma(), std::sqrt(0.3 * 0.3 + 0.36 / 3.0), kRoundOff);
}

TEST(CrosscheckCompare, MissingValuesOrErrorsAreNotComparable) {
  EXPECT_EQ(row(one(kNaN, 0.1), one(1.0, 0.1)).verdict(), "n/a");
  EXPECT_EQ(row(one(1.0, 0.1), one(kNaN, 0.1)).verdict(), "n/a");
  EXPECT_EQ(row(one(1.0, kNaN), one(1.0, 0.1)).verdict(), "n/a");
  EXPECT_EQ(row(one(1.0, 0.0), one(1.0, 0.0)).verdict(), "n/a");  // no error at all: no verdict
  EXPECT_FALSE(row(one(1.0, 0.0), one(1.0, 0.0)).agree());
  // Identical realisations have no spread: sigma_c = 0, no verdict either.
  EXPECT_EQ(row({{1.0, 1.0}, {0.1, 0.1}}, {{1.0, 1.0}, {0.1, 0.1}}).verdict(), "n/a");
}

TEST(CrosscheckCompare, RuleBasisNames) {
  for (RuleBasis b : {RuleBasis::kRealisations, RuleBasis::kBlockErrors, RuleBasis::kMixed}) {
    RuleBasis back = RuleBasis::kMixed;
    ASSERT_TRUE(from_string(to_string(b), &back));
    EXPECT_EQ(back, b);
  }
  RuleBasis b = RuleBasis::kRealisations;
  EXPECT_FALSE(from_string("blocks", &b));
  EXPECT_EQ(b, RuleBasis::kRealisations);
}

analysis::CaseResult two_slices(double v0, double v1, double n0, double S) {
  analysis::CaseResult r;
  analysis::Profiles& p = r.profiles;
  p.z = {1.0, 3.0};
  p.n = {n0, 5.0};
  for (auto* column : {&p.v, &p.omega_paper, &p.gdot, &p.S, &p.theta_bar}) *column = {v0, v1};
  for (auto* column : {&p.v_err, &p.omega_err, &p.gdot_err, &p.S_err, &p.theta_bar_err}) *column = {0.1, 0.1};
  r.global.S = S;
  r.global.S_err = 0.01;
  r.global.theta_bar = 10;
  r.global.theta_bar_err = 1;
  r.global.k = -0.4;
  r.global.k_err = 0.02;
  return r;
}

TEST(CrosscheckCompare, RowsFromRealisations) {
  // Engine a: two realisations, slice 0 empty in the second. Engine b: slice 0 empty in both.
  const std::vector<analysis::CaseResult> a = {two_slices(1.0, 2.0, 5.0, 0.50), two_slices(7.0, 2.2, 0.0, 0.52)};
  const std::vector<analysis::CaseResult> b = {two_slices(1.0, 3.0, 0.0, 0.40), two_slices(1.0, 3.4, 0.0, 0.44)};
  const std::vector<ComparisonRow> rows = compare_realisations(a, b);
  ASSERT_EQ(rows.size(), compared_profiles().size() + 3);  // slice 1 of each profile, then S, theta_bar, k
  EXPECT_EQ(rows[0].quantity, "v");
  EXPECT_EQ(rows[0].z, 3.0);
  EXPECT_NEAR(rows[0].a.mean(), 2.1, kRoundOff);
  EXPECT_NEAR(rows[0].b.mean(), 3.2, kRoundOff);
  EXPECT_EQ(rows[0].verdict(), "DISAGREE");  // 1.1 against sqrt(0.1^2 + 0.2^2) = 0.22
  EXPECT_EQ(rows[4].quantity, "theta_bar");
  EXPECT_EQ(rows[5].quantity, "S (global)");
  EXPECT_TRUE(std::isnan(rows[5].z));
  EXPECT_EQ(rows[5].a.values, (std::vector<double>{0.50, 0.52}));
  EXPECT_EQ(rows[5].basis(), RuleBasis::kRealisations);
  EXPECT_EQ(rows[7].quantity, "k (global)");
  EXPECT_EQ(rows[7].verdict(), "n/a");  // identical k everywhere: no spread
  const Tally t = tally(rows);
  EXPECT_EQ(t.comparable, rows.size() - 2);  // theta_bar and k (global) have no spread
  EXPECT_EQ(t.by_realisations, t.comparable);
}

TEST(CrosscheckCompare, ASliceEmptyInOneRealisationCountsTheOthers) {
  const std::vector<analysis::CaseResult> a = {two_slices(1.0, 2.0, 5.0, 0.5), two_slices(7.0, 2.0, 0.0, 0.5)};
  const std::vector<analysis::CaseResult> b = {two_slices(1.5, 2.0, 5.0, 0.5), two_slices(1.7, 2.0, 5.0, 0.5)};
  const std::vector<ComparisonRow> rows = compare_realisations(a, b);
  EXPECT_EQ(rows[0].z, 1.0);
  EXPECT_EQ(rows[0].a.count(), 1u);  // the empty slice's 7.0 is not a value
  EXPECT_NEAR(rows[0].a.mean(), 1.0, kRoundOff);
  EXPECT_EQ(rows[0].basis(), RuleBasis::kMixed);
}

TEST(CrosscheckCompare, SlicesWithNoValueOnEitherSideAreLeftOut) {
  const std::vector<analysis::CaseResult> a = {two_slices(kNaN, kNaN, 5.0, 0.5)}, b = {two_slices(kNaN, kNaN, 5.0, 0.5)};
  EXPECT_EQ(compare_realisations(a, b).size(), 3u);  // only the globals
}

}  // namespace
}  // namespace rodflow::bench
