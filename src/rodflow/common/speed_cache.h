// The engine speed measured on this machine, cached between commands: `rodflow bench dem` writes
// the best minimal_dem rate (grain-sphere steps per second) of its largest thread count into
// $XDG_CACHE_HOME/rodflow/dem_speed.json (default ~/.cache/rodflow/dem_speed.json), with the host
// name, the threads and the date; `rodflow reproduce --dry-run` reads it to estimate a campaign's
// cost (docs/campaign.md#cost-before-it-runs). With --vs-liggghts it also caches the best LIGGGHTS
// rate of its largest rank count, for the campaigns' LIGGGHTS cases. JSON: {"host", "threads",
// "grain_sphere_steps_per_second", "clumps", "date"[, "liggghts_ranks",
// "liggghts_grain_sphere_steps_per_second"]}.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

namespace rodflow {

struct DemSpeed {
  std::string host;
  int threads = 1;
  double rate = 0;  // grain-sphere steps per second of one run at `threads` threads
  int clumps = 0;   // of the benchmark scene
  std::string date;  // UTC, ISO 8601
  int liggghts_ranks = 0;      // 0: no LIGGGHTS row was run
  double liggghts_rate = 0;    // grain-sphere steps per second of LIGGGHTS on liggghts_ranks ranks
};

// $XDG_CACHE_HOME/rodflow/dem_speed.json, else $HOME/.cache/rodflow/dem_speed.json; empty when
// neither variable is set.
std::filesystem::path dem_speed_cache_path();

// This machine's host name (gethostname).
std::string host_name();

// Writes the cache atomically (creating its folder). Throws DataError when it cannot.
void write_dem_speed(const std::filesystem::path& path, const DemSpeed& speed);
// The cached speed, or nullopt when the file is absent, unreadable, or lacks a positive rate
// (a cache is a hint: never an error).
std::optional<DemSpeed> read_dem_speed(const std::filesystem::path& path);

}  // namespace rodflow
