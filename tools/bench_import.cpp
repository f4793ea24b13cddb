// rodflow bench import: the speed of the LIGGGHTS dump import alone and of the full import
// (rodflow/bench/import_speed.h), in MB/s of dump text and frames/s. Not a test.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "rodflow/bench/import_speed.h"

namespace rodflow::tools {

void register_bench_import(CLI::App& bench) {
  auto opt = std::make_shared<bench::ImportSpeedOptions>();
  CLI::App* cmd = bench.add_subcommand("import", "Speed of `rodflow import liggghts` on dump files (MB/s, frames/s)");
  cmd->add_option("dumps", opt->inputs, "dump files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--repeat", opt->repeat, "runs of each measurement (the best is shown)")->check(CLI::PositiveNumber);
  cmd->add_option("--spheres-per-clump", opt->spheres_per_clump, "as for rodflow import liggghts");
  cmd->add_option("--gzip", opt->gzip, "HDF5 gzip level of the full import")->check(CLI::Range(0, 9));
  cmd->add_option("--threads", opt->threads, "workers, as for rodflow import liggghts (0: one per core)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([opt] { std::fputs(bench::run_import_speed(*opt, command_line()).c_str(), stdout); });
}

}  // namespace rodflow::tools
