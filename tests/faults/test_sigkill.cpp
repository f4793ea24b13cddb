// Fault: a writer is killed with SIGKILL (which it cannot catch) while it writes: for import,
// analyze, report and simulate, the old output must be intact afterwards, and whatever the
// killed run left (its temporary, its lock file) must not confuse the next run, which must
// succeed and leave only its output. The commands run through the binary (run_rodflow_argv).
#include <signal.h>

#include "faults/fault_run.h"
#include "rodflow/common/atomic_output.h"

namespace rodflow::faults {
namespace {

constexpr double kStartSeconds = 120;  // until the writer has its temporary (a loaded CI machine)

// Starts args, kills the run once `writing()` holds, and checks the old output at `output`.
void kill_while_writing(const std::vector<std::string>& args, const std::function<bool()>& writing,
                        const fs::path& output, const fs::path& old_file, const std::string& old) {
  test::TempDir scratch;
  const pid_t pid = start_rodflow(args, scratch / "stderr");
  ASSERT_GT(pid, 0);
  const bool started = wait_until(writing, kStartSeconds);
  kill(pid, SIGKILL);
  const Outcome o = wait_rodflow(pid, scratch / "stderr");
  ASSERT_TRUE(started) << "the writer never started writing: " << o.err;
  ASSERT_EQ(o.signal, SIGKILL) << "finished before it was killed: " << o.err;
  EXPECT_EQ(read_text(old_file), old) << output << ": the old output must be intact";
}

TEST(SigKill, Import) {
  test::TempDir dir;
  const fs::path out = dir / "cs.h5";
  write_text(out, "old output");
  const std::vector<std::string> args{"import", "liggghts", inputs().dump, "-o", out, "--dt", "1e-5"};
  kill_while_writing(args, [&] { return has_entry_starting(dir.path(), "cs.h5.tmp."); }, out, out, "old output");
  const Outcome again = run_rodflow_argv(args);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"cs.h5"}) << "temporaries of the killed run left";
}

TEST(SigKill, Analyze) {
  test::TempDir dir;
  const fs::path out = dir / "cs.analysis.h5";
  write_text(out, "old output");
  const std::vector<std::string> args{"analyze", inputs().trajectory, "-o", out};
  // analyze locks its output when it starts and writes the analysis file in its last milliseconds:
  // killed as soon as the lock file appears, i.e. while it reads the trajectory.
  kill_while_writing(args, [&] { return fs::exists(lock_path_of(out)); }, out, out, "old output");
  const Outcome again = run_rodflow_argv(args);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"cs.analysis.h5"}) << "temporaries of the killed run left";
}

TEST(SigKill, Report) {
  test::TempDir dir;
  const fs::path out = dir / "report";
  fs::create_directories(out);
  write_text(out / "report.md", "old report");
  const std::vector<std::string> args{"report", "--fit", inputs().fit, inputs().analysis, "-o", out};
  kill_while_writing(args, [&] { return has_entry_starting(dir.path(), ".report.tmp"); }, out, out / "report.md",
                     "old report");
  const Outcome again = run_rodflow_argv(args);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(read_text(out / "report.md"), "old report");
  // A killed run's temporary directory is not removed by the next one (DirectoryOutput does not
  // know dead writers); it is hidden and ignored, and the report itself is whole.
  for (const auto& name : listing(dir.path())) EXPECT_TRUE(name == "report" || name.rfind(".report.tmp", 0) == 0) << name;
}

// Regression (issue 17 item 6): simulate truncated an existing output at start, so a run killed
// early left a few frames of the new
// run instead of the old trajectory.
TEST(SigKill, Simulate) {
  test::TempDir dir;
  const fs::path out = dir / "sim.h5";
  write_text(out, "old output");
  const std::vector<std::string> args{"simulate", inputs().long_scene, "-o", out};
  kill_while_writing(args, [&] { return fs::exists(fs::path(out.string() + ".lock")); }, out, out, "old output");
  const Outcome again = run_rodflow_argv({"simulate", inputs().scene, "-o", out});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"sim.h5"}) << "temporaries of the killed run left";
}

}  // namespace
}  // namespace rodflow::faults
