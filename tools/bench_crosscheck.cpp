// rodflow bench crosscheck: minimal_dem against LIGGGHTS 3.8 on the downscaled CS scene, N
// realisations per engine, the same analysis for all and a 2 sigma verdict per quantity on the
// realisation means (rodflow/bench/crosscheck.h). Writes
// reports/crosscheck/ (report.md, crosscheck.csv, profiles CSV, figures) as a whole.
#include <iostream>
#include <memory>

#include "commands.h"
#include "rodflow/common/error.h"
#include "rodflow/bench/crosscheck.h"

namespace rodflow::tools {

void register_bench_crosscheck(CLI::App& bench) {
  struct Options {
    bench::CrosscheckOptions run;
    std::string damping_velocity = "half_step", order = "planar";
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  bench::CrosscheckOptions& o = opt->run;
  CLI::App* cmd = bench.add_subcommand(
      "crosscheck",
      "minimal_dem against LIGGGHTS on the downscaled CS scene (realisations per engine, same analysis, verdict per quantity)");
  cmd->add_option("--replicas", o.replicas, "independent realisations per engine (seeds --seed, --seed + 1, ...)")
      ->capture_default_str();
  cmd->add_option("--settle", o.settle, "settling time for both engines (no drive)")->capture_default_str();
  cmd->add_option("--rest-ke", o.rest_kinetic_energy,
                  "a bed is at rest at the start of shear below this kinetic energy per grain (m g d)")
      ->capture_default_str();
  cmd->add_option("--run-time", o.run_time, "driven time")->capture_default_str();
  cmd->add_option("--output-interval", o.output_interval, "time between frames")->capture_default_str();
  cmd->add_option("--window-after", o.window_after, "driven time before the averaging window opens")->capture_default_str();
  cmd->add_option("--strain-kinematic", o.strain_kinematic, "local strain for kinematic_ok (0 accepts all)")
      ->capture_default_str();
  cmd->add_option("--strain-orientation", o.strain_orientation, "local strain for orientation_ok (0 accepts all)")
      ->capture_default_str();
  cmd->add_option("--order-parameter", opt->order, "S definition: planar | director3d | qtensor")->capture_default_str();
  cmd->add_option("--damping-velocity", opt->damping_velocity,
                  "minimal_dem dashpot velocity: half_step (LIGGGHTS) | predicted")
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "scene seed of realisation 1 (both engines)")->capture_default_str();
  cmd->add_option("--ranks", o.ranks, "LIGGGHTS MPI ranks (1: plain liggghts; > 1: mpirun)")->capture_default_str();
  cmd->add_option("--threads", o.threads, "minimal_dem OpenMP threads (0: 1 two at a time, all cores when --sequential)")
      ->capture_default_str();
  cmd->add_flag("--sequential", o.sequential, "one run at a time (default: two at a time, one core each)");
  cmd->add_option("--work", o.work, "work directory (kept; default: a temporary one, removed unless --keep)");
  cmd->add_flag("--keep", o.keep, "keep the temporary work directory");
  cmd->add_option("--notes", o.notes, "Markdown file appended to report.md as its Notes section")->check(CLI::ExistingFile);
  cmd->add_flag("--reuse", o.reuse, "analyse the runs already in --work again (no engine is run)");
  cmd->add_option("--liggghts", o.liggghts, "LIGGGHTS executable")->capture_default_str();
  cmd->add_option("-o,--output", o.output, "report directory (replaced as a whole)")->capture_default_str();
  cmd->add_flag("--json", opt->json, "print JSON");
  cmd->callback([opt] {
    opt->run.damping_velocity = scene::damping_velocity_from_string(opt->damping_velocity);
    if (!analysis::from_string(opt->order, &opt->run.order))
      throw rodflow::UsageError("unknown order parameter '" + opt->order + "' (expected planar, director3d or qtensor)");
    const bench::CrosscheckOutcome r = bench::run_crosscheck(opt->run, command_line());
    if (opt->json)
      std::cout << bench::crosscheck_json(r.run, opt->run.output, r.work_dir);
    else
      std::cout << bench::crosscheck_summary(r.run, opt->run.output, r.work_kept ? r.work_dir : "");
  });
}

}  // namespace rodflow::tools
