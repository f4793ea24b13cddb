// rodflow bench import: speed of the LIGGGHTS dump import alone (parse, clump reconstruction,
// and separately the full import with the HDF5 write and input hashing), in MB/s of dump text
// and frames/s; best of --repeat runs. Not a test.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sys/resource.h>

#include "commands.h"
#include "rodflow/io/liggghts_import.h"

namespace rodflow::tools {
namespace {

// CPU time of the process (all threads), s: on a shared machine the wall time also counts
// the time other processes held the cores.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Best {
  double seconds = 1e300;
  double cpu = 0.0;
  io::ImportSummary summary;
};

Best run(io::ImportOptions o, int repeat) {
  Best best;
  for (int k = 0; k < repeat; ++k) {
    const double cpu0 = cpu_seconds();
    io::ImportSummary s = io::import_liggghts(o);
    const double cpu = cpu_seconds() - cpu0;
    if (s.seconds < best.seconds) best.seconds = s.seconds, best.cpu = cpu, best.summary = s;
    if (!o.output.empty()) std::filesystem::remove(o.output);
  }
  return best;
}

void print(const char* what, const Best& b) {
  std::printf("%-34s %8.1f MB/s  %8.1f frames/s  (%.1f MB, %zu frames x %zu bodies; best of runs: %.3f s wall, %.3f s CPU)\n",
              what, b.summary.text_bytes / b.seconds / 1e6, b.summary.frames_parsed / b.seconds,
              b.summary.text_bytes / 1e6, b.summary.frames_parsed, b.summary.bodies, b.seconds, b.cpu);
}

}  // namespace

void register_bench_import(CLI::App& bench) {
  struct Options {
    std::vector<std::string> inputs;
    int repeat = 3;
    int spheres_per_clump = 0;
    int gzip = 1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand("import", "Speed of `rodflow import liggghts` on dump files (MB/s, frames/s)");
  cmd->add_option("dumps", opt->inputs, "dump files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--repeat", opt->repeat, "runs of each measurement (the best is shown)")->check(CLI::PositiveNumber);
  cmd->add_option("--spheres-per-clump", opt->spheres_per_clump, "as for rodflow import liggghts");
  cmd->add_option("--gzip", opt->gzip, "HDF5 gzip level of the full import")->check(CLI::Range(0, 9));
  cmd->callback([opt] {
    io::ImportOptions o;
    for (const auto& p : opt->inputs) o.inputs.emplace_back(p);
    o.clumps.spheres_per_clump = opt->spheres_per_clump;
    o.dt = 1.0;
    o.warn = [](const std::string&) {};
    o.command_line = command_line();
    print("parse + clumps (no output)", run(o, opt->repeat));
    std::random_device rd;
    o.output = std::filesystem::temp_directory_path() / ("rodflow-bench-import-" + std::to_string(rd()) + ".h5");
    o.write.gzip_level = opt->gzip;
    print(("full import (gzip " + std::to_string(opt->gzip) + ", sha256)").c_str(), run(o, opt->repeat));
  });
}

}  // namespace rodflow::tools
