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

}  // namespace
}  // namespace rodflow::bench
