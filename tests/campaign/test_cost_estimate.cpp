// The speed a campaign's dry run assumes (src/rodflow/campaign/cost_estimate.h): --rate first,
// then the earlier realisations of the work directory, then the bench dem cache, then the stated
// default; and the wall time and core-hours made of it.
#include <gtest/gtest.h>

#include <fstream>

#include "rodflow/campaign/cost_estimate.h"
#include "rodflow/campaign/runner.h"
#include "rodflow/common/speed_cache.h"
#include "test_util.h"

namespace rodflow::campaign {
namespace {

namespace fs = std::filesystem;

constexpr double kRoundOff = 1e-12;  // a few products and ratios of doubles

TEST(CostEstimate, SourcesInOrderOptionWorkDirectoryBenchCacheDefault) {
  test::TempDir dir;
  std::ofstream(dir / "m.toml") << "campaign = \"t\"\n[defaults.scene]\nlx = 4.5\nly = 5.0\nrun_time = 0.3\n"
                                   "[[case]]\nname = \"a\"\npreset = \"cs\"\nreplicas = 2\n";
  RunnerOptions o;
  o.campaign = (dir / "m.toml").string();
  o.work = dir / "work";
  CampaignPlan plan;
  plan_campaign(o, plan);
  const fs::path cache = dir / "cache.json";

  RateEstimate r = estimate_rate(plan.realisations, std::nullopt, 4, cache);
  EXPECT_EQ(r.source, RateSource::kDefault);
  EXPECT_EQ(r.rate, kDefaultRate);
  EXPECT_EQ(r.per_core(), kDefaultRate / kDefaultRateThreads);

  write_dem_speed(cache, {"h", 2, 6e6, 500, "d"});
  r = estimate_rate(plan.realisations, std::nullopt, 4, cache);
  EXPECT_EQ(r.source, RateSource::kBenchCache);
  EXPECT_EQ(r.per_core(), 3e6);
  EXPECT_NE(r.detail.find("rodflow bench dem on h"), std::string::npos) << r.detail;

  // Two earlier runs: 1e9 sphere-steps at 1e6/s on 1 thread and at 4e6/s on 2 threads: 2e9
  // sphere-steps in 1000 + 500 core-seconds.
  fs::create_directories(dir / "work");
  const double spheres = static_cast<double>(plan.realisations[0].bodies * plan.realisations[0].spheres_per_body);
  const double steps = 1e9 / spheres;
  std::ofstream(dir / "work" / "a.r1.simulate.json")
      << "{\"grain_sphere_steps_per_second\": 1e6, \"threads\": 1, \"steps_this_run\": " << steps << "}";
  std::ofstream(dir / "work" / "a.r2.simulate.json")
      << "{\"grain_sphere_steps_per_second\": 4e6, \"threads\": 2, \"steps_this_run\": " << steps << "}";
  r = estimate_rate(plan.realisations, std::nullopt, 4, cache);
  EXPECT_EQ(r.source, RateSource::kWorkDirectory);
  EXPECT_NEAR(r.per_core(), 2e9 / 1500.0, 2e9 / 1500.0 * kRoundOff);
  EXPECT_NE(r.detail.find("2 earlier realisation(s)"), std::string::npos) << r.detail;

  r = estimate_rate(plan.realisations, 8e6, 4, cache);
  EXPECT_EQ(r.source, RateSource::kOption);
  EXPECT_EQ(r.per_core(), 2e6) << "--rate is on every core (4 here)";
  EXPECT_NEAR(estimated_seconds(r, 4e9, 2), 1000.0, 1000.0 * kRoundOff);
  EXPECT_NEAR(core_hours(r, 7.2e9), 1.0, kRoundOff);
}

// A LIGGGHTS case's rate: its own sources (the work directory's LIGGGHTS runs, the bench cache's
// LIGGGHTS row, the stated default), never --rate nor minimal_dem's measurements.
TEST(CostEstimate, LiggghtsCasesHaveTheirOwnRate) {
  test::TempDir dir;
  std::ofstream(dir / "m.toml") << "campaign = \"t\"\n[defaults.scene]\nlx = 12.0\nly = 5.0\nrun_time = 0.3\n"
                                   "[[case]]\nname = \"a\"\npreset = \"cs\"\n"
                                   "[[case]]\nname = \"l\"\npreset = \"cs\"\nengine = \"liggghts\"\nranks = 2\n";
  RunnerOptions o;
  o.campaign = (dir / "m.toml").string();
  o.work = dir / "work";
  CampaignPlan plan;
  plan_campaign(o, plan);
  const fs::path cache = dir / "cache.json";
  RateEstimate r = estimate_rate(plan.realisations, 8e6, 4, cache, Engine::kLiggghts);
  EXPECT_EQ(r.source, RateSource::kDefault) << "--rate is minimal_dem's";
  EXPECT_EQ(r.per_core(), kDefaultLiggghtsRate / kDefaultLiggghtsRanks);
  write_dem_speed(cache, {"h", 2, 6e6, 500, "d"});
  EXPECT_EQ(estimate_rate(plan.realisations, std::nullopt, 4, cache, Engine::kLiggghts).source, RateSource::kDefault)
      << "a cache without a LIGGGHTS row";
  write_dem_speed(cache, {"h", 2, 6e6, 500, "d", 2, 5e6});
  r = estimate_rate(plan.realisations, std::nullopt, 4, cache, Engine::kLiggghts);
  EXPECT_EQ(r.source, RateSource::kBenchCache);
  EXPECT_EQ(r.per_core(), 2.5e6);
  EXPECT_NE(r.detail.find("--vs-liggghts on h at 2 rank(s)"), std::string::npos) << r.detail;
  // minimal_dem's earlier run does not count for LIGGGHTS, and LIGGGHTS's not for minimal_dem:
  // a <name>.liggghts.json of 1e9 sphere-steps at 4e6/s on 2 ranks.
  fs::create_directories(dir / "work");
  const double spheres = static_cast<double>(plan.realisations[1].bodies * plan.realisations[1].spheres_per_body);
  std::ofstream(dir / "work" / "a.simulate.json")
      << "{\"grain_sphere_steps_per_second\": 1e6, \"threads\": 1, \"steps_this_run\": 1000}";
  std::ofstream(dir / "work" / "l.liggghts.json") << "{\"liggghts\": {\"grain_sphere_steps_per_second\": 4e6, \"ranks\": 2, "
                                                   "\"wall_seconds\": 250, \"steps\": "
                                                << 1e9 / spheres << "}}";
  r = estimate_rate(plan.realisations, std::nullopt, 4, cache, Engine::kLiggghts);
  EXPECT_EQ(r.source, RateSource::kWorkDirectory);
  EXPECT_NEAR(r.per_core(), 2e6, 2e6 * kRoundOff);
  EXPECT_NE(r.detail.find("1 earlier realisation(s) (liggghts)"), std::string::npos) << r.detail;
  r = estimate_rate(plan.realisations, std::nullopt, 4, cache);
  EXPECT_EQ(r.source, RateSource::kWorkDirectory);
  EXPECT_NEAR(r.per_core(), 1e6, 1e6 * kRoundOff) << "minimal_dem's own run only";
}

TEST(CostEstimate, DryRunNamesItsSourceAndTotalsPerExecutor) {
  std::string out;
  ASSERT_EQ(test::run_rodflow("reproduce --campaign quick --dry-run --rate 8e6", &out), 0) << out;
  EXPECT_NE(out.find("source option: --rate"), std::string::npos) << out;
  EXPECT_NE(out.find("core-hours"), std::string::npos) << out;
  EXPECT_NE(out.find("executor local"), std::string::npos) << out;
  EXPECT_NE(out.find("executor slurm"), std::string::npos) << out;
  EXPECT_NE(out.find("engine minimal_dem"), std::string::npos) << out;
}

}  // namespace
}  // namespace rodflow::campaign
