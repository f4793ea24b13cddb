// The spread between a case's realisations (report/case_spread.h): rows grouped by their group,
// mean, between-replica sd (n - 1), sem and mean block error checked against a hand computation;
// NaN values left out of their quantity; one replica gives no spread; case_row takes the group,
// replica and seed from the analysis file (the case name when there is no group).
#include <gtest/gtest.h>

#include <cmath>

#include "rodflow/report/case_spread.h"

namespace rodflow::report {
namespace {

constexpr double kRoundOff = 1e-12;  // sums of three doubles of order 1

CaseRow row(const std::string& group, double S, double S_err, double phi, double phi_err, double theta,
            double theta_err, double k, double k_err) {
  CaseRow r;
  r.group = group;
  r.S = S;
  r.S_err = S_err;
  r.phi = phi;
  r.phi_err = phi_err;
  r.theta_bar = theta;
  r.theta_bar_err = theta_err;
  r.k_analysis = k;
  r.k_analysis_err = k_err;
  r.k = 99;  // the fit's k: not what the spread uses
  return r;
}

TEST(CaseSpread, MeanSdSemAndBlockErrorByHand) {
  const double nan = std::nan("");
  const std::vector<CaseRow> rows = {
      row("cs_R2", 0.60, 0.010, 0.58, 0.002, -12.0, 0.5, 0.30, 0.01),
      row("cs_R1", 0.01, 0.001, 0.60, 0.001, 0.0, 1.0, 0.50, 0.02),
      row("cs_R2", 0.64, 0.012, nan, nan, -14.0, 0.7, 0.34, 0.01),
      row("cs_R2", 0.65, 0.011, 0.59, 0.004, -16.0, 0.6, 0.32, 0.01),
  };
  const std::vector<GroupSpread> g = case_spread(rows);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].group, "cs_R2");  // in the order of the first row
  EXPECT_EQ(g[1].group, "cs_R1");
  EXPECT_EQ(g[0].replicas, 3);
  // S: mean 0.63; deviations -0.03, 0.01, 0.02: sum of squares 0.0014, sd = sqrt(0.0014 / 2).
  const QuantitySpread& S = g[0].S;
  EXPECT_EQ(S.n, 3);
  EXPECT_NEAR(S.mean, 0.63, kRoundOff);
  EXPECT_NEAR(S.sd, std::sqrt(0.0007), kRoundOff);
  EXPECT_NEAR(S.sem, std::sqrt(0.0007 / 3), kRoundOff);
  EXPECT_NEAR(S.block_error, 0.011, kRoundOff);
  // phi: the NaN replica is left out: mean 0.585, sd = sqrt(2 * 0.005^2 / 1).
  const QuantitySpread& phi = g[0].phi;
  EXPECT_EQ(phi.n, 2);
  EXPECT_NEAR(phi.mean, 0.585, kRoundOff);
  EXPECT_NEAR(phi.sd, std::sqrt(0.00005), kRoundOff);
  EXPECT_NEAR(phi.block_error, 0.003, kRoundOff);
  // theta_bar: -14 +- 2 (deviations -2, 0, 2: sd = sqrt(8 / 2) = 2).
  EXPECT_NEAR(g[0].theta_bar.mean, -14.0, kRoundOff);
  EXPECT_NEAR(g[0].theta_bar.sd, 2.0, kRoundOff);
  EXPECT_NEAR(g[0].theta_bar.block_error, 0.6, kRoundOff);
  // k: the analysis's slope 0.32 +- 0.02, not the fit's.
  EXPECT_NEAR(g[0].k.mean, 0.32, kRoundOff);
  EXPECT_NEAR(g[0].k.sd, 0.02, kRoundOff);
  // One replica: a mean, no spread.
  EXPECT_EQ(g[1].S.n, 1);
  EXPECT_NEAR(g[1].S.mean, 0.01, kRoundOff);
  EXPECT_TRUE(std::isnan(g[1].S.sd));
  EXPECT_TRUE(std::isnan(g[1].S.sem));

  const DataTable data = spread_table(g, "planar");
  const Table t = data.display();
  ASSERT_EQ(t.rows.size(), 8u);  // 2 groups x S, phi, theta_bar, k
  EXPECT_EQ(t.header[4], "sd");
  // cs_R2 S: mean to the decimal place of the smaller of sd (0.026) and block error (0.011).
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"cs_R2", "S", "3", "0.630", "0.026", "0.015", "0.011", "2.4"}));
  EXPECT_EQ(t.rows[1][2], "2");  // phi over two replicas
  EXPECT_EQ(t.rows[4], (std::vector<std::string>{"cs_R1", "S", "1", "0.0100", "–", "–", "0.001", "–"}));
  // The CSV: full numbers, the row's unit, empty cells where there is no spread.
  const std::string csv = to_csv(data);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "case,quantity,unit,replicas,mean,sd,sem,block_error,sd_over_block_error");
  EXPECT_NE(csv.find("\ncs_R1,S,1,1,0.01,,,0.001,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ncs_R2,theta_bar,deg,"), std::string::npos) << csv;
}

TEST(CaseSpread, CaseRowTakesGroupReplicaAndSeedFromTheAnalysisFile) {
  ReportCase c;
  c.name = "cs_R2.r2";
  analysis::CaseResult& r = c.analysis.result;
  r.profiles.z = {1.0};
  r.profiles.kinematic_ok = {1};
  r.profiles.orientation_ok = {1};
  for (auto* v : {&r.profiles.S_planar, &r.profiles.omega_paper, &r.profiles.gdot, &r.profiles.phi,
                  &r.profiles.phi_err})
    *v = {0.5};
  r.profiles.omega_paper = {-0.1};
  r.global.aspect_ratio = 2.0;
  r.global.k = 0.2;
  r.global.k_err = 0.01;
  r.options.group = "cs_R2";
  r.options.replica = 2;
  c.analysis.scene.numbers["seed"] = 7;
  CaseRow row = case_row(c, "planar", true);
  EXPECT_EQ(row.group, "cs_R2");
  EXPECT_EQ(row.replica, 2);
  EXPECT_EQ(row.seed, 7.0);
  EXPECT_EQ(row.k_analysis, 0.2);
  EXPECT_NEAR(row.phi_err, 0.5, kRoundOff);  // one slice: its own error
  r.options.group.clear();  // an analysis not made by a campaign
  r.options.replica = 0;
  row = case_row(c, "planar", true);
  EXPECT_EQ(row.group, "cs_R2.r2");
  EXPECT_EQ(row.replica, 0);
  const Table t = case_table({row}, "planar").display();
  EXPECT_EQ(t.rows[0][2], "–");
  EXPECT_EQ(t.rows[0][3], "7");
}

}  // namespace
}  // namespace rodflow::report
