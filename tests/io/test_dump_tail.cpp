// last_timestep_hint: the last frame's timestep from the end of the last file, only when it is
// certain (plain text, the frame complete); nullopt for gzip, truncated or unusual endings.
#include "rodflow/io/dump_tail.h"

#include <gtest/gtest.h>

#include "io/dump_fixtures.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

std::string frames(int n, long first_step) {
  auto scene = test::make_scene(5, 8);
  std::string text;
  for (int k = 0; k < n; ++k) text += test::dump_frame(scene, first_step + 100 * k, {});
  return text;
}

TEST(DumpTail, LastTimestepOfAPlainFile) {
  test::TempDir dir;
  test::write_file(dir / "a.txt", frames(3, 1000));
  test::write_file(dir / "b.txt", frames(4, 5000));
  EXPECT_EQ(last_timestep_hint({dir / "a.txt", dir / "b.txt"}), std::optional<std::int64_t>(5300));
  EXPECT_EQ(last_timestep_hint({dir / "b.txt", dir / "a.txt"}), std::optional<std::int64_t>(1200));  // the last given
  EXPECT_EQ(last_timestep_hint({}), std::nullopt);
}

TEST(DumpTail, NothingWhenNotCertain) {
  test::TempDir dir;
  const std::string text = frames(3, 1000);
  test::write_gz(dir / "a.txt.gz", text);
  EXPECT_EQ(last_timestep_hint({dir / "a.txt.gz"}), std::nullopt);  // gzip: the end is not at hand
  test::write_file(dir / "cut.txt", text.substr(0, text.size() - 40));
  EXPECT_EQ(last_timestep_hint({dir / "cut.txt"}), std::nullopt);  // truncated inside a row
  const std::size_t last_row = text.rfind('\n', text.size() - 2) + 1;
  test::write_file(dir / "short.txt", text.substr(0, last_row));
  EXPECT_EQ(last_timestep_hint({dir / "short.txt"}), std::nullopt);  // a row fewer than NUMBER OF ATOMS
  test::write_file(dir / "empty.txt", "");
  EXPECT_EQ(last_timestep_hint({dir / "empty.txt"}), std::nullopt);
  EXPECT_EQ(last_timestep_hint({dir / "missing.txt"}), std::nullopt);
}

}  // namespace
}  // namespace rodflow::io
