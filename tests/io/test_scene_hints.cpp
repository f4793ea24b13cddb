// SceneHints: the three keys the importer reads from a scene file, and clear errors; the keys
// `rodflow analyze --scene` supplies where a trajectory lacks them.
#include "rodflow/io/scene_hints.h"

#include <map>

#include "io/dump_fixtures.h"
#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

TEST(SceneHints, ReadsAspectRatioSpheresAndDt) {
  test::TempDir dir;
  test::write_file(dir / "s.toml", "[scene]\nkind = \"cs\"\naspect_ratio = 2\nspheres_per_clump = 0\n[run]\ndt = 2e-5\nseed = 3\n");
  const auto h = read_scene_hints(dir / "s.toml");
  EXPECT_EQ(h.aspect_ratio, 2.0);
  EXPECT_EQ(h.spheres_per_clump, 0);
  EXPECT_EQ(h.dt, 2e-5);
  EXPECT_NE(h.toml.find("seed = 3"), std::string::npos);
  test::write_file(dir / "t.toml", "[scene]\naspect_ratio = 1.5\n[run]\ndt = 0.0\n");
  const auto t = read_scene_hints(dir / "t.toml");
  EXPECT_FALSE(t.dt.has_value());  // 0 means "the default" in a scene file
  EXPECT_FALSE(t.spheres_per_clump.has_value());
}

// `rodflow analyze --scene`: the keys an import lacks, never over the trajectory's own.
TEST(SceneHints, SceneFileSuppliesTheKeysATrajectoryLacks) {
  test::TempDir dir;
  test::write_file(dir / "s.toml", "[scene]\nkind = \"ss\"\naspect_ratio = 2.0\nlx = 12.0\nly = 5.0\nv_tilde = 0.1\n"
                                   "mu_p = 0.5\nmu_w = 0.2\nm_tilde = 2.4\npsi_deg = 0.0\n[run]\nsettle_time = 6.0\nseed = 7\n");
  schema::SceneParameters p;
  p.numbers["ly"] = 5.2;  // the trajectory's own value wins
  p.strings["importer"] = "liggghts";
  apply_scene_file(dir / "s.toml", p);
  EXPECT_EQ(p.numbers.at("ly"), 5.2);
  EXPECT_EQ(p.strings.at("kind"), "ss");
  const std::map<std::string, double> expected = {{"shear_start", 6.0}, {"aspect_ratio", 2.0}, {"lx", 12.0},
                                                  {"v_tilde", 0.1},     {"mu_p", 0.5},         {"mu_w", 0.2},
                                                  {"m_tilde", 2.4},     {"psi_deg", 0.0},      {"seed", 7.0}};
  for (const auto& [key, value] : expected) EXPECT_EQ(p.numbers.count(key) ? p.numbers.at(key) : -1.0, value) << key;
}

TEST(SceneHints, ErrorsNameFileAndLine) {
  test::TempDir dir;
  test::write_file(dir / "bad.toml", "[scene]\naspect_ratio = \"two\"\n");
  try {
    read_scene_hints(dir / "bad.toml");
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml:2: [scene] aspect_ratio must be a number"), std::string::npos) << e.what();
  }
  test::write_file(dir / "syntax.toml", "[scene]\naspect_ratio = = 2\n");
  try {
    read_scene_hints(dir / "syntax.toml");
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("syntax.toml:2: "), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_scene_hints(dir / "none.toml"), DataError);
}

}  // namespace
}  // namespace rodflow::io
