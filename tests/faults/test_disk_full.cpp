// Fault: the disk fills up while a command writes (a 2 MB tmpfs, filled up to a few kB where the
// output is smaller than that). Each writer must exit 1 with one line naming the reason, leave
// no partial output or temporary, and leave an existing output untouched. Needs root (mount);
// skipped with the reason otherwise. The commands run through the binary (run_rodflow_argv).
#include "faults/fault_run.h"

namespace rodflow::faults {
namespace {

constexpr std::size_t kDiskBytes = std::size_t{2} << 20;  // smaller than the 2.5 MB import

#define SKIP_WITHOUT_DISK(disk) \
  if (!(disk).skip_reason().empty()) GTEST_SKIP() << (disk).skip_reason()

// What must hold after a writer met a full disk: exit 1, no crash, the old output and nothing
// else beside it (filler apart).
void expect_failed_cleanly(const Outcome& o, const SmallDisk& disk, const std::string& output, const std::string& old) {
  EXPECT_EQ(o.signal, 0) << "crashed: " << o.err;
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_NE(o.err.find("No space left on device"), std::string::npos) << o.err;
  EXPECT_EQ(read_text(disk / output), old) << "the existing output must be untouched";
  std::set<std::string> expected{output, "filler"};
  if (!fs::exists(disk / "filler")) expected.erase("filler");
  EXPECT_EQ(listing(disk.path()), expected) << "partial outputs or temporaries left";
}

TEST(DiskFull, Import) {
  SmallDisk disk(kDiskBytes);
  SKIP_WITHOUT_DISK(disk);
  write_text(disk / "cs.h5", "old output");
  const Outcome o = run_rodflow_argv({"import", "liggghts", inputs().dump, "-o", disk / "cs.h5", "--dt", "1e-5"});
  expect_failed_cleanly(o, disk, "cs.h5", "old output");
}

// Regression (issue 17 item 1): the import printed a 51-line HDF5-DIAG stack with the reason inside it.
TEST(DiskFull, ImportSaysOneLine) {
  SmallDisk disk(kDiskBytes);
  SKIP_WITHOUT_DISK(disk);
  const Outcome o = run_rodflow_argv({"import", "liggghts", inputs().dump, "-o", disk / "cs.h5", "--dt", "1e-5"});
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.lines(), 1u) << o.err;
  EXPECT_NE(o.first_line().find("cs.h5"), std::string::npos) << o.err;
}

// Regression (issue 17 item 1, the analysis file's writer): on a full disk analyze printed
// "TEMPORARY: cannot close the file", naming the temporary and no errno, then segfaulted (signal 11)
// at exit.
TEST(DiskFull, Analyze) {
  SmallDisk disk(kDiskBytes);
  SKIP_WITHOUT_DISK(disk);
  write_text(disk / "cs.analysis.h5", "old output");
  disk.fill_leaving(16 << 10);  // the analysis file is 48 kB
  const Outcome o = run_rodflow_argv({"analyze", inputs().trajectory, "-o", disk / "cs.analysis.h5"});
  expect_failed_cleanly(o, disk, "cs.analysis.h5", "old output");
  // Its notices come first; the error is the one line starting with "rodflow: " that is not one.
  EXPECT_NE(o.err.find("rodflow: " + (disk / "cs.analysis.h5").string()), std::string::npos) << o.err;
}

TEST(DiskFull, Report) {
  SmallDisk disk(kDiskBytes);
  SKIP_WITHOUT_DISK(disk);
  fs::create_directories(disk / "report");
  write_text(disk / "report" / "report.md", "old report");
  disk.fill_leaving(64 << 10);  // the report is 0.5 MB
  const Outcome o = run_rodflow_argv({"report", "--fit", inputs().fit, inputs().analysis, "-o", disk / "report"});
  EXPECT_EQ(o.signal, 0) << o.err;
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_EQ(o.lines(), 1u) << o.err;
  EXPECT_NE(o.err.find("No space left on device"), std::string::npos) << o.err;
  // The file that failed, under the user's output (not the hidden staging directory).
  EXPECT_NE(o.err.find((disk / "report").string() + "/"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find(".report.tmp"), std::string::npos) << o.err;
  EXPECT_EQ(read_text(disk / "report" / "report.md"), "old report");
  EXPECT_EQ(listing(disk / "report"), std::set<std::string>{"report.md"});
  EXPECT_EQ(listing(disk.path()), (std::set<std::string>{"filler", "report"})) << "temporary report directory left";
}

// Regression (issue 17 item 1): simulate segfaulted (exit 139) in H5F__close_cb at library shutdown after "flush failed".
TEST(DiskFull, Simulate) {
  SmallDisk disk(kDiskBytes);
  SKIP_WITHOUT_DISK(disk);
  write_text(disk / "sim.h5", "old output");
  disk.fill_leaving(64 << 10);  // the trajectory is 475 kB
  const Outcome o = run_rodflow_argv({"simulate", inputs().scene, "-o", disk / "sim.h5"});
  expect_failed_cleanly(o, disk, "sim.h5", "old output");
  EXPECT_EQ(o.lines(), 1u) << o.err;
}

}  // namespace
}  // namespace rodflow::faults
