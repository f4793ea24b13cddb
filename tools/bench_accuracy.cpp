// rodflow bench accuracy [-o reports/accuracy/]: error against run time — the DEM time step, the
// statistics against the averaging window and the stiffness — as a report directory of tables
// (Markdown + CSV) and log-log figures (rodflow/bench/accuracy.h).
#include <cstdio>
#include <memory>

#include "commands.h"
#include "rodflow/bench/accuracy.h"

namespace rodflow::tools {

void register_bench_accuracy(CLI::App& bench) {
  struct Options {
    bench::AccuracyOptions run;
    std::vector<std::string> studies = {"dt", "stats", "stiffness"};
  };
  auto opt = std::make_shared<Options>();
  bench::AccuracyOptions& o = opt->run;
  CLI::App* cmd = bench.add_subcommand("accuracy", "Error against run time: DEM time step, statistics, stiffness (report)");
  cmd->add_option("-o,--output", o.output, "report directory (replaced as a whole)")->capture_default_str();
  cmd->add_option("--trajectories", o.trajectories, "CS trajectories for the statistics study (default: runs/quick/*.h5)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--studies", opt->studies, "any of dt, stats, stiffness")->delimiter(',')->capture_default_str();
  cmd->add_option("--replicas", o.replicas, "statistics study: realisations (seeds 1..N) of each cell run here")
      ->capture_default_str();
  cmd->add_option("--cell-lengths", o.cell_lengths, "statistics study: Lx of the cells run here (d), comma-separated")
      ->delimiter(',');
  cmd->add_flag("--quick", o.quick, "shorter runs (about a third of the time)");
  cmd->add_flag("--keep-work", o.keep_work, "keep the work directory (scenes, trajectories)");
  cmd->add_option("--threads", o.threads, "OpenMP threads of the runs (0 = all cores)");
  cmd->callback([opt] {
    opt->run.studies.clear();
    for (const auto& s : opt->studies) opt->run.studies.push_back(bench::accuracy_study_from_string(s));
    const bench::AccuracyOutcome r = bench::run_accuracy(opt->run, command_line());
    std::printf("%s/report.md: %zu studies in %.1f s\n", opt->run.output.c_str(), r.studies, r.wall_seconds);
  });
}

}  // namespace rodflow::tools
