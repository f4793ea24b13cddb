// Running a DEM engine as a child process (see engine_run.h).
#include "rodflow/bench/engine_run.h"

#include <cstdio>
#include <fstream>
#include <regex>

#include "rodflow/bench/host.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"

namespace rodflow::bench {

namespace fs = std::filesystem;

void require_liggghts(const std::string& program, int ranks, const std::string& what) {
  if (!on_path(program))
    throw DataError(what + ": '" + program + "' not found on PATH (install the Debian package liggghts)");
  if (ranks > 1 && !on_path("mpirun"))
    throw DataError(what + ": 'mpirun' not found on PATH for " + std::to_string(ranks) +
                    " ranks (install the Debian package openmpi-bin, or use --ranks 1)");
}

std::vector<std::string> liggghts_argv(const std::string& program, int ranks, const std::string& input,
                                       const std::string& log) {
  std::vector<std::string> argv;
  if (ranks > 1) argv = {"mpirun", "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks)};
  argv.insert(argv.end(), {program, "-in", input, "-log", log});
  return argv;
}

process::ChildOptions combined_log(const fs::path& log, const fs::path& working_dir) {
  std::error_code ec;
  fs::remove(log, ec);
  process::ChildOptions o;
  o.stdout_file = log;
  o.stderr_file = log;
  o.append = true;  // both streams append to one file: neither overwrites the other
  o.working_dir = working_dir;
  return o;
}

std::vector<LoopTime> loop_times(const fs::path& log) {
  static const std::regex loop(R"(Loop time of ([0-9.eE+-]+) on ([0-9]+) procs for ([0-9]+) steps)");
  std::ifstream in(log);
  std::vector<LoopTime> out;
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, loop)) out.push_back({std::stod(m[1].str()), std::stoi(m[2].str()), std::stoll(m[3].str())});
  return out;
}

nlohmann::json simulate_scene(const scene::Scene& s, const fs::path& dir, const std::string& name, int threads,
                              const std::string& what, const fs::path& rodflow) {
  const fs::path scene_path = dir / (name + ".toml"), traj = dir / (name + ".h5");
  write_text_atomically(scene_path, scene::to_toml(s));
  std::vector<std::string> argv = {rodflow.string(), "simulate", scene_path.string(), "-o",
                                   traj.string(), "--json"};
  if (threads > 0) argv.insert(argv.end(), {"--threads", std::to_string(threads)});
  std::fprintf(stderr, "%s: %s\n", what.c_str(), process::command_line(argv).c_str());
  nlohmann::json j = process::run_json(argv, what);
  j["trajectory"] = traj.string();
  return j;
}

}  // namespace rodflow::bench
