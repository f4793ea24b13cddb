// Running engines as children (rodflow/bench/engine_run.h): this project's `rodflow simulate --json`
// on a tiny scene read back as JSON (the binary is built first, as for run_rodflow). LIGGGHTS's
// command line and logs: tests/io/test_liggghts_run.cpp.
#include "rodflow/bench/engine_run.h"

#include <gtest/gtest.h>

#include "rodflow/bench/stability.h"
#include "test_util.h"

namespace rodflow::bench {
namespace {

TEST(EngineRun, SimulateSceneReturnsTheSummary) {
  const test::TempDir dir;
  scene::Scene s = downscaled_cell(scene::Kind::kCs, 2.0, 6.0, 5.0, 0.5, 0.02);
  s.settle_time = 0.02;
  s.output_interval = 0.01;
  const nlohmann::json j = simulate_scene(s, dir.path(), "tiny", 1, "test", test::rodflow_binary());
  EXPECT_EQ(j["trajectory"], (dir / "tiny.h5").string());
  EXPECT_TRUE(std::filesystem::exists(dir / "tiny.h5"));
  EXPECT_TRUE(j["wall_seconds"].is_number());
  EXPECT_GT(j["steps"].get<double>(), 0);
}

}  // namespace
}  // namespace rodflow::bench
