// Running a DEM engine as a child process (see engine_run.h).
#include "rodflow/bench/engine_run.h"

#include <cstdio>

#include "rodflow/common/atomic_output.h"

namespace rodflow::bench {

namespace fs = std::filesystem;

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
