// `rodflow bench crosscheck` (rodflow/bench/crosscheck.h) without running an engine: option
// validation names the field, realisation k's scene differs from realisation 1's only by its
// seed (seed + k - 1), both engines' inputs carry that seed (the LIGGGHTS deck's random fixes),
// and the command line refuses bad options (exit 2) and a --reuse of a directory without runs
// (exit 1, its logs untouched) before any engine starts.
#include "rodflow/bench/crosscheck.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rodflow/io/liggghts_deck.h"
#include "test_util.h"

namespace rodflow::bench {
namespace {

std::string why_invalid(const CrosscheckOptions& o) {
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  return why;
}

TEST(Crosscheck, DefaultsAreValidWithThreeRealisationsFromABedAtRest) {
  const CrosscheckOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  EXPECT_EQ(o.replicas, 3);
  EXPECT_EQ(o.settle, 16.0);  // measured: both engines' beds below rest_kinetic_energy (crosscheck.h)
  EXPECT_EQ(o.rest_kinetic_energy, 1e-3);
}

TEST(Crosscheck, InvalidOptionsNameTheField) {
  CrosscheckOptions o;
  o.replicas = 0;
  EXPECT_EQ(why_invalid(o), "replicas must be >= 1");
  o = {};
  o.rest_kinetic_energy = 0;
  EXPECT_EQ(why_invalid(o), "rest_kinetic_energy must be > 0");
  o = {};
  o.settle = -1;
  EXPECT_EQ(why_invalid(o), "settle must be > 0");
  o = {};
  o.seed = -2;
  EXPECT_EQ(why_invalid(o), "seed must be >= 0");
  o = {};
  o.window_after = o.run_time;
  EXPECT_EQ(why_invalid(o), "window_after must be in [0, run_time)");
  o = {};
  o.reuse = true;
  EXPECT_EQ(why_invalid(o), "reuse needs a work directory (work)");
}

TEST(Crosscheck, RealisationsDifferOnlyByTheirSeed) {
  CrosscheckOptions o;
  o.seed = 5;
  const scene::Scene first = crosscheck_scene(o, 1), third = crosscheck_scene(o, 3);
  EXPECT_EQ(first.seed, 5);
  EXPECT_EQ(third.seed, 7);
  EXPECT_EQ(first.settle_time, o.settle);
  scene::Scene third_reseeded = third;
  third_reseeded.seed = first.seed;
  EXPECT_EQ(scene::to_toml(third_reseeded), scene::to_toml(first));
}

TEST(Crosscheck, TheSeedReachesTheLiggghtsDeck) {
  const CrosscheckOptions o;
  const io::Deck a = io::make_liggghts_deck(crosscheck_scene(o, 1), {}), b = io::make_liggghts_deck(crosscheck_scene(o, 2), {});
  EXPECT_NE(a.files.front().second, b.files.front().second);  // in.<name>: the random fixes' seeds
}

TEST(Crosscheck, CommandLineRefusesBadOptionsAndAReuseWithoutRuns) {
  const test::TempDir dir;
  std::string out;
  EXPECT_EQ(test::run_rodflow("bench crosscheck --replicas 0 -o " + (dir / "r").string(), &out), 2) << out;
  EXPECT_NE(out.find("replicas must be >= 1"), std::string::npos) << out;
  // A work directory with an engine log but no trajectory: refused, and the log is left alone.
  std::filesystem::create_directories(dir / "w");
  std::ofstream(dir / "w/minimal_dem.r1.log") << "an earlier run's log\n";
  EXPECT_EQ(test::run_rodflow("bench crosscheck --reuse --work " + (dir / "w").string() + " -o " + (dir / "r").string(), &out),
            1)
      << out;
  EXPECT_NE(out.find("--reuse: no earlier run of minimal_dem.r1 and liggghts.r1"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "w/minimal_dem.r1.log"));
}

}  // namespace
}  // namespace rodflow::bench
