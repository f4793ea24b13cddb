// rodflow bench analyze [TRAJ] [--dump DUMP --baseline SCRIPT]: the speed of the full per-case analysis in clump-frames per second,
// with the frame reading alone beside it, and optionally a numpy baseline script timed in the
// same run (rodflow/bench/analyze_speed.h). Not a test.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "rodflow/bench/analyze_speed.h"

namespace rodflow::tools {

void register_bench_analyze(CLI::App& bench) {
  auto opt = std::make_shared<bench::AnalyzeSpeedOptions>();
  CLI::App* cmd = bench.add_subcommand("analyze", "Speed of `rodflow analyze` on a trajectory (clump-frames/s)");
  cmd->add_option("trajectory", opt->trajectory, "trajectory .h5 (optional with --dump: then only the dump-to-answer time)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--repeat", opt->repeat, "runs of each measurement (the best is shown)")->check(CLI::PositiveNumber);
  cmd->add_option("--baseline", opt->baseline, "numpy baseline script to time beside (needs --dump)")->check(CLI::ExistingFile);
  cmd->add_option("--dump", opt->dump,
                  "a LIGGGHTS dump (the one TRAJ was imported from): the baseline parses it, and `rodflow analyze "
                  "DUMP` is timed from the dump to the answer")
      ->check(CLI::ExistingFile);
  cmd->add_option("--analyze-args", opt->analyze_args,
                  "arguments added to `rodflow analyze DUMP` (e.g. --analyze-args=--dt,2e-5)")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--python", opt->python, "interpreter for the baseline (with numpy)")->capture_default_str();
  cmd->callback([opt] { std::fputs(bench::run_analyze_speed(*opt).c_str(), stdout); });
}

}  // namespace rodflow::tools
