// Tests of the shipped-data lookup (common/data_dir.h): explicit directory, installed layout
// next to the executable, the build tree's link, and the messages when nothing is found.
#include "rodflow/common/data_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow {
namespace {

namespace fs = std::filesystem;

// A datasets directory with the one folder the lookup checks for.
fs::path make_datasets(const fs::path& dir) {
  fs::create_directories(dir / "campaigns");
  return dir;
}

std::string message_of(const DataSearch& search) {
  try {
    find_data_directory(search);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(DataDirectory, GivenTreeHoldingDatasetsGivesItsDatasets) {
  test::TempDir tmp;
  make_datasets(tmp / "datasets");
  EXPECT_EQ(find_data_directory({tmp.path(), "RODFLOW_DATA", std::nullopt}), tmp / "datasets");
}

TEST(DataDirectory, GivenDatasetsDirectoryIsTakenAsIs) {
  test::TempDir tmp;
  make_datasets(tmp / "mine");
  EXPECT_EQ(find_data_directory({tmp / "mine", "--data", std::nullopt}), tmp / "mine");
}

TEST(DataDirectory, GivenDirectoryWinsOverTheInstalledOne) {
  test::TempDir tmp;
  make_datasets(tmp / "prefix/share/rodflow/datasets");
  make_datasets(tmp / "mine");
  EXPECT_EQ(find_data_directory({tmp / "mine", "--data", tmp / "prefix/bin/rodflow"}), tmp / "mine");
}

TEST(DataDirectory, GivenDirectoryWithoutDataIsAnErrorNamingIt) {
  test::TempDir tmp;
  const std::string why = message_of({tmp / "empty", "RODFLOW_DATA", tmp / "prefix/bin/rodflow"});
  EXPECT_NE(why.find("RODFLOW_DATA=" + (tmp / "empty").string()), std::string::npos) << why;
}

TEST(DataDirectory, InstalledLayoutIsFoundFromTheExecutable) {
  test::TempDir tmp;
  make_datasets(tmp / "prefix/share/rodflow/datasets");
  EXPECT_EQ(find_data_directory({std::nullopt, "", tmp / "prefix/bin/rodflow"}),
            tmp / "prefix/share/rodflow/datasets");
}

TEST(DataDirectory, NothingFoundNamesThePlaceSearchedAndTheVariable) {
  test::TempDir tmp;
  const std::string why = message_of({std::nullopt, "", tmp / "prefix/bin/rodflow"});
  EXPECT_NE(why.find((tmp / "prefix/share/rodflow").string()), std::string::npos) << why;
  EXPECT_NE(why.find("RODFLOW_DATA"), std::string::npos) << why;
}

TEST(DataDirectory, BuildTreeFindsTheShippedCampaigns) {
  // This test binary lives in <build>/tests/, next to the <build>/share/rodflow/datasets link
  // that configuring creates.
  ASSERT_EQ(unsetenv("RODFLOW_DATA"), 0);
  const fs::path dir = data_directory();
  EXPECT_TRUE(fs::is_regular_file(dir / "campaigns" / "quick.toml")) << dir;
  EXPECT_TRUE(fs::equivalent(dir, test::data_dir())) << dir << " vs " << test::data_dir();
}

TEST(DataDirectory, ExecutablePathIsThisProcess) {
  const auto exe = executable_path();
  ASSERT_TRUE(exe.has_value());
  EXPECT_EQ(exe->filename(), "test_data_dir");
}

}  // namespace
}  // namespace rodflow
