// Atomic outputs (common/atomic_output.h): commit renames into place, an uncommitted output
// leaves the old file untouched and no temporary, and the temporaries of killed processes of
// this host are removed by the next output to the same path (those of live processes stay).
#include "rodflow/common/atomic_output.h"

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "test_util.h"

namespace rodflow {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// The pid of a child that has exited and been reaped: no process has it (until reused).
pid_t dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

std::string temporary_prefix(const fs::path& final_path) {
  // The name an output of this process uses, up to its pid.
  AtomicOutput probe(final_path);
  const std::string name = probe.temporary_path().filename().string();
  const std::string pid = "." + std::to_string(getpid()) + ".";
  return name.substr(0, name.rfind(pid) + 1);
}

TEST(AtomicOutput, CommitRenamesAndAbandonedOutputLeavesTheOldFile) {
  test::TempDir dir;
  const fs::path target = dir / "out.txt";
  write(target, "old");
  {
    AtomicOutput out(target);
    write(out.temporary_path(), "half-written");
  }  // no commit
  EXPECT_EQ(read(target), "old");
  EXPECT_EQ(entries(dir.path()), 1u) << "the temporary must be gone";
  write_text_atomically(target, "new");
  EXPECT_EQ(read(target), "new");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicOutput, RemovesTemporariesOfDeadProcessesOnly) {
  test::TempDir dir;
  const fs::path target = dir / "ck.h5";
  const std::string prefix = temporary_prefix(target);  // ck.h5.tmp.<host>.
  ASSERT_EQ(prefix.rfind("ck.h5.tmp.", 0), 0u) << prefix;
  const fs::path stale = dir / (prefix + std::to_string(dead_pid()) + ".42");
  const fs::path live = dir / (prefix + std::to_string(getppid()) + ".7");  // a live process
  const fs::path other_host = dir / ("ck.h5.tmp.some-other-host." + std::to_string(dead_pid()) + ".1");
  const fs::path other_file = dir / (std::string("other.h5.tmp.") + prefix.substr(10) + std::to_string(dead_pid()) + ".3");
  const fs::path not_a_pid = dir / (prefix + "123456789012345678901234.5");  // ignored, no throw
  for (const auto& p : {stale, live, other_host, other_file, not_a_pid}) write(p, "x");
  const std::vector<fs::path> removed = remove_stale_temporaries(target);
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(removed[0], stale);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other_host));
  EXPECT_TRUE(fs::exists(other_file));
  EXPECT_TRUE(fs::exists(not_a_pid));
  // A new output to the same path does the same on its own.
  write(stale, "x");
  write_text_atomically(target, "done");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(read(target), "done");
}

}  // namespace
}  // namespace rodflow
