// What `rodflow bench dem` prints (rodflow/bench/dem_speed_report.h) for a constructed result: the
// text table line by line and the JSON fields.
#include "rodflow/bench/dem_speed_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace rodflow::bench {
namespace {

DemSpeedResult result() {
  DemSpeedResult r;
  r.options.settle = 7;
  r.options.shear_steps = 50000;
  r.load_before = "1.00 1.00 1.00";
  r.load_after = "2.00 1.00 1.00";
  r.cores = 2;
  r.wall_seconds = 100;
  SpeedRow m;
  m.engine = "minimal_dem";
  m.clumps = 500;
  m.workers = 2;
  m.grain_spheres = 1500;
  m.s_per_step = 5e-4;
  m.s_per_step_err = 1e-5;
  m.cpu_s_per_step = 9e-4;
  m.cpu_share = 1.8;
  m.parallel_fraction = 0.5;
  m.wall_seconds = 30;
  m.round_s_per_step = {5e-4};
  r.rows = {m};
  return r;
}

TEST(DemSpeedReport, Table) {
  const std::string text = dem_speed_table(result());
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "bench dem: CS scene, R = 2, settle 7 (350000 steps), shear 50000 steps, 1 round; load average 1.00 1.00 1.00 "
            "before, 2.00 1.00 1.00 after");
  EXPECT_NE(text.find("\nminimal_dem    500      2t     1500    5.000e-04 +- 1.0e-05      3.000e+06         3.333e-07 "
                      "       1.00        -    9.000e-04      1.80      30.0\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("            (2 threads used on 50% of the steps: one thread timed faster on the others)\n"),
            std::string::npos);
  EXPECT_EQ(text.substr(text.rfind('\n', text.size() - 2) + 1, 13), "total 100.0 s");
}

TEST(DemSpeedReport, Json) {
  const nlohmann::json j = nlohmann::json::parse(dem_speed_json(result()));
  EXPECT_EQ(j["shear_steps"], 50000);
  ASSERT_EQ(j["rows"].size(), 1u);
  EXPECT_EQ(j["rows"][0]["threads"], 2);
  EXPECT_EQ(j["rows"][0]["grain_sphere_steps_per_second"], 1500 / 5e-4);
  EXPECT_FALSE(j["rows"][0].contains("ratio_vs_liggghts"));  // no LIGGGHTS row
  EXPECT_EQ(j["wall_seconds"], 100.0);
}

// With a dump: its dump-to-answer lines after the engine rows, in the table and the JSON; none without.
TEST(DemSpeedReport, DumpToAnswerLinesWhenADumpWasTimed) {
  DemSpeedResult r = result();
  EXPECT_EQ(dem_speed_table(r).find("dumps to answers"), std::string::npos);
  EXPECT_FALSE(nlohmann::json::parse(dem_speed_json(r)).contains("dump_to_answer"));
  r.options.dump_to_answer.dump = "/data/x10.txt";
  r.dump_to_answer = "dump to answer / baseline: 9.9x (...)\n";
  const std::string text = dem_speed_table(r);
  EXPECT_NE(text.find("\ndumps to answers, /data/x10.txt:\ndump to answer / baseline: 9.9x (...)\ntotal 100.0 s"),
            std::string::npos)
      << text;
  const nlohmann::json j = nlohmann::json::parse(dem_speed_json(r));
  EXPECT_EQ(j["dump_to_answer"]["dump"], "/data/x10.txt");
  EXPECT_EQ(j["dump_to_answer"]["report"], r.dump_to_answer);
}

// Two rounds of LIGGGHTS and of minimal_dem on 1 and 2 threads, and two scaling rows.
DemSpeedResult with_rounds() {
  DemSpeedResult r = result();
  SpeedRow l = r.rows[0];
  l.engine = "liggghts";
  l.workers = 1;
  l.round_s_per_step = {2e-4, 3e-4};
  l.s_per_step = 2e-4;
  l.peak_memory = 30e6;
  SpeedRow one = r.rows[0];
  one.workers = 1;
  one.round_s_per_step = {5e-5, 6e-5};
  one.s_per_step = 5e-5;
  one.peak_memory = 15e6;
  SpeedRow two = one;
  two.workers = 2;
  two.round_s_per_step = {4e-5, 2.5e-5};
  two.s_per_step = 2.5e-5;
  r.rows = {l, one, two};
  SpeedRow big = one;
  big.clumps = 2000;
  big.grain_spheres = 6000;
  big.s_per_step = 2.2e-4;  // 10% above 4 x 5e-5
  big.peak_memory = 21e6;
  big.tiled = true;
  big.shear_steps = 12500;
  r.scaling = {one, big};
  return r;
}

TEST(DemSpeedReport, EveryRoundAgainstLiggghtsTheScalingTableAndTheMemory) {
  const DemSpeedResult r = with_rounds();
  const std::vector<RoundRatio> q = round_ratios(r);
  ASSERT_EQ(q.size(), 4u);  // 2 rounds x 2 thread counts, by round
  EXPECT_EQ(q[0].round, 0);
  EXPECT_EQ(q[1].round, 0);
  EXPECT_EQ(q[3].round, 1);
  EXPECT_EQ(q[3].threads, 2);
  EXPECT_EQ(q[3].liggghts / q[3].minimal_dem, 3e-4 / 2.5e-5);  // that round's, not the best rows'
  const std::string text = dem_speed_table(r);
  EXPECT_NE(text.find("\n   500      2        3.000e-04        2        2.500e-05    12.00\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  2000     6000       1   12500    2.200e-04       3.667e-08       1.100          3500 B\n"),
            std::string::npos)
      << text;
  // 15e6 / 1500 at 500 clumps; 21e6 / 6000 at 2000; (21e6 - 15e6) / 4500 per sphere added; LIGGGHTS 30e6 / 1500.
  EXPECT_NE(text.find("memory (peak resident set / grain spheres): minimal_dem 10000 B at 500 clumps, 3500 B at 2000 "
                      "clumps (1333 B per sphere added); LIGGGHTS 20000 B at 500 clumps (largest process)\n"),
            std::string::npos)
      << text;
  const nlohmann::json j = nlohmann::json::parse(dem_speed_json(r));
  ASSERT_EQ(j["rounds"].size(), 4u);
  EXPECT_EQ(j["rounds"][3]["ratio_vs_liggghts_1_rank"], 3e-4 / 2.5e-5);
  ASSERT_EQ(j["scaling"].size(), 2u);
  EXPECT_EQ(j["scaling"][1]["peak_memory_bytes_per_grain_sphere"], 3500.0);
}

}  // namespace
}  // namespace rodflow::bench
