// The cached engine speed (src/rodflow/common/speed_cache.h): written and read back (LIGGGHTS's
// rate when there is one), its path from XDG_CACHE_HOME or HOME, and a missing or damaged cache
// read as none.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "rodflow/common/speed_cache.h"
#include "test_util.h"

namespace rodflow {
namespace {

TEST(SpeedCache, RoundTripsAndAMissingOrDamagedCacheIsNone) {
  test::TempDir dir;
  const auto path = dir / "sub" / "dem_speed.json";
  EXPECT_FALSE(read_dem_speed(path)) << "absent";
  write_dem_speed(path, {"node7", 2, 5.5e6, 500, "2026-12-18T00:00:00Z"});
  const auto back = read_dem_speed(path);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->host, "node7");
  EXPECT_EQ(back->threads, 2);
  EXPECT_EQ(back->rate, 5.5e6);
  EXPECT_EQ(back->clumps, 500);
  EXPECT_EQ(back->date, "2026-12-18T00:00:00Z");
  EXPECT_EQ(back->liggghts_ranks, 0) << "no LIGGGHTS row";
  // With a LIGGGHTS row (bench dem --vs-liggghts): its ranks and rate too.
  DemSpeed both{"node7", 2, 5.5e6, 500, "2026-12-18T00:00:00Z", 2, 6.1e6};
  write_dem_speed(path, both);
  const auto lig = read_dem_speed(path);
  ASSERT_TRUE(lig);
  EXPECT_EQ(lig->liggghts_ranks, 2);
  EXPECT_EQ(lig->liggghts_rate, 6.1e6);
  std::ofstream(path) << "{\"grain_sphere_steps_per_second\": 0}";
  EXPECT_FALSE(read_dem_speed(path)) << "no positive rate";
  std::ofstream(path) << "not json";
  EXPECT_FALSE(read_dem_speed(path)) << "damaged";
}

TEST(SpeedCache, PathFollowsXdgCacheHomeElseHome) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved = xdg ? xdg : "";
  setenv("XDG_CACHE_HOME", "/x/cache", 1);
  EXPECT_EQ(dem_speed_cache_path(), std::filesystem::path("/x/cache/rodflow/dem_speed.json"));
  unsetenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (home && *home) {
    EXPECT_EQ(dem_speed_cache_path(), std::filesystem::path(home) / ".cache" / "rodflow" / "dem_speed.json");
  }
  if (xdg) setenv("XDG_CACHE_HOME", saved.c_str(), 1);
}

}  // namespace
}  // namespace rodflow
