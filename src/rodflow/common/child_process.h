// Running a program (usually this rodflow binary itself) as a child process: the one place where
// rodflow starts other programs (subcommands of a campaign or a benchmark, LIGGGHTS, gnuplot).
// posix_spawn, no shell: arguments are passed as they are, nothing is quoted or globbed.
// A child's standard output goes to a file or is captured; its standard error goes to a file or
// is inherited. A failed start or a non-zero exit is a DataError naming the command; a structured
// (JSON) result on standard output is read by a real JSON parser (run_json).
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace rodflow::process {

struct ChildOptions {
  std::filesystem::path stdout_file;  // empty: captured into ChildResult::stdout_text
  std::filesystem::path stderr_file;  // empty: inherited from this process
  std::filesystem::path working_dir;  // empty: this process's
  std::vector<std::pair<std::string, std::string>> environment;  // set (overriding) in the child
  bool append = false;                // open stdout_file / stderr_file for appending
  std::filesystem::path program;      // the program to start; empty: argv[0] (which the child
                                      // then sees as its name, e.g. "rodflow" for self_executable())
};

struct ChildResult {
  int exit_code = -1;       // the child's exit status; -1 when it was killed by a signal
  int signal = 0;           // the signal that ended it, 0 when it exited
  std::string stdout_text;  // captured standard output (when no stdout_file was given)
  double wall_seconds = 0;  // from start to exit
  bool ok() const { return exit_code == 0; }
};

// The path of the running binary (/proc/self/exe, resolved): children that re-run rodflow use it,
// so that a campaign runs the same build as its parent even if the file is replaced meanwhile.
std::filesystem::path self_executable();

// argv[0] is the program: a path, or a name looked up on PATH. Throws DataError when it cannot
// be started; returns whatever exit status it had (see run_checked for an error on non-zero).
ChildResult run(const std::vector<std::string>& argv, const ChildOptions& options = {});

// As run(), and a non-zero exit or a signal is a DataError naming `what`, the command and, when
// captured, the last line of its output.
ChildResult run_checked(const std::vector<std::string>& argv, const std::string& what,
                        const ChildOptions& options = {});

// Runs a command that prints one JSON document on standard output (a rodflow subcommand with
// --json) and returns it parsed. Exit status and parse errors are DataErrors naming `what`.
nlohmann::json run_json(const std::vector<std::string>& argv, const std::string& what,
                        ChildOptions options = {});

// A path (with '/') that is executable, or a name found executable in a directory of PATH.
bool on_path(const std::string& program);

// The command as a user would type it in a shell (for messages and provenance lines).
std::string command_line(const std::vector<std::string>& argv);

}  // namespace rodflow::process
