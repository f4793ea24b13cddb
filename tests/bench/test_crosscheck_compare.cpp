// The 2 sigma verdict of the cross-check (rodflow/bench/crosscheck_compare.h) on constructed
// numbers: the boundary |Δ| = 2 σ_c agrees, just above disagrees, a missing value or error is
// n/a; slices are compared where both analyses have bodies, then the three global quantities.
#include "rodflow/bench/crosscheck_compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rodflow::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRoundOff = 1e-12;  // one sqrt and a few products of O(1) numbers

ComparisonRow row(double a, double a_err, double b, double b_err) { return {"q", 1.0, a, a_err, b, b_err}; }

TEST(CrosscheckCompare, CombinedSigmaAndScore) {
  const ComparisonRow r = row(1.0, 0.3, 0.5, 0.4);
  EXPECT_NEAR(r.sigma(), 0.5, kRoundOff);
  EXPECT_NEAR(r.difference(), 0.5, kRoundOff);
  EXPECT_NEAR(r.score(), 1.0, kRoundOff);
  EXPECT_TRUE(r.agree());
  EXPECT_EQ(r.verdict(), "agree");
}

TEST(CrosscheckCompare, TwoSigmaIsTheBoundary) {
  // sigma_c = 0.5 exactly (0.3, 0.4): |Δ| = 1.0 agrees, 1.0 + 1e-9 does not.
  EXPECT_EQ(row(1.0, 0.3, 0.0, 0.4).verdict(), "agree");
  EXPECT_EQ(row(1.0 + 1e-9, 0.3, 0.0, 0.4).verdict(), "DISAGREE");
  EXPECT_EQ(row(-1.0 - 1e-9, 0.3, 0.0, 0.4).verdict(), "DISAGREE");  // the sign does not matter
}

TEST(CrosscheckCompare, MissingValuesOrErrorsAreNotComparable) {
  EXPECT_EQ(row(kNaN, 0.1, 1.0, 0.1).verdict(), "n/a");
  EXPECT_EQ(row(1.0, 0.1, kNaN, 0.1).verdict(), "n/a");
  EXPECT_EQ(row(1.0, kNaN, 1.0, 0.1).verdict(), "n/a");
  EXPECT_EQ(row(1.0, 0.0, 1.0, 0.0).verdict(), "n/a");  // no error at all: no verdict
  EXPECT_FALSE(row(1.0, 0.0, 1.0, 0.0).agree());
}

analysis::CaseResult two_slices(double v0, double v1, double n0) {
  analysis::CaseResult r;
  analysis::Profiles& p = r.profiles;
  p.z = {1.0, 3.0};
  p.n = {n0, 5.0};
  for (auto* column : {&p.v, &p.omega_paper, &p.gdot, &p.S, &p.theta_bar}) *column = {v0, v1};
  for (auto* column : {&p.v_err, &p.omega_err, &p.gdot_err, &p.S_err, &p.theta_bar_err}) *column = {0.1, 0.1};
  r.global.S = 0.5;
  r.global.S_err = 0.01;
  r.global.theta_bar = 10;
  r.global.theta_bar_err = 1;
  r.global.k = -0.4;
  r.global.k_err = 0.02;
  return r;
}

TEST(CrosscheckCompare, SlicesWithBodiesInBothThenTheGlobals) {
  const analysis::CaseResult a = two_slices(1.0, 2.0, 5.0), b = two_slices(1.0, 3.0, 0.0);  // b's slice 0 is empty
  const std::vector<ComparisonRow> rows = compare_analyses(a, b);
  ASSERT_EQ(rows.size(), compared_profiles().size() + 3);  // slice 1 of each profile, then S, theta_bar, k
  EXPECT_EQ(rows[0].quantity, "v");
  EXPECT_EQ(rows[0].z, 3.0);
  EXPECT_EQ(rows[0].verdict(), "DISAGREE");  // |2 - 3| = 1 > 2 sqrt(0.02)
  EXPECT_EQ(rows[4].quantity, "theta_bar");
  EXPECT_EQ(rows[5].quantity, "S (global)");
  EXPECT_TRUE(std::isnan(rows[5].z));
  EXPECT_EQ(rows[7].quantity, "k (global)");
  EXPECT_EQ(rows[7].verdict(), "agree");
  const Tally t = tally(rows);
  EXPECT_EQ(t.comparable, rows.size());
  EXPECT_EQ(t.agree, 3u);
}

TEST(CrosscheckCompare, SlicesWithNoValueOnEitherSideAreLeftOut) {
  analysis::CaseResult a = two_slices(kNaN, kNaN, 5.0), b = two_slices(kNaN, kNaN, 5.0);
  EXPECT_EQ(compare_analyses(a, b).size(), 3u);  // only the globals
}

}  // namespace
}  // namespace rodflow::bench
