// `rodflow bench import`: the speed of the LIGGGHTS dump import (io/liggghts_import.h) in MB/s
// of dump text and frames/s, best of several runs: parsing with clump reconstruction alone, then
// the full import with the HDF5 write and input hashing. Wall and CPU seconds are both given: on
// a shared machine the wall time also counts the time other processes held the cores.
#pragma once
#include <string>
#include <vector>

#include "rodflow/io/liggghts_import.h"

namespace rodflow::bench {

struct ImportTiming {
  double seconds = 1e300;  // wall seconds of the best run
  double cpu_seconds = 0;  // its CPU seconds
  io::ImportSummary summary;
};

// The best of `repeat` imports with these options (an output written is removed after each run).
ImportTiming best_import(const io::ImportOptions& o, int repeat);

// "<what>  X MB/s  Y frames/s  (sizes; best of runs: wall, CPU)".
std::string import_speed_line(const std::string& what, const ImportTiming& t);

struct ImportSpeedOptions {
  std::vector<std::string> inputs;  // dump files
  int repeat = 3;
  int spheres_per_clump = 0;  // as for `rodflow import liggghts`
  int gzip = 1;               // HDF5 gzip level of the full import
  int threads = 0;            // workers, as `rodflow import liggghts --threads`
  bool IsValid(std::string* why) const;  // the message names the field
};

// Both measurements, one line each; command_line: the provenance written into the trajectory.
std::string run_import_speed(const ImportSpeedOptions& o, const std::string& command_line);

}  // namespace rodflow::bench
