// rodflow bench: benchmarks (speed, accuracy against run time). Never run as tests: tests
// check correctness only. Each child is in tools/bench_<name>.cpp.
#include "commands.h"

namespace rodflow::tools {

void register_bench(CLI::App& root) {
  CLI::App* bench = root.add_subcommand("bench", "Benchmarks: import, dem, analyze (speed; never run as tests)");
  bench->require_subcommand(1);
  register_bench_import(*bench);
  register_bench_dem(*bench);
  register_bench_analyze(*bench);
  register_bench_accuracy(*bench);
  register_bench_stability(*bench);
  register_bench_crosscheck(*bench);
  register_bench_coverage(*bench);
}

}  // namespace rodflow::tools
