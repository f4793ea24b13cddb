// The rodflow command line: one file per subcommand, each adding itself to the root app.
// A subcommand's callback does the work; errors are thrown as rodflow::Error and turned into
// one line on stderr and an exit code by main.cpp (2 usage, 1 data/runtime).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rodflow/io/clump_builder.h"

#include "rodflow/common/progress.h"

namespace rodflow::io {
struct ImportOptions;
}

namespace rodflow::tools {

void register_clump(CLI::App& root);
void register_inspect(CLI::App& root);
void register_import(CLI::App& root);
void register_bench(CLI::App& root);
void register_analyze(CLI::App& root);   // tools/analyze.cpp
void register_scene(CLI::App& root);     // tools/scene.cpp
void register_simulate(CLI::App& root);  // tools/simulate.cpp (minimal_dem)
void register_deck(CLI::App& root);      // tools/deck.cpp
void register_fit(CLI::App& root);       // tools/fit.cpp
void register_report(CLI::App& root);    // tools/report.cpp
void register_reproduce(CLI::App& root);  // tools/reproduce.cpp (campaigns)
void register_export(CLI::App& root);     // tools/export.cpp (XDMF, GSD, LAMMPS dump)

// Children of `rodflow bench` (tools/bench_<name>.cpp), registered in bench.cpp.
void register_bench_import(CLI::App& bench);
void register_bench_dem(CLI::App& bench);  // tools/bench_dem.cpp
void register_bench_analyze(CLI::App& bench);  // tools/bench_analyze.cpp
void register_bench_accuracy(CLI::App& bench);   // tools/bench_accuracy.cpp
void register_bench_stability(CLI::App& bench);  // tools/bench_stability.cpp
void register_bench_crosscheck(CLI::App& bench);  // tools/bench_crosscheck.cpp
void register_bench_coverage(CLI::App& bench);    // tools/bench_coverage.cpp

// The command line as typed, for provenance.
const std::string& command_line();

// --progress-interval S and --quiet (tools/progress_options.cpp).
struct ProgressFlags {
  double interval = kDefaultProgressInterval;
  bool quiet = false;
  ProgressOptions options() const;  // the mode from --quiet and whether stderr is a terminal
};
void add_progress_options(CLI::App* cmd, ProgressFlags& flags);

// The options describing LIGGGHTS dump input (tools/dump_options.cpp), defined once for
// `rodflow import liggghts` and `rodflow analyze` on dumps: --dt, --units, --diameter, --gravity,
// --density, --author, --spheres-per-clump, --grain-types, --wall-types, --rigidity-tolerance,
// --gzip, --threads. (--scene and -o are each command's own.)
struct DumpFlags {
  double dt = 0.0;
  int spheres_per_clump = 0;
  std::vector<int> grain_types{1};
  std::vector<int> wall_types;
  double rigidity_tolerance = io::ClumpOptions{}.rigidity_tolerance;
  std::string units = "reduced";
  double diameter = 0.0, gravity = 0.0, density = 0.0;
  std::string author;
  int gzip = 1;
  int threads = 0;
  std::vector<CLI::Option*> given;
  CLI::Option *diameter_option = nullptr, *gravity_option = nullptr, *density_option = nullptr;

  bool any_given() const;  // one of them is on the command line
  // The import's options for these dumps (patterns expanded) and scene ("" : none; validated).
  io::ImportOptions import_options(const std::vector<std::string>& inputs, const std::string& scene) const;
};
void add_dump_options(CLI::App* cmd, DumpFlags& flags);

// Prints "rodflow: notice: MESSAGE" on stderr (one line).
void notice_line(const std::string& message);

}  // namespace rodflow::tools
