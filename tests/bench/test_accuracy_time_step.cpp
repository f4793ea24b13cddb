// The time-step study's table and figure (rodflow/bench/accuracy_time_step.h) built from
// constructed measurements: one row per dt fraction, refused and failed runs named in their cells,
// zero or missing errors left out of the log-log figure.
#include "rodflow/bench/accuracy_time_step.h"

#include <gtest/gtest.h>

namespace rodflow::bench {
namespace {

constexpr double kRoundOff = 1e-12;  // a quotient of two constructed numbers
constexpr double kCancellation = 1e-9;  // tc / tc_ref - 1 = 0.99 - 1 cancels two digits; loose above ~1e-16

TimeStepPoint point(double fraction) {
  TimeStepPoint p;
  p.fraction = fraction;
  p.dt = 1e-4;
  for (ImpactResult* i : {&p.sphere_wall, &p.sphere_sphere}) {
    i->e_ref = 0.7;
    i->e = 0.707;  // +1 %
    i->tc_ref = 2.0;
    i->tc = 1.98;  // -1 %
    i->max_overlap = 0.004;
  }
  p.sphere_sphere.max_overlap = 0.006;
  p.dissipative.wall_seconds = 3.0;
  p.dissipative.simulated_time = 2.0;
  p.dissipative.ledger = 2e-4;
  p.dissipative.max_overlap = 0.01;
  p.conservative.wall_seconds = 1.0;
  p.conservative.ledger = 0.0;  // exact closure: not plotted on a log axis
  return p;
}

TEST(AccuracyTimeStep, RowCells) {
  const std::vector<TimeStepPoint> points = {point(50)};
  const report::Table t = time_step_table(points);
  ASSERT_EQ(t.rows.size(), 1u);
  const std::vector<std::string> expected = {"t_c/50", "0.0001", "0.01", "0.01", "-0.01", "-0.01", "0.006",
                                             "0",      "0.0002", "0.01", "1.5",  "4"};
  EXPECT_EQ(t.rows[0], expected);
  EXPECT_NO_THROW(t.validate());
}

TEST(AccuracyTimeStep, RefusedAndFailedRuns) {
  TimeStepPoint p = point(10);
  p.dissipative.refusal = "dt above the stable limit";
  p.conservative.error = "non-finite state";
  const std::vector<TimeStepPoint> points = {p};
  const report::Table t = time_step_table(points);
  EXPECT_EQ(t.rows[0][7], "error: non-finite state");
  EXPECT_EQ(t.rows[0][8], "refused");
  EXPECT_EQ(t.rows[0][9], "refused");
  EXPECT_EQ(t.rows[0][10], "–");
}

TEST(AccuracyTimeStep, FigureLeavesOutZeroErrors) {
  const std::vector<TimeStepPoint> points = {point(20), point(50)};
  const report::Figure f = time_step_figure(points, 60);
  ASSERT_EQ(f.series.size(), 5u);
  EXPECT_EQ(f.series[0].x.size(), 2u);
  EXPECT_NEAR(f.series[0].x[0], 1.5, kRoundOff);   // wall seconds per simulated time unit
  EXPECT_NEAR(f.series[2].y[0], 0.01, kCancellation);  // |t_c error|, plotted as a magnitude
  EXPECT_TRUE(f.series[4].x.empty());              // the ledger closed exactly
  EXPECT_EQ(f.x_label, "wall seconds per simulated time unit (sheared cell, 60 clumps)");
}

TEST(AccuracyTimeStep, CellIsTheSmallStabilityCell) {
  const scene::Scene quick = time_step_cell(true), full = time_step_cell(false);
  EXPECT_EQ(quick.settle_time, 1.0);
  EXPECT_EQ(quick.run_time, 1.0);
  EXPECT_EQ(full.run_time, 2.0);
  EXPECT_EQ(quick.lx, 7.5);
  EXPECT_EQ(quick.n_particles, full.n_particles);
}

}  // namespace
}  // namespace rodflow::bench
