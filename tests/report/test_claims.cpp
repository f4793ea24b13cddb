// Tests of the claims table (report/claims.h): each rule gives "reproduced" on numbers shaped like
// the paper's, "not reproduced" when the numbers contradict the claim, and "not tested" when the
// cases it needs are missing; replicas are averaged with their spread as the error.
#include "rodflow/report/claims.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rodflow::report {
namespace {

constexpr double kRoundOff = 1e-12;  // a mean and standard deviation of three doubles

ClaimRealisation base_case(const std::string& group, double R, double S, double phi, double theta, double k) {
  ClaimRealisation r;
  r.name = group;
  r.group = group;
  r.kind = "cs";
  r.R = R;
  r.mu_p = 0.3, r.mu_w = 0.3, r.ly = 10, r.m_tilde = 1.2, r.v_tilde = 1;
  r.S = S, r.S_err = 0.005;
  r.phi = phi, r.phi_err = 0.002;
  r.theta_bar = theta, r.theta_bar_err = 0.3;
  r.k = k, r.k_err = 0.004;
  return r;
}

// The paper's trends: S rises and saturates, phi peaks at 1.5, theta_bar shrinks, k falls.
std::vector<ClaimRealisation> paper_like_series() {
  return {base_case("R1", 1.0, 0.05, 0.60, -20, 0.50), base_case("R1.5", 1.5, 0.40, 0.64, -14, 0.40),
          base_case("R2", 2.0, 0.60, 0.62, -9, 0.33), base_case("R3", 3.0, 0.72, 0.60, -6, 0.29),
          base_case("R4", 4.0, 0.76, 0.58, -5, 0.27)};
}

const ClaimResult& claim(const std::vector<ClaimResult>& r, int number) { return r.at(static_cast<std::size_t>(number - 1)); }

TEST(Claims, ElevenClaimsInOrderAllUntestedWithoutData) {
  const auto r = evaluate_claims({});
  ASSERT_EQ(r.size(), 11u);
  for (int i = 1; i <= 11; ++i) {
    EXPECT_EQ(claim(r, i).number, i);
    EXPECT_EQ(claim(r, i).verdict, Verdict::kNotTested) << i;
    EXPECT_FALSE(claim(r, i).measured.empty()) << "claim " << i << " says why it is not tested";
  }
  EXPECT_EQ(claims_table(r).rows.size(), 11u);
}

TEST(Claims, ReplicasAveragedWithTheirSpread) {
  std::vector<ClaimRealisation> rs;
  for (double S : {0.60, 0.62, 0.64}) {
    rs.push_back(base_case("R2", 2.0, S, 0.6, -9, 0.33));
    rs.back().name = "R2.r" + std::to_string(rs.size());
  }
  const auto g = claim_groups(rs);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].realisations, 3);
  EXPECT_NEAR(g[0].S.value, 0.62, kRoundOff);
  EXPECT_NEAR(g[0].S.error, 0.02 / std::sqrt(3.0), kRoundOff);  // sd 0.02 between replicas, n = 3
  // Identical replicas: the error does not fall below the block error / sqrt(n).
  for (auto& r : rs) r.S = 0.62;
  EXPECT_NEAR(claim_groups(rs)[0].S.error, 0.005 / std::sqrt(3.0), kRoundOff);
}

TEST(Claims, RSeriesTrendsReproduced) {
  ClaimInputs in;
  in.realisations = paper_like_series();
  const auto r = evaluate_claims(in);
  EXPECT_EQ(claim(r, 4).verdict, Verdict::kReproduced) << claim(r, 4).measured;
  EXPECT_EQ(claim(r, 5).verdict, Verdict::kReproduced) << claim(r, 5).measured;
  EXPECT_EQ(claim(r, 9).verdict, Verdict::kReproduced) << claim(r, 9).measured;
  EXPECT_EQ(claim(r, 11).verdict, Verdict::kReproduced) << claim(r, 11).measured;
}

TEST(Claims, RSeriesAtTheDriveMostCasesShare) {
  ClaimInputs in;
  in.realisations = paper_like_series();
  for (auto& c : in.realisations) c.v_tilde = 2;  // a reduced campaign driven twice as fast
  auto slow = base_case("R2_V1", 2.0, 0.1, 0.5, 0, 0.45);  // would break every trend if it counted
  in.realisations.push_back(slow);
  const auto r = evaluate_claims(in);
  EXPECT_EQ(claim(r, 4).verdict, Verdict::kReproduced) << claim(r, 4).measured;
  EXPECT_EQ(claim(r, 11).verdict, Verdict::kReproduced) << claim(r, 11).measured;
}

TEST(Claims, RSeriesContradictionsNotReproduced) {
  ClaimInputs in;
  in.realisations = paper_like_series();
  for (auto& c : in.realisations) {
    if (c.R > 1) c.S = 0.3 + 0.1 * c.R;  // linear: no saturation
    c.phi = 0.70 - 0.02 * c.R;            // monotonic
    if (c.R > 1) c.k = 0.31;              // flat in R beyond the spheres' 0.5
  }
  const auto r = evaluate_claims(in);
  EXPECT_EQ(claim(r, 4).verdict, Verdict::kNotReproduced);
  EXPECT_EQ(claim(r, 5).verdict, Verdict::kNotReproduced);
  EXPECT_EQ(claim(r, 11).verdict, Verdict::kNotReproduced);
}

TEST(Claims, PhiMaximumNeedsRBracketingOnePointFive) {
  ClaimInputs in;
  in.realisations = {paper_like_series()[2], paper_like_series()[3], paper_like_series()[4]};
  EXPECT_EQ(claim(evaluate_claims(in), 5).verdict, Verdict::kNotTested);
}

TEST(Claims, CasesOffTheBaseParametersStayOutOfTheRSeries) {
  ClaimInputs in;
  in.realisations = paper_like_series();
  in.realisations[3].mu_p = 0.1;  // R = 3 now belongs to no series
  in.realisations[4].kind = "ss";
  const auto r = evaluate_claims(in);
  EXPECT_EQ(claim(r, 4).verdict, Verdict::kNotTested) << claim(r, 4).measured;  // R = 1.5, 2 only
}

TEST(Claims, Spheres) {
  ClaimInputs in;
  auto s = base_case("R1_mu0.3", 1.0, 0.05, 0.6, 0, 0.497);
  in.realisations = {s};
  EXPECT_EQ(claim(evaluate_claims(in), 3).verdict, Verdict::kNotTested);  // one mu_p only
  auto s1 = s;
  s1.group = s1.name = "R1_mu0.1";
  s1.mu_p = 0.1;
  s1.k = 0.503;
  in.realisations.push_back(s1);
  EXPECT_EQ(claim(evaluate_claims(in), 3).verdict, Verdict::kReproduced);
  in.realisations[1].k = 0.44;  // 12% slow, 15 sigma
  EXPECT_EQ(claim(evaluate_claims(in), 3).verdict, Verdict::kNotReproduced);
}

TEST(Claims, FrictionSeries) {
  ClaimInputs in;
  auto lo = base_case("R2_mu0.1", 2.0, 0.70, 0.63, -8, 0.28);
  lo.mu_p = 0.1;
  auto mid = base_case("R2", 2.0, 0.60, 0.62, -9, 0.33);
  auto hi = base_case("R2_mu1", 2.0, 0.52, 0.60, -11, 0.37);
  hi.mu_p = 1.0;
  in.realisations = {hi, lo, mid};
  EXPECT_EQ(claim(evaluate_claims(in), 6).verdict, Verdict::kReproduced);
  in.realisations[0].k = 0.30;  // faster at high friction no more
  const auto r = evaluate_claims(in);
  EXPECT_EQ(claim(r, 6).verdict, Verdict::kNotReproduced);
  EXPECT_NE(claim(r, 6).rule.find("failed: k"), std::string::npos) << claim(r, 6).rule;
}

// No orientation_ok slice at mu_p = 1 (S and phi unknown there): S and phi are judged over the
// two mu_p values that have them, k over all three; with S known at one mu_p only, not tested.
TEST(Claims, FrictionSeriesOverTheKnownValues) {
  ClaimInputs in;
  auto lo = base_case("R2_mu0.1", 2.0, 0.70, 0.63, -8, 0.28);
  lo.mu_p = 0.1;
  auto mid = base_case("R2", 2.0, 0.60, 0.62, -9, 0.33);
  auto hi = base_case("R2_mu1", 2.0, NAN, NAN, NAN, 0.37);
  hi.mu_p = 1.0;
  in.realisations = {hi, lo, mid};
  EXPECT_EQ(claim(evaluate_claims(in), 6).verdict, Verdict::kReproduced) << claim(evaluate_claims(in), 6).rule;
  in.realisations[1].S = NAN;
  EXPECT_EQ(claim(evaluate_claims(in), 6).verdict, Verdict::kNotTested);
}

TEST(Claims, WallFrictionWidthAndMassLeavePdfAlone) {
  ClaimInputs in;
  auto base = base_case("R2", 2.0, 0.60, 0.62, -9, 0.33);
  auto muw = base_case("R2_muw0.1", 2.0, 0.605, 0.61, -9.2, 0.34);
  muw.mu_w = 0.1;
  auto wide = base_case("R2_Ly20", 2.0, 0.598, 0.62, -8.9, 0.33);
  wide.ly = 20;
  in.realisations = {base, muw, wide};
  EXPECT_EQ(claim(evaluate_claims(in), 7).verdict, Verdict::kReproduced);
  in.realisations[2].S = 0.70;
  EXPECT_EQ(claim(evaluate_claims(in), 7).verdict, Verdict::kNotReproduced);
  EXPECT_EQ(claim(evaluate_claims(in), 8).verdict, Verdict::kNotTested);
  auto narrow = base_case("R2_Ly5", 2.0, 0.66, 0.6, -7, 0.31);
  narrow.ly = 5;
  in.realisations.push_back(narrow);
  const auto r = evaluate_claims(in);
  EXPECT_EQ(claim(r, 8).verdict, Verdict::kReproduced);
  in.realisations.back().S = 0.60, in.realisations.back().theta_bar = -9, in.realisations.back().k = 0.33;
  EXPECT_EQ(claim(evaluate_claims(in), 8).verdict, Verdict::kNotReproduced);
}

ExponentFit fit(double b, double err) {
  ExponentFit f;
  f.ok = true, f.b = b, f.b_err = err, f.ci_lo = b - 1.96 * err, f.ci_hi = b + 1.96 * err, f.realisations = 9;
  return f;
}

TEST(Claims, ExponentClaims) {
  ClaimInputs in;
  in.all = fit(2.55, 0.1);
  in.by_flow["cs"] = fit(2.5, 0.12);
  EXPECT_EQ(claim(evaluate_claims(in), 1).verdict, Verdict::kNotTested);  // one flow only
  in.by_flow["ss"] = fit(2.7, 0.15);
  in.by_flow["ssh"] = fit(2.6, 0.2);
  EXPECT_EQ(claim(evaluate_claims(in), 1).verdict, Verdict::kReproduced);
  in.by_flow["ssh"] = fit(3.6, 0.1);  // 6 sigma from cs
  EXPECT_EQ(claim(evaluate_claims(in), 1).verdict, Verdict::kNotReproduced);
  in.all = fit(2.1, 0.1);
  in.by_flow.erase("ssh");
  EXPECT_EQ(claim(evaluate_claims(in), 1).verdict, Verdict::kNotReproduced);  // 2.6 outside

  EXPECT_EQ(claim(evaluate_claims(in), 2).verdict, Verdict::kNotTested);
  in.by_flow["ss_no_gravity"] = fit(2.85, 0.1);
  EXPECT_EQ(claim(evaluate_claims(in), 2).verdict, Verdict::kReproduced);
  in.by_flow["ss_no_gravity"] = fit(2.3, 0.1);
  EXPECT_EQ(claim(evaluate_claims(in), 2).verdict, Verdict::kNotReproduced);
  ExponentFit failed;  // e.g. one slice left after the drift test
  failed.drifting = 7, failed.why = "one slice";
  in.by_flow["ss_no_gravity"] = failed;
  const ClaimResult c2 = claim(evaluate_claims(in), 2);
  EXPECT_EQ(c2.verdict, Verdict::kNotTested);
  EXPECT_NE(c2.measured.find("7 slices left out by the drift test; one slice"), std::string::npos) << c2.measured;
}

TEST(Claims, Relations) {
  ClaimInputs in;
  in.relations = {{"eq2", true, 1.1, 0.02}, {"jeffery", true, 8.0, 0.2}, {"talbot", true, 5.0, 0.1}};
  EXPECT_EQ(claim(evaluate_claims(in), 10).verdict, Verdict::kReproduced);
  in.relations[2].chi2_dof = 1.3;  // Talbot collapses as well as Eq. 2
  EXPECT_EQ(claim(evaluate_claims(in), 10).verdict, Verdict::kNotReproduced);
  in.relations.pop_back();
  in.relations[1].chi2_dof = 8.0;
  EXPECT_EQ(claim(evaluate_claims(in), 10).verdict, Verdict::kNotTested);  // Talbot missing
}

}  // namespace
}  // namespace rodflow::report
