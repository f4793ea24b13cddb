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
