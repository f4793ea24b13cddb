// Running engines as children (rodflow/bench/engine_run.h): the LIGGGHTS command line, its "Loop
// time" lines, one log for both output streams, and this project's `rodflow simulate --json` on a
// tiny scene read back as JSON (the binary is built first, as for run_rodflow).
#include "rodflow/bench/engine_run.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rodflow/bench/stability.h"
#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::bench {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(EngineRun, LiggghtsCommandLine) {
  EXPECT_EQ(liggghts_argv("liggghts", 1, "in.cs", "log.cs"), (std::vector<std::string>{"liggghts", "-in", "in.cs", "-log", "log.cs"}));
  EXPECT_EQ(process::command_line(liggghts_argv("liggghts", 2, "in.cs", "log.cs")),
            "mpirun --allow-run-as-root --oversubscribe -np 2 liggghts -in in.cs -log log.cs");
}

TEST(EngineRun, LoopTimesOfALog) {
  const test::TempDir dir;
  std::ofstream(dir / "log") << "Setting up run ...\nLoop time of 12.5 on 1 procs for 350000 steps with 500 atoms\n"
                                "junk\nLoop time of 1.75 on 2 procs for 50000 steps with 500 atoms\n";
  const std::vector<LoopTime> loops = loop_times(dir / "log");
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[0].seconds, 12.5);
  EXPECT_EQ(loops[1].procs, 2);
  EXPECT_EQ(loops[1].steps, 50000);
  EXPECT_TRUE(loop_times(dir / "missing").empty());
}

TEST(EngineRun, OneLogForBothStreams) {
  const test::TempDir dir;
  std::ofstream(dir / "log") << "stale\n";
  const process::ChildResult r =
      process::run({"/bin/sh", "-c", "echo out; echo err >&2; echo out2"}, combined_log(dir / "log", dir.path()));
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(read(dir / "log"), "out\nerr\nout2\n");
}

TEST(EngineRun, MissingLiggghtsIsADataError) {
  EXPECT_THROW(require_liggghts("/nonexistent/liggghts", 1, "test"), DataError);
}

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
