// The stiffness study's table and figures (rodflow/bench/accuracy_stiffness.h) built from
// constructed runs: the last (stiffest) run is the reference, its own departure is 0 and it is
// left out of the cost figure.
#include "rodflow/bench/accuracy_stiffness.h"

#include <gtest/gtest.h>

namespace rodflow::bench {
namespace {

StiffnessRun run(double kn, double S, double wall) {
  StiffnessRun r;
  r.kn = kn;
  r.dt = 1e-3 / kn;
  r.wall_seconds = wall;
  r.steps = 1000;
  r.max_overlap = 1e3 / kn;
  r.S = S;
  r.S_err = 0.01;
  r.phi = 0.6;
  r.phi_err = 0.002;
  r.k = -0.5;
  r.k_err = 0.05;
  r.theta_bar = 10;
  r.theta_bar_err = 1;
  return r;
}

TEST(AccuracyStiffness, TableAgainstTheStiffestRun) {
  const std::vector<StiffnessRun> runs = {run(5e5, 0.55, 10), run(5e6, 0.5, 40)};
  const report::Table t = stiffness_table(runs);
  EXPECT_EQ(t.caption, "Stiffness at dt = t_c/50: the rigid limit and its cost (reference: kn = 5e+06)");
  ASSERT_EQ(t.rows.size(), 2u);
  const std::vector<std::string> first = {"5e+05", "2e-09", "1000", "10", "0.550 ± 0.010", "10.0 ± 1.0",
                                          "0.6000 ± 0.0020", "-0.500 ± 0.050", "0.002", "0.05", "0", "0"};
  EXPECT_EQ(t.rows[0], first);
  EXPECT_EQ(t.rows[1][9], "0");  // the reference against itself
  EXPECT_NO_THROW(t.validate());
}

TEST(AccuracyStiffness, Figures) {
  const std::vector<StiffnessRun> runs = {run(5e4, 0.6, 1), run(5e5, 0.55, 10), run(5e6, 0.5, 40)};
  const report::Figure values = stiffness_values_figure(runs);
  ASSERT_EQ(values.series.size(), 3u);
  EXPECT_EQ(values.series[0].x, (std::vector<double>{5e4, 5e5, 5e6}));
  const report::Figure cost = stiffness_cost_figure(runs);
  ASSERT_EQ(cost.series.size(), 3u);
  EXPECT_EQ(cost.series[0].x, (std::vector<double>{1, 10}));  // S departs; the reference is left out
  EXPECT_TRUE(cost.series[1].x.empty());                       // phi does not depart: nothing on a log axis
  EXPECT_EQ(cost.y_label, "|value - value(kn = 5e+06)|");
}

}  // namespace
}  // namespace rodflow::bench
