// The engine runs of `rodflow bench crosscheck` (crosscheck.h) in its work directory: where each
// realisation lives, running them a few at a time, and the record of their wall times that
// --reuse reads back.
//
// Layout for realisation k of N (name <engine>.r<k>; with N = 1 the name is the engine's alone,
// the layout of single-run work directories):
//   scene.r<k>.toml                                  the scene, seed = base seed + k - 1
//   minimal_dem.r<k>.h5, minimal_dem.r<k>.log         `rodflow simulate` and its output
//   liggghts.r<k>/ (deck, screen.txt, log.cs, dumps)  the LIGGGHTS run; liggghts.r<k>.h5 its import
//   engines.json                                      wall seconds per realisation
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rodflow/common/child_process.h"

namespace rodflow::bench {

// "<engine>.r<k>" (k = 1..n), or "<engine>" when n = 1.
std::string realisation_name(const std::string& engine, int k, int n);

struct RealisationFiles {
  int index = 1;  // k, 1-based
  std::string minimal_dem, liggghts;  // realisation names
  std::filesystem::path scene, minimal_dem_trajectory, minimal_dem_log, liggghts_dir, liggghts_trajectory;
};
RealisationFiles realisation_files(const std::filesystem::path& work, int k, int n);

// One child process of the cross-check: a name for messages and engines.json, its command, and
// the log its output goes to.
struct EngineJob {
  std::string name;
  std::vector<std::string> argv;
  process::ChildOptions options;
  std::filesystem::path log;
};

// Runs the jobs, `workers` at a time, in the order given (put the longest first). Returns each
// job's wall seconds by name. After a failure no further job starts; once the running ones have
// ended, throws DataError starting with `what`, naming the first failed job, how it ended and
// its log.
std::map<std::string, double> run_jobs(const std::vector<EngineJob>& jobs, int workers, const std::string& what);

// engines.json: {"wall_seconds": {name: s, ...}, plus the settings given in `extra`}.
void write_engines_record(const std::filesystem::path& file, const std::map<std::string, double>& seconds,
                          const nlohmann::ordered_json& extra);
// The wall seconds recorded in engines.json (also the single-run record with minimal_dem_seconds
// and liggghts_seconds); empty when the file is missing. Throws DataError (starting with `what`)
// when it cannot be read.
std::map<std::string, double> read_engines_record(const std::filesystem::path& file, const std::string& what);

// Wall seconds from an engine's own log when engines.json has none: minimal_dem's summary line
// ("...; 12.3 s (...)"), the sum of LIGGGHTS's "Loop time" over its run segments; NaN when absent.
double simulate_logged_seconds(const std::filesystem::path& log);
double liggghts_logged_seconds(const std::filesystem::path& log);

}  // namespace rodflow::bench
