// Fault: two processes write one output at the same time. The second is refused (exit 1, one
// line naming the first one's pid) while the first finishes normally: two imports to one -o,
// two simulate runs on one checkpoint (--resume), two simulate runs to one trajectory. The
// commands run through the binary (run_rodflow_argv).
#include <signal.h>

#include "faults/fault_run.h"

namespace rodflow::faults {
namespace {

constexpr double kStartSeconds = 120;  // until the first writer holds its lock (a loaded machine)

// Starts first, waits for its lock file, stops it, runs second, resumes it, and checks that the second was refused
// naming the first while the first is left to finish (finish_first) or killed.
void expect_second_refused(const std::vector<std::string>& first, const fs::path& locked,
                           const std::vector<std::string>& second, bool finish_first) {
  test::TempDir scratch;
  const pid_t pid = start_rodflow(first, scratch / "stderr");
  ASSERT_GT(pid, 0);
  const fs::path lock = locked.string() + ".lock";
  const bool holding = wait_until([&] { return fs::exists(lock) && fs::file_size(lock) > 0; }, kStartSeconds);
  // The first writer is stopped while the second runs, so that it cannot finish (and release its
  // lock) first on a fast or a loaded machine: the second always meets a held lock.
  if (holding) kill(pid, SIGSTOP);
  const Outcome refused = holding ? run_rodflow_argv(second) : Outcome{};
  kill(pid, SIGCONT);
  if (!finish_first) kill(pid, SIGKILL);
  const Outcome o = wait_rodflow(pid, scratch / "stderr");
  ASSERT_TRUE(holding) << "the first writer never took its lock: " << o.err;
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_EQ(refused.lines(), 1u) << refused.err;
  EXPECT_NE(refused.err.find(locked.string() + ": being written by another process (pid " + std::to_string(pid) + " on "),
            std::string::npos)
      << refused.err;
  if (finish_first) {
    EXPECT_EQ(o.exit_code, 0) << o.err;
  }
}

TEST(ConcurrentWriters, TwoImportsToOneOutput) {
  test::TempDir dir;
  const fs::path out = dir / "cs.h5";
  const std::vector<std::string> args{"import", "liggghts", inputs().dump, "-o", out, "--dt", "1e-5"};
  expect_second_refused(args, out, args, true);
  EXPECT_EQ(listing(dir.path()), std::set<std::string>{"cs.h5"});
  const Outcome inspect = run_rodflow_argv({"inspect", out});
  EXPECT_EQ(inspect.exit_code, 0) << inspect.err;
}

TEST(ConcurrentWriters, TwoResumesOnOneCheckpoint) {
  test::TempDir dir;
  const fs::path ck = dir / "ck.h5";
  auto run = [&](const std::string& out) {
    return std::vector<std::string>{"simulate", inputs().long_scene, "-o", dir / out, "--checkpoint", ck, "--resume"};
  };
  expect_second_refused(run("a.h5"), ck, run("b.h5"), false);
}

TEST(ConcurrentWriters, TwoSimulationsToOneTrajectory) {
  test::TempDir dir;
  const fs::path out = dir / "sim.h5";
  const std::vector<std::string> args{"simulate", inputs().long_scene, "-o", out};
  expect_second_refused(args, out, args, false);
}

}  // namespace
}  // namespace rodflow::faults
