// Running a DEM engine as a child process for a benchmark (through process::run, no shell): this
// binary's own `rodflow simulate --json` on a scene, so that a report measures what users run.
// LIGGGHTS (its command line under mpirun, its "Loop time" lines, one log for both streams) is
// io/liggghts_run.h, shared with `rodflow deck --run` and the campaigns.
#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "rodflow/common/child_process.h"
#include "rodflow/scene/scene.h"

namespace rodflow::bench {

// Writes DIR/NAME.toml, runs `RODFLOW simulate NAME.toml -o NAME.h5 --json [--threads N]`
// (threads 0: its default) and returns the summary it printed, with "trajectory" added. The
// command is announced on stderr as "<what>: <command>". RODFLOW: this binary unless given.
nlohmann::json simulate_scene(const scene::Scene& s, const std::filesystem::path& dir, const std::string& name,
                              int threads, const std::string& what,
                              const std::filesystem::path& rodflow = process::self_executable());

}  // namespace rodflow::bench
