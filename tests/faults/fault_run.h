// Shared by the fault suite (tests/faults/): runs the rodflow binary as a child process (to be
// waited for, or killed while it writes), the small inputs every fault needs (built once per
// test program from the shipped LIGGGHTS dump), a small tmpfs that can be filled up (root only),
// and listings of what a run left in a directory.
#pragma once
#include <fcntl.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "test_util.h"

extern char** environ;

namespace rodflow::faults {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;  // -1 when killed by a signal
  int signal = 0;
  std::string err;  // standard error
  std::size_t lines() const {
    std::size_t n = 0;
    for (char c : err) n += c == '\n';
    return n + (!err.empty() && err.back() != '\n');
  }
  std::string first_line() const { return err.substr(0, err.find('\n')); }
};

// Starts `rodflow args...` with standard error into err_file (standard output discarded).
inline pid_t start_rodflow(const std::vector<std::string>& args, const fs::path& err_file) {
  std::vector<std::string> argv_text{test::rodflow_binary().string()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

inline Outcome wait_rodflow(pid_t pid, const fs::path& err_file) {
  Outcome o;
  int status = 0;
  if (pid <= 0 || waitpid(pid, &status, 0) != pid) return o;
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  std::ifstream in(err_file);
  o.err.assign(std::istreambuf_iterator<char>(in), {});
  return o;
}

// run_rodflow with the arguments as a list (paths with spaces stay whole) and stderr apart.
inline Outcome run_rodflow_argv(const std::vector<std::string>& args) {
  char name[] = "/tmp/rodflow-fault-stderr-XXXXXX";
  const int fd = mkstemp(name);
  if (fd >= 0) close(fd);
  const Outcome o = wait_rodflow(start_rodflow(args, name), name);
  fs::remove(name);
  return o;
}

// Polls until ready() or the time is up; returns ready().
inline bool wait_until(const std::function<bool()>& ready, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!ready()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// Names in dir (sorted).
inline std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) names.insert(it->path().filename().string());
  return names;
}

// True when dir holds an entry whose name starts with prefix.
inline bool has_entry_starting(const fs::path& dir, const std::string& prefix) {
  for (const auto& n : listing(dir))
    if (n.rfind(prefix, 0) == 0) return true;
  return false;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
inline void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// The inputs of the faults, made once per test program: the shipped clump shear-cell dump, its
// import (50 frames x 500 clumps, 2.5 MB), its analysis, a fit of it and a small scene.
struct Inputs {
  fs::path dir;
  fs::path dump;        // 3 MB gzip, 9.7 MB of text
  fs::path trajectory;  // import of dump
  fs::path analysis;    // analyze of trajectory (every slice accepted)
  fs::path fit;         // fit of analysis
  fs::path scene;       // 40 bodies, 22 frames, a few seconds
  fs::path long_scene;  // the same for a minute or more (to be killed)
};

inline const Inputs& inputs() {
  static test::TempDir dir;
  static const Inputs made = [] {
    Inputs in;
    in.dir = dir.path();
    in.dump = test::data_dir() / "liggghts" / "cs_clump_R2" / "dump.cs_clump.txt.gz";
    in.trajectory = dir / "cs.h5";
    in.analysis = dir / "cs.analysis.h5";
    in.fit = dir / "fit.json";
    in.scene = dir / "small.toml";
    in.long_scene = dir / "long.toml";
    const std::string scene = "[scene]\nkind = \"cs\"\nn_particles = 40\nlx = 6.0\nly = 4.0\n[contact]\nkn = 2e5\n"
                              "[run]\nsettle_time = 0.5\noutput_interval = 0.05\nthreads = 1\n";
    write_text(in.scene, scene + "run_time = 0.5\n");
    write_text(in.long_scene, scene + "run_time = 200.0\n");
    const Outcome i = run_rodflow_argv({"import", "liggghts", in.dump, "-o", in.trajectory, "--dt", "1e-5"});
    const Outcome a = run_rodflow_argv({"analyze", in.trajectory, "-o", in.analysis, "--strain-kinematic", "0",
                                        "--strain-orientation", "0", "--window-start", "0"});
    // The dump is a transient from a random deposit: its slices drift, and the fit only has to exist.
    const Outcome f = run_rodflow_argv({"fit", in.analysis, "-o", in.fit, "--bootstrap", "0", "--keep-drifting"});
    if (i.exit_code != 0 || a.exit_code != 0 || f.exit_code != 0)
      ADD_FAILURE() << "fault inputs: import " << i.err << "analyze " << a.err << "fit " << f.err;
    return in;
  }();
  return made;
}

// A tmpfs of a few MB mounted on a fresh directory (needs root: mount(2)), unmounted at scope
// exit. skip_reason() is non-empty when it could not be mounted.
class SmallDisk {
 public:
  explicit SmallDisk(std::size_t bytes) {
    if (geteuid() != 0) {
      reason_ = "mounting a tmpfs needs root (CI runs as root)";
      return;
    }
    const std::string options = "size=" + std::to_string(bytes);
    if (mount("tmpfs", dir_.path().c_str(), "tmpfs", 0, options.c_str()) != 0) {
      reason_ = std::string("mount -t tmpfs failed: ") + std::strerror(errno);
      return;
    }
    mounted_ = true;
  }
  ~SmallDisk() {
    if (mounted_) umount2(dir_.path().c_str(), MNT_DETACH);
  }
  const std::string& skip_reason() const { return reason_; }
  fs::path operator/(const std::string& name) const { return dir_ / name; }
  const fs::path& path() const { return dir_.path(); }
  // Fills the disk with a file until only about `left` bytes are free.
  void fill_leaving(std::size_t left) {
    std::ofstream f(dir_ / "filler", std::ios::binary);
    const std::string block(4096, '\0');
    while (free_bytes() > left + block.size()) {
      f.write(block.data(), static_cast<std::streamsize>(block.size()));
      f.flush();
      if (!f) break;
    }
  }
  std::size_t free_bytes() const { return fs::space(dir_.path()).available; }

 private:
  test::TempDir dir_;
  bool mounted_ = false;
  std::string reason_;
};

}  // namespace rodflow::faults
