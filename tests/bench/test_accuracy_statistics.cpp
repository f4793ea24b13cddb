// The statistics study's table and figure (rodflow/bench/accuracy_statistics.h) built from
// constructed window rows: one row per case and fraction, b only where it was fitted, the
// figure's axis in wall seconds when any case knows them.
#include "rodflow/bench/accuracy_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace rodflow::bench
