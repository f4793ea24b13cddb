// Running a DEM engine as a child process for a benchmark (through process::run, no shell):
// LIGGGHTS 3.8 on a deck of io/liggghts_deck.h (plain `liggghts`, or under mpirun for several
// ranks), with its "Loop time of T on P procs for N steps" lines read back from its log; and this
// binary's own `rodflow simulate --json` on a scene, so that a report measures what users run.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rodflow/common/child_process.h"
#include "rodflow/scene/scene.h"

namespace rodflow::bench {

// Throws DataError (starting with `what`) when `program` (or mpirun, for ranks > 1) is not on PATH.
void require_liggghts(const std::string& program, int ranks, const std::string& what);

// `program -in INPUT -log LOG`, behind `mpirun --allow-run-as-root --oversubscribe -np RANKS`
// when ranks > 1.
std::vector<std::string> liggghts_argv(const std::string& program, int ranks, const std::string& input,
                                       const std::string& log);

// Child options sending standard output and error both to `log` (emptied first), run in
// working_dir (empty: this process's).
process::ChildOptions combined_log(const std::filesystem::path& log, const std::filesystem::path& working_dir = {});

struct LoopTime {
  double seconds = 0;
  int procs = 0;
  std::int64_t steps = 0;
};

// Every "Loop time of" line of a LIGGGHTS log, in order (one per `run`); none when unreadable.
std::vector<LoopTime> loop_times(const std::filesystem::path& log);

// Writes DIR/NAME.toml, runs `RODFLOW simulate NAME.toml -o NAME.h5 --json [--threads N]`
// (threads 0: its default) and returns the summary it printed, with "trajectory" added. The
// command is announced on stderr as "<what>: <command>". RODFLOW: this binary unless given.
nlohmann::json simulate_scene(const scene::Scene& s, const std::filesystem::path& dir, const std::string& name,
                              int threads, const std::string& what,
                              const std::filesystem::path& rodflow = process::self_executable());

}  // namespace rodflow::bench
