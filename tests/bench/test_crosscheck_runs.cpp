// The cross-check's engine runs (rodflow/bench/crosscheck_runs.h): the realisations' names and
// files in the work directory, the job pool with real child processes (every job runs, a failure
// is named with its log and stops the jobs not yet started), the engines.json record read back
// (also the single-run record), and wall seconds from the engines' own logs.
#include "rodflow/bench/crosscheck_runs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::bench {
namespace {

namespace fs = std::filesystem;

TEST(CrosscheckRuns, RealisationNamesAndFiles) {
  EXPECT_EQ(realisation_name("liggghts", 1, 1), "liggghts");  // one realisation: the single-run layout
  EXPECT_EQ(realisation_name("liggghts", 2, 3), "liggghts.r2");
  const RealisationFiles f = realisation_files("/w", 3, 3);
  EXPECT_EQ(f.index, 3);
  EXPECT_EQ(f.minimal_dem, "minimal_dem.r3");
  EXPECT_EQ(f.scene, fs::path("/w/scene.r3.toml"));
  EXPECT_EQ(f.minimal_dem_trajectory, fs::path("/w/minimal_dem.r3.h5"));
  EXPECT_EQ(f.minimal_dem_log, fs::path("/w/minimal_dem.r3.log"));
  EXPECT_EQ(f.liggghts_dir, fs::path("/w/liggghts.r3"));
  EXPECT_EQ(f.liggghts_trajectory, fs::path("/w/liggghts.r3.h5"));
  EXPECT_EQ(realisation_files("/w", 1, 1).scene, fs::path("/w/scene.toml"));
}

EngineJob shell_job(const std::string& name, const std::string& script, const fs::path& dir) {
  return {name, {"/bin/sh", "-c", script}, {}, dir / (name + ".log")};
}

TEST(CrosscheckRuns, EveryJobRunsTwoAtATime) {
  const test::TempDir dir;
  std::vector<EngineJob> jobs;
  for (int k = 1; k <= 3; ++k)
    jobs.push_back(shell_job("j" + std::to_string(k), "touch '" + (dir / ("done" + std::to_string(k))).string() + "'", dir.path()));
  const auto seconds = run_jobs(jobs, 2, "test");
  ASSERT_EQ(seconds.size(), 3u);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_TRUE(fs::exists(dir / ("done" + std::to_string(k))));
    EXPECT_GE(seconds.at("j" + std::to_string(k)), 0.0);
  }
}

TEST(CrosscheckRuns, AFailureIsNamedAndStopsTheJobsNotStarted) {
  const test::TempDir dir;
  const std::vector<EngineJob> jobs = {shell_job("bad", "exit 3", dir.path()),
                                       shell_job("later", "touch '" + (dir / "later").string() + "'", dir.path())};
  try {
    run_jobs(jobs, 1, "bench crosscheck");
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), "bench crosscheck: bad failed (exit 3), log " + (dir / "bad.log").string());
  }
  EXPECT_FALSE(fs::exists(dir / "later"));
}

TEST(CrosscheckRuns, EnginesRecordRoundTrip) {
  const test::TempDir dir;
  const fs::path file = dir / "engines.json";
  EXPECT_TRUE(read_engines_record(file, "test").empty());  // no record: the logs are read instead
  write_engines_record(file, {{"liggghts.r1", 861.5}, {"minimal_dem.r1", 363.25}}, {{"workers", 2}});
  const auto back = read_engines_record(file, "test");
  EXPECT_EQ(back, (std::map<std::string, double>{{"liggghts.r1", 861.5}, {"minimal_dem.r1", 363.25}}));
  std::ofstream(file) << R"({"minimal_dem_seconds": 1.5, "liggghts_seconds": 2.5, "side_by_side": true})";
  EXPECT_EQ(read_engines_record(file, "test"), (std::map<std::string, double>{{"liggghts", 2.5}, {"minimal_dem", 1.5}}));
  std::ofstream(file) << "{";
  EXPECT_THROW(read_engines_record(file, "test"), DataError);
}

TEST(CrosscheckRuns, WallSecondsFromTheEnginesLogs) {
  const test::TempDir dir;
  std::ofstream(dir / "md.log") << "t.h5: cs, 500 bodies, 2100000 steps, 169 frames to t = 42; KE after settling 0.2141; "
                                   "skin guard events 0; 363 s (8.67e+06 grain-sphere-steps/s)\n";
  EXPECT_EQ(simulate_logged_seconds(dir / "md.log"), 363.0);
  std::ofstream(dir / "log.cs") << "Loop time of 1.5 on 1 procs for 8000 steps with 1598 atoms\n"
                                   "Loop time of 250.25 on 1 procs for 592000 steps with 1598 atoms\n";
  EXPECT_EQ(liggghts_logged_seconds(dir / "log.cs"), 251.75);
  EXPECT_TRUE(std::isnan(liggghts_logged_seconds(dir / "missing")));
  EXPECT_TRUE(std::isnan(simulate_logged_seconds(dir / "missing")));
}

}  // namespace
}  // namespace rodflow::bench
