// `rodflow simulate` (run/simulation.h) and the CLI's file errors (common/input_file.h):
// an existing output survives a SIGKILL of a new run to the same path (the trajectory is written
// under another name and renamed at the end); a checkpointed run writes OUTPUT.partial and
// renames it; options are checked with messages naming the field; a missing, unreadable or
// directory input is one line "PATH: reason" and exit 1 in every subcommand; a missing output
// directory is created with one notice line.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "../test_util.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/common/sha256.h"
#include "rodflow/run/simulation.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::run {
namespace {

namespace fs = std::filesystem;

// A 60-body CS cell with soft contacts: about a second of wall time per time unit on one core.
std::string write_scene(const test::TempDir& dir, const std::string& name, double run_time) {
  const std::string path = (dir / name).string();
  std::string out;
  EXPECT_EQ(test::run_rodflow("scene --preset cs --set lx=21 --set n_particles=60 --set kn=2e5 --set settle_time=0.5 "
                              "--set run_time=" + std::to_string(run_time) + " --set output_interval=0.05 -o " + path,
                              &out),
            0)
      << out;
  return path;
}

bool has_temporary_of(const fs::path& output) {
  for (const auto& e : fs::directory_iterator(output.parent_path()))
    if (e.path().filename().string().rfind(output.filename().string() + ".", 0) == 0) return true;
  return false;
}

TEST(Simulate, ExistingOutputSurvivesAKilledRun) {
  test::TempDir dir;
  const std::string quick = write_scene(dir, "quick.toml", 0.1), slow = write_scene(dir, "slow.toml", 200.0);
  const fs::path traj = dir / "t.h5";
  std::string out;
  ASSERT_EQ(test::run_rodflow("simulate " + quick + " -o " + traj.string() + " --threads 1", &out), 0) << out;
  const std::string before = sha256_file(traj);

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string bin = test::rodflow_binary().string();
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(bin.c_str(), bin.c_str(), "simulate", slow.c_str(), "-o", traj.c_str(), "--threads", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once its trajectory is being written (or after 1.5 s at the latest).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
  while (std::chrono::steady_clock::now() < deadline && !has_temporary_of(traj))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, WNOHANG), 0) << "simulate ended before it could be killed";
  kill(pid, SIGKILL);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(sha256_file(traj), before) << "the killed run replaced the existing trajectory";
  EXPECT_EQ(schema::TrajectoryReader(traj).header().scene.numbers.at("run_time"), 0.1);

  // The next run to the same path removes the dead run's temporary and replaces the output.
  ASSERT_EQ(test::run_rodflow("simulate " + quick + " -o " + traj.string() + " --threads 1", &out), 0) << out;
  EXPECT_FALSE(has_temporary_of(traj));
}

TEST(Simulate, CheckpointedRunWritesPartialAndRenamesIt) {
  test::TempDir dir;
  const std::string scene = write_scene(dir, "s.toml", 0.3);
  const fs::path traj = dir / "t.h5", ck = dir / "ck.h5";
  std::string out;
  ASSERT_EQ(test::run_rodflow("simulate " + scene + " -o " + traj.string() + " --threads 1 --checkpoint " + ck.string() +
                                  " --checkpoint-interval 0.1 --json",
                              &out),
            0)
      << out;
  EXPECT_TRUE(fs::exists(traj));
  EXPECT_TRUE(fs::exists(ck));
  EXPECT_FALSE(fs::exists(in_progress_path(traj)));
  EXPECT_EQ(in_progress_path(traj), dir / "t.h5.partial");
  // Resuming a finished run takes its output up again and ends with the same frames.
  const std::size_t frames = schema::TrajectoryReader(traj).frames();
  ASSERT_EQ(test::run_rodflow("simulate " + scene + " -o " + traj.string() + " --threads 1 --checkpoint " + ck.string() +
                                  " --resume",
                              &out),
            0)
      << out;
  EXPECT_NE(out.find("resuming from"), std::string::npos) << out;
  EXPECT_EQ(schema::TrajectoryReader(traj).frames(), frames);
}

TEST(SimulateOptions, MessagesNameTheField) {
  SimulateOptions o;
  o.scene = "s.toml";
  o.output = "t.h5";
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.resume = true;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("resume"), std::string::npos) << why;
  o.resume = false;
  o.checkpoint = "ck.h5";
  o.checkpoint_interval = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("checkpoint_interval"), std::string::npos) << why;
  o.checkpoint_interval.reset();
  o.neighbor_check_every = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("neighbor_check_every"), std::string::npos) << why;
  EXPECT_THROW(simulate(o), UsageError);
}

// The one line a command printed about path (stdout and stderr together).
std::string line_naming(const std::string& out, const std::string& path) {
  const auto at = out.find(path);
  if (at == std::string::npos) return "";
  const auto begin = out.rfind('\n', at), end = out.find('\n', at);
  return out.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1));
}

TEST(CommandLineFiles, MissingOrDirectoryInputIsExit1NamingThePathInEverySubcommand) {
  test::TempDir dir;
  const std::string missing = (dir / "missing.h5").string(), folder = dir.path().string();
  fs::create_directories(dir / "in.h5");  // a directory where a file is expected
  const std::string as_dir = (dir / "in.h5").string();
  const std::string out_file = (dir / "o.h5").string();
  const std::vector<std::string> commands = {
      "simulate IN -o " + out_file,
      "analyze IN -o " + out_file,
      "inspect IN",
      "import liggghts IN -o " + out_file,
      "deck IN -o " + (dir / "deck").string(),
      "report --fit IN IN -o " + (dir / "rep").string(),
  };
  for (std::string c : commands) {
    for (const auto& [input, reason] : {std::pair{missing, std::string("No such file or directory")},
                                        std::pair{as_dir, std::string("is a directory")}}) {
      std::string cmd = c;
      for (auto at = cmd.find("IN"); at != std::string::npos; at = cmd.find("IN", at + input.size()))
        cmd.replace(at, 2, input);
      std::string out;
      EXPECT_EQ(test::run_rodflow(cmd, &out), 1) << cmd << "\n" << out;
      const std::string line = line_naming(out, input);
      EXPECT_NE(line.find(reason), std::string::npos) << cmd << "\n" << out;
      EXPECT_FALSE(fs::exists(out_file)) << cmd;
    }
  }
  (void)folder;
}

TEST(CommandLineFiles, UnreadableInputNamesTheReason) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads every file";
  test::TempDir dir;
  const fs::path f = dir / "locked.toml";
  std::ofstream(f) << "x = 1\n";
  fs::permissions(f, fs::perms::none);
  try {
    require_input_file(f);
    ADD_FAILURE() << "unreadable file accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("Permission denied"), std::string::npos) << e.what();
  }
}

TEST(CommandLineFiles, MissingOutputDirectoryIsCreatedWithANotice) {
  test::TempDir dir;
  const std::string scene = (dir / "new" / "deeper" / "s.toml").string();
  std::string out;
  ASSERT_EQ(test::run_rodflow("scene --preset cs --set lx=21 --set n_particles=60 -o " + scene, &out), 0) << out;
  EXPECT_TRUE(fs::exists(scene));
  EXPECT_NE(out.find("notice: created directory " + (dir / "new" / "deeper").string()), std::string::npos) << out;
  // An output whose folder is a file: one line naming it, exit 1.
  std::ofstream(dir / "plain") << "x";
  EXPECT_EQ(test::run_rodflow("scene --preset cs -o " + (dir / "plain" / "s.toml").string(), &out), 1) << out;
  EXPECT_NE(out.find((dir / "plain").string() + ": not a directory"), std::string::npos) << out;
}

}  // namespace
}  // namespace rodflow::run
