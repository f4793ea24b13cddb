// The work directory of a benchmark (rodflow/bench/work_directory.h): a temporary one is removed
// unless kept, a given one is created and always kept.
#include "rodflow/bench/work_directory.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_util.h"

namespace rodflow::bench {
namespace {

namespace fs = std::filesystem;

TEST(WorkDirectory, TemporaryIsRemovedWithItsFiles) {
  fs::path p;
  {
    const WorkDirectory w({}, "rodflow-test-work", false);
    p = w.path();
    EXPECT_TRUE(w.temporary());
    EXPECT_FALSE(w.kept());
    std::ofstream(p / "file") << "x";
  }
  EXPECT_FALSE(fs::exists(p));
}

TEST(WorkDirectory, TemporaryKeptOnRequest) {
  fs::path p;
  {
    const WorkDirectory w({}, "rodflow-test-work", true);
    p = w.path();
    EXPECT_TRUE(w.kept());
  }
  EXPECT_TRUE(fs::is_directory(p));
  fs::remove_all(p);
}

TEST(WorkDirectory, GivenIsCreatedAndKept) {
  const test::TempDir dir;
  {
    const WorkDirectory w(dir / "a/b", "unused", false);
    EXPECT_FALSE(w.temporary());
    EXPECT_TRUE(w.kept());
    EXPECT_TRUE(w.path().is_absolute());
  }
  EXPECT_TRUE(fs::is_directory(dir / "a/b"));
}

}  // namespace
}  // namespace rodflow::bench
