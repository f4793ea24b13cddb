// The statistics study's table and figure (rodflow/bench/accuracy_statistics.h) built from
// constructed window rows: one row per case and fraction, b only where it was fitted, the
// figure's axis in wall seconds when any case knows them; realisations grouped by name
// (<case>.r<k>), their spread between realisations against a hand computation beside the mean
// block error and core-seconds, and the options' limits.
#include "rodflow/bench/accuracy_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rodflow::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

WindowRow window(const std::string& name, double fraction, double wall) {
  WindowRow r;
  r.case_name = name;
  r.fraction = fraction;
  r.window_start = 10;
  r.window_end = 10 + 20 * fraction;
  r.frames = static_cast<std::size_t>(200 * fraction);
  r.run_time_needed = r.window_end;
  r.wall_seconds = wall;
  r.analysis_seconds = 0.5;
  r.global.S = 0.6;
  r.global.S_err = 0.012;
  r.global.theta_bar = 12.5;
  r.global.theta_bar_err = 0;  // no error: the value alone
  r.global.k = kNaN;
  r.global.kinematic_slices = 4;
  return r;
}

TEST(AccuracyStatistics, RowCells) {
  const std::vector<WindowCase> cases = {{window("cs_R2", 0.5, kNaN)}};
  const report::Table t = statistics_table(cases, {0.5}, std::vector<fit::CollapseFitSummary>(1));
  ASSERT_EQ(t.rows.size(), 1u);
  const std::vector<std::string> expected = {"cs_R2", "0.5",  "10–20", "100", "20", "n/a",
                                             "0.600 ± 0.012", "12.5", "nan", "4", "0.5", "–"};
  EXPECT_EQ(t.rows[0], expected);
  EXPECT_NO_THROW(t.validate());
}

TEST(AccuracyStatistics, NoCollapseFitForOneCase) {
  const std::vector<WindowCase> cases = {{window("a", 1.0, 5.0)}};
  const std::vector<fit::CollapseFitSummary> b = collapse_per_fraction(cases, {1.0});
  ASSERT_EQ(b.size(), 1u);
  EXPECT_FALSE(b[0].ok);
}

TEST(AccuracyStatistics, FigureAxisIsWallTimeWhenKnown) {
  const std::vector<WindowCase> known = {{window("a", 0.5, 5.0), window("a", 1.0, 10.0)}, {window("b", 1.0, kNaN)}};
  const report::Figure f = statistics_figure(known);
  EXPECT_EQ(f.x_label, "wall seconds of the run");
  ASSERT_EQ(f.series.size(), 6u);  // S, theta_bar and k errors per case
  EXPECT_EQ(f.series[0].title, "a S_err");
  EXPECT_EQ(f.series[0].x, (std::vector<double>{5.0, 10.0}));
  EXPECT_TRUE(f.series[1].x.empty());  // theta_bar_err = 0: nothing on a log axis
  EXPECT_TRUE(f.series[3].x.empty());  // case b has no wall time
  const std::vector<WindowCase> unknown = {{window("b", 1.0, kNaN)}};
  const report::Figure g = statistics_figure(unknown);
  EXPECT_EQ(g.x_label, "simulated time of the run (wall time not recorded in the trajectories)");
  EXPECT_EQ(g.series[0].x, std::vector<double>{30.0});
}

TEST(AccuracyStatistics, RealisationGroupFromName) {
  EXPECT_EQ(realisation_group("cs_R2.r3"), "cs_R2");
  EXPECT_EQ(realisation_group("cs_R2.r12"), "cs_R2");
  EXPECT_EQ(realisation_group("cs_R2"), "cs_R2");
  EXPECT_EQ(realisation_group("cs_R2.r"), "cs_R2.r");
  EXPECT_EQ(realisation_group("cs_R2.rx1"), "cs_R2.rx1");
  EXPECT_EQ(realisation_group("mu0.r1.5"), "mu0.r1.5");  // not a replica suffix
}

TEST(AccuracyStatistics, SpreadBetweenRealisations) {
  // Three realisations of "cs" (S 0.60, 0.62, 0.67; k 0.30, 0.34, NaN) and one of "ss" (no
  // spread: left out). Hand computation: S mean 0.63, sd sqrt((0.03^2 + 0.01^2 + 0.04^2)/2)
  // = sqrt(0.0013); k over the two finite values: mean 0.32, sd sqrt(2 * 0.02^2) = 0.02 sqrt(2).
  constexpr double kRoundOff = 1e-12;  // sums of three doubles
  const double S[3] = {0.60, 0.62, 0.67}, k[3] = {0.30, 0.34, kNaN};
  std::vector<WindowCase> cases;
  for (int i = 0; i < 3; ++i) {
    WindowRow r = window("cs.r" + std::to_string(i + 1), 1.0, 10.0 + i);
    r.global.S = S[i];
    r.global.S_err = 0.01 * (i + 1);
    r.global.k = k[i];
    r.global.k_err = 0.02;
    cases.push_back({r});
  }
  cases.push_back({window("ss", 1.0, 5.0)});
  const std::vector<RealisationGroup> groups = group_realisations(cases, 2.0);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].name, "cs");
  EXPECT_EQ(groups[0].replicas.size(), 3u);
  const std::vector<SpreadRow> rows = realisation_spread(groups, {0.5, 1.0});
  ASSERT_EQ(rows.size(), 1u);  // "ss" has one realisation; fraction 0.5 has no rows
  const SpreadRow& r = rows[0];
  EXPECT_EQ(r.group, "cs");
  EXPECT_EQ(r.replicas, 3u);
  EXPECT_NEAR(r.S_mean, 0.63, kRoundOff);
  EXPECT_NEAR(r.S_spread, std::sqrt(0.0013), kRoundOff);
  EXPECT_NEAR(r.S_block_err, 0.02, kRoundOff);
  EXPECT_NEAR(r.k_mean, 0.32, kRoundOff);
  EXPECT_NEAR(r.k_spread, 0.02 * std::sqrt(2.0), kRoundOff);
  EXPECT_NEAR(r.k_block_err, 0.02, kRoundOff);
  EXPECT_NEAR(r.core_seconds, 2.0 * 11.0, kRoundOff);  // mean wall 11 s x 2 threads
  const report::Table t = spread_table(rows);
  EXPECT_NO_THROW(t.validate());
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][2], "3 (3, 2)");
  EXPECT_EQ(t.rows[0][9], report::format_value(std::sqrt(0.0013) / 0.02, 2) + ", " + report::format_value(std::sqrt(2.0), 2));
  // Unknown threads: no core-seconds.
  EXPECT_EQ(spread_table(realisation_spread(group_realisations(cases, kNaN), {1.0})).rows[0][10], "n/a");
}

TEST(AccuracyStatistics, OptionLimits) {
  StatisticsOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.replicas = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("replicas"), std::string::npos);
  o.replicas = 3;
  o.cell_lengths = {2.0};
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("cell_lengths"), std::string::npos);
  o.cell_lengths.clear();
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace rodflow::bench
