// SceneHints: the three keys the importer reads from a scene file, and clear errors.
#include "rodflow/io/scene_hints.h"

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
