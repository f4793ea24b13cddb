// Atomic outputs (common/atomic_output.h): commit renames into place, an uncommitted output
// leaves the old file untouched and no temporary, and the temporaries of killed processes of
// this host are removed by the next output to the same path (those of live processes stay).
// One writer per output: a second process is refused with a message naming the first, also
// after the first was killed the next writer goes ahead; failures name the user's path and errno.
#include "rodflow/common/atomic_output.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "rodflow/common/error.h"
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

// A child process that holds an AtomicOutput on path until it is killed. Returns its pid once
// the output is taken.
pid_t child_holding(const fs::path& path) {
  int ready[2];
  if (pipe(ready) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(ready[0]);
    AtomicOutput out(path);
    const char c = 'x';
    if (::write(ready[1], &c, 1) != 1) _exit(1);
    for (;;) pause();
  }
  close(ready[1]);
  char c = 0;
  const bool ok = ::read(ready[0], &c, 1) == 1;
  close(ready[0]);
  return ok ? pid : -1;
}

std::string error_of_writing(const fs::path& path) {
  try {
    write_text_atomically(path, "second");
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicOutput, SecondWriterIsRefusedNamingTheFirst) {
  test::TempDir dir;
  const fs::path target = dir / "out.h5";
  write(target, "old");
  const pid_t first = child_holding(target);
  ASSERT_GT(first, 0);
  const std::string message = error_of_writing(target);
  EXPECT_NE(message.find(target.string() + ": being written by another process (pid " + std::to_string(first) + " on "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("refusing a second writer"), std::string::npos) << message;
  EXPECT_EQ(read(target), "old");
  // Killed (SIGKILL cannot be caught): the lock goes with the process, and its lock file and
  // temporary do not stop the next writer.
  kill(first, SIGKILL);
  int status = 0;
  waitpid(first, &status, 0);
  EXPECT_TRUE(fs::exists(lock_path_of(target)));
  EXPECT_EQ(error_of_writing(target), "");
  EXPECT_EQ(read(target), "second");
  EXPECT_EQ(entries(dir.path()), 1u) << "the lock file and the killed writer's temporary must be gone";
}

TEST(AtomicOutput, LockIsReentrantWithinAProcess) {
  // simulate holds its checkpoint's lock for the whole run and rewrites the checkpoint.
  test::TempDir dir;
  const fs::path target = dir / "ck.h5";
  OutputLock run(target);
  write_text_atomically(target, "one");
  write_text_atomically(target, "two");
  EXPECT_EQ(read(target), "two");
  EXPECT_TRUE(fs::exists(run.lock_path())) << "still held by run";
  const pid_t pid = fork();
  if (pid == 0) {  // another process is refused while run holds it
    try {
      OutputLock again(target);
    } catch (const DataError&) {
      _exit(3);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 3);
}

TEST(AtomicOutput, CreationFailureNamesTheOutputAndTheReason) {
  test::TempDir dir;
  // A name that fits, whose temporary (name.tmp.<host>.<pid>.<n>) is too long for the file system.
  const fs::path long_name = dir / (std::string(240, 'a') + ".h5");
  try {
    AtomicOutput out(long_name);
    ADD_FAILURE() << "created " << out.temporary_path();
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(long_name.string() + ": cannot create file: File name too long (temporary ", 0),
              0u)
        << e.what();
  }
  // A parent that is a file, and a missing directory that cannot be made.
  write(dir / "plain", "x");
  const std::string message = error_of_writing(dir / "plain" / "out.txt");
  EXPECT_EQ(message.rfind((dir / "plain" / "out.txt").string() + ": cannot create file: Not a directory", 0), 0u) << message;
  const std::string deeper = error_of_writing(dir / "plain" / "sub" / "out.txt");
  EXPECT_EQ(deeper.rfind((dir / "plain" / "sub" / "out.txt").string() + ": cannot create its directory", 0), 0u) << deeper;
  EXPECT_NE(deeper.find("Not a directory"), std::string::npos) << deeper;
}

}  // namespace
}  // namespace rodflow
