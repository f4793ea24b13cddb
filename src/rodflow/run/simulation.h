// `rodflow simulate` as a library entry point: reads and validates a scene file, prepares the
// run (minimal_dem/preparation.h), streams its trajectory (trajectory_header.h,
// frame_observables.h) and returns a summary.
// Guards: dt above the stable limit is refused (scene validation); the run stops with a clear
// error, keeping the frames written so far, on a non-finite state or an overlap above
// overlap_limit; the skin guard (System::skin_guard) warns once when contacts may have been
// missed between neighbour-list builds and the summary counts the occurrences.
// Output: the trajectory is written under another name in the output's directory and renamed
// over the output at the end, so that a run killed (or failed) at any moment leaves an existing
// output untouched. Without a checkpoint the name is a temporary of common/atomic_output.h;
// with one it is in_progress_path(output) = OUTPUT.partial, which a resumed run continues.
// Checkpoint/restart (docs/checkpoint.md): with a checkpoint file the whole Run state is written
// atomically (minimal_dem/checkpoint.h) at the first frame boundary after every
// checkpoint_interval of simulated time; resume reads it, refuses another scene (SHA-256 of the
// scene text), reopens the trajectory in progress keeping exactly the frames written up to the
// checkpoint and goes on: the trajectory is bit-identical to an uninterrupted run's.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace rodflow::run {

struct SimulateProgress {
  std::string stage;  // settle, prep, drive, run
  double time = 0, end_time = 0;
  double steps_per_second = 0;
  double eta_seconds = 0;
  double max_overlap = 0;
};

struct SimulateOptions {
  std::filesystem::path scene;   // scene file (TOML)
  std::filesystem::path output;  // trajectory (.h5)
  std::optional<std::filesystem::path> checkpoint;
  std::optional<double> checkpoint_interval;  // unset: 10 output intervals
  bool resume = false;                        // continue from checkpoint (starts afresh when it does not exist)
  std::optional<int> threads;                 // unset: the scene's; 0: all cores
  int neighbor_check_every = 1;
  std::string command_line;  // for the trajectory's provenance
  std::string author;        // the trajectory's H5MD author (empty: $USER, schema::author_from_environment())
  // Notices and warnings, one line each ("notice: ...", "warning: ...", "resuming from ...").
  std::function<void(const std::string&)> notice;
  // Called after every frame when set.
  std::function<void(const SimulateProgress&)> progress;

  // Messages name the field.
  bool IsValid(std::string* why) const;
};

struct SimulateSummary {
  std::string output;
  std::string kind;
  std::size_t bodies = 0;
  std::int64_t steps = 0, steps_this_run = 0;
  std::size_t frames = 0;
  double time = 0;
  std::optional<double> resumed_from_time;
  double settle_kinetic_energy = 0, kinetic_energy = 0, rotational_energy = 0, max_overlap = 0;
  std::size_t neighbor_builds = 0;
  std::int64_t skin_guard_events = 0;
  double skin_guard_worst_displacement = 0;
  std::size_t checkpoints_written = 0;
  double checkpoint_seconds = 0;
  double wall_seconds = 0;
  double grain_sphere_steps_per_second = 0;
  int threads = 1;  // OpenMP threads the run used (the rate is at this many)
};

// The name of the trajectory in progress of a checkpointed run to output.
std::filesystem::path in_progress_path(const std::filesystem::path& output);

// Runs the scene. Throws UsageError for invalid options, DataError for a bad scene, a refused
// resume, a guard that stopped the run (the frames so far are then moved to the output) or a
// failed write (an existing output is then left as it was).
SimulateSummary simulate(const SimulateOptions& options);

// The summary as `rodflow simulate --json` prints it, and as one line.
nlohmann::ordered_json to_json(const SimulateSummary& summary);
std::string one_line(const SimulateSummary& summary);

}  // namespace rodflow::run
