#include "rodflow/common/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>

#include "rodflow/common/error.h"

extern char** environ;

namespace rodflow::process {
namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& a) {
  if (!a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                        "_-./=:,+%@") == std::string::npos)
    return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string last_line(const std::string& text) {
  std::size_t end = text.find_last_not_of("\r\n");
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

// The environment of the child: this process's, with the options' variables set.
std::vector<std::string> child_environment(const ChildOptions& o) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string kv = *e;
    const std::string key = kv.substr(0, kv.find('='));
    bool overridden = false;
    for (const auto& [k, v] : o.environment) overridden = overridden || k == key;
    if (!overridden) env.push_back(kv);
  }
  for (const auto& [k, v] : o.environment) env.push_back(k + "=" + v);
  return env;
}

}  // namespace

fs::path self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("/proc/self/exe") : p;
}

bool on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + quoted(a);
  return s;
}

ChildResult run(const std::vector<std::string>& argv, const ChildOptions& options) {
  if (argv.empty()) throw DataError("run: empty command");
  const std::string cmd = command_line(argv);
  int pipe_fd[2] = {-1, -1};
  const bool capture = options.stdout_file.empty();
  if (capture && pipe2(pipe_fd, O_CLOEXEC) != 0)
    throw DataError("cannot start `" + cmd + "`: pipe: " + std::strerror(errno));

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const int flags = O_WRONLY | O_CREAT | (options.append ? O_APPEND : O_TRUNC);
  if (capture) {
    posix_spawn_file_actions_adddup2(&fa, pipe_fd[1], 1);
  } else {
    posix_spawn_file_actions_addopen(&fa, 1, options.stdout_file.c_str(), flags, 0644);
  }
  if (!options.stderr_file.empty())
    posix_spawn_file_actions_addopen(&fa, 2, options.stderr_file.c_str(), flags, 0644);
  if (!options.working_dir.empty()) posix_spawn_file_actions_addchdir_np(&fa, options.working_dir.c_str());

  std::vector<std::string> args = argv;
  std::vector<char*> c_argv;
  for (auto& a : args) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  std::vector<std::string> env = child_environment(options);
  std::vector<char*> c_env;
  for (auto& e : env) c_env.push_back(e.data());
  c_env.push_back(nullptr);

  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const std::string program = options.program.empty() ? argv[0] : options.program.string();
  const bool has_slash = program.find('/') != std::string::npos;
  const int rc = has_slash ? posix_spawn(&pid, program.c_str(), &fa, nullptr, c_argv.data(), c_env.data())
                           : posix_spawnp(&pid, program.c_str(), &fa, nullptr, c_argv.data(), c_env.data());
  posix_spawn_file_actions_destroy(&fa);
  if (capture) close(pipe_fd[1]);
  if (rc != 0) {
    if (capture) close(pipe_fd[0]);
    throw DataError("cannot start `" + cmd + "`: " + std::strerror(rc));
  }

  ChildResult result;
  if (capture) {
    char buf[65536];
    for (;;) {
      const ssize_t n = read(pipe_fd[0], buf, sizeof buf);
      if (n > 0) {
        result.stdout_text.append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        break;
      }
    }
    close(pipe_fd[0]);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw DataError("`" + cmd + "`: waitpid: " + std::strerror(errno));
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
  }
  return result;
}

ChildResult run_checked(const std::vector<std::string>& argv, const std::string& what, const ChildOptions& options) {
  ChildResult r = run(argv, options);
  if (r.ok()) return r;
  std::string why = r.signal ? "killed by signal " + std::to_string(r.signal) : "exit " + std::to_string(r.exit_code);
  std::string tail = last_line(r.stdout_text);
  if (tail.empty() && !options.stderr_file.empty()) {
    std::ifstream in(options.stderr_file);
    std::stringstream ss;
    ss << in.rdbuf();
    tail = last_line(ss.str());
  }
  if (!options.stdout_file.empty()) why += "; its output: " + options.stdout_file.string();
  if (!tail.empty()) why += "; last line: " + tail;
  throw DataError(what + ": `" + command_line(argv) + "` failed (" + why + ")");
}

nlohmann::json run_json(const std::vector<std::string>& argv, const std::string& what, ChildOptions options) {
  std::string text;
  if (options.stdout_file.empty()) {
    text = run_checked(argv, what, options).stdout_text;
  } else {
    run_checked(argv, what, options);
    std::ifstream in(options.stdout_file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw DataError(what + ": `" + command_line(argv) + "` did not print one JSON document (" + e.what() + ")");
  }
}

}  // namespace rodflow::process
