// The bookkeeping of `rodflow bench dem` (rodflow/bench/dem_speed.h) on constructed rows:
// comma lists, the best round of a repeated row, the ratio and cost references, the timed scene.
#include "rodflow/bench/dem_speed.h"

#include <gtest/gtest.h>

#include "rodflow/common/error.h"

namespace rodflow::bench {
namespace {

SpeedRow row(const std::string& engine, int clumps, int workers, double s_per_step) {
  SpeedRow r;
  r.engine = engine;
  r.clumps = clumps;
  r.workers = workers;
  r.grain_spheres = 1500.0 * clumps / 500;
  r.s_per_step = s_per_step;
  r.wall_seconds = 10;
  return r;
}

TEST(DemSpeed, IntegerLists) {
  EXPECT_EQ(parse_int_list("500,1000", "--clumps"), (std::vector<int>{500, 1000}));
  EXPECT_EQ(parse_int_list("0", "--threads"), std::vector<int>{0});
  EXPECT_THROW(parse_int_list("500,x", "--clumps"), UsageError);
  EXPECT_THROW(parse_int_list("5.5", "--clumps"), UsageError);
  EXPECT_THROW(parse_int_list("", "--clumps"), UsageError);
}

TEST(DemSpeed, RepeatedRowKeepsItsBestRound) {
  std::vector<SpeedRow> rows;
  add_round(rows, row("minimal_dem", 500, 1, 3e-4));
  add_round(rows, row("minimal_dem", 500, 2, 2e-4));  // another row
  add_round(rows, row("minimal_dem", 500, 1, 2.5e-4));
  add_round(rows, row("minimal_dem", 500, 1, 4e-4));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].s_per_step, 2.5e-4);
  EXPECT_EQ(rows[0].round_s_per_step, (std::vector<double>{3e-4, 2.5e-4, 4e-4}));
  EXPECT_EQ(rows[0].wall_seconds, 30);  // every round's cost
}

TEST(DemSpeed, RatiosAndCostReferences) {
  DemSpeedResult r;
  r.rows = {row("liggghts", 500, 1, 2e-4), row("liggghts", 500, 2, 1e-4), row("minimal_dem", 500, 1, 4e-4),
            row("minimal_dem", 1000, 1, 1e-3)};
  EXPECT_EQ(r.liggghts_rate(500), r.rows[1].rate());  // the best LIGGGHTS row of that size
  EXPECT_EQ(r.liggghts_rate(1000), 0.0);
  EXPECT_EQ(r.base_cost(r.rows[3]), r.rows[2].cost());  // the first clump count's, same engine and workers
}

TEST(DemSpeed, CacheTakesTheMostThreadsThatRanAndOneForATeamThatStayedSingle) {
  DemSpeedResult r;
  r.rows = {row("minimal_dem", 500, 1, 4e-4), row("minimal_dem", 500, 2, 2.5e-4), row("liggghts", 500, 1, 8e-4)};
  r.rows[1].parallel_fraction = 1.0;
  DemSpeed c = cached_speed(r);
  EXPECT_EQ(c.threads, 2);
  EXPECT_EQ(c.rate, r.rows[1].rate());
  EXPECT_EQ(c.liggghts_ranks, 1);
  // The 2-thread row ran 10% of its steps on both threads (the engine's timed choice): a
  // one-thread rate, the faster of the two one-thread rows.
  r.rows[1].parallel_fraction = 0.1;
  c = cached_speed(r);
  EXPECT_EQ(c.threads, 1);
  EXPECT_EQ(c.rate, r.rows[1].rate());
}

TEST(DemSpeed, ScalingRowsRunTheSameGrainSphereStepsDownToAFloor) {
  EXPECT_EQ(scaling_steps(50000, 500, 500), 50000);
  EXPECT_EQ(scaling_steps(50000, 500, 8000), 3125);
  EXPECT_EQ(scaling_steps(50000, 500, 32000), 781);
  EXPECT_EQ(scaling_steps(1000, 500, 32000), 500);  // the floor
}

TEST(DemSpeed, OptionsNameTheField) {
  DemSpeedOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.ranks = {3};
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "ranks must be 1 or 2");
  o = {};
  o.shear_steps = 5;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "shear_steps must be >= 10");
  o = {};
  o.scaling = {500, 1200};  // 1200 is not whole copies of the 500-clump bed
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why.substr(0, 37), "scaling clump counts must be multiple");
  o.clumps = {1000};
  o.scaling = {2000, 4000};
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.scaling = {500};  // smaller than the bed it would be tiled from
  EXPECT_FALSE(o.IsValid(&why));
  o = {};
  o.dump_to_answer.baseline = "baseline.py";  // without the dump it parses
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "dump_to_answer: a baseline needs the dump it parses");
}

TEST(DemSpeed, SceneGrowsInWholeBumpPeriods) {
  const scene::Scene s = speed_scene(1000, 7, 50000);
  EXPECT_EQ(s.lx, 42.0);
  EXPECT_EQ(s.n_particles, 1000);
  EXPECT_EQ(s.dt, 2e-5);
  EXPECT_EQ(speed_scene(500, 7, 50000).lx, 21.0);
}

}  // namespace
}  // namespace rodflow::bench
