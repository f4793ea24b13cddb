// rodflow reproduce [--campaign quick|paper|FILE.toml] [-o reports/DIR] [--work DIR] [--jobs J]
// [--executor local|slurm] [--dry-run] [--status] [--report-only]: the paper's reproduction as one
// command (campaign/runner.h, campaign/slurm_executor.h; docs/campaign.md).
// Progress (realisation i/N, stage, elapsed, ETA; every --progress-interval s the realisations
// done / running / left, or a live line on a terminal) goes to stderr; stdout gets the fit line,
// the case table and one summary line (or JSON); --dry-run lists what would run and its estimated
// cost; --status the state of every realisation; --executor slurm submits batch jobs and returns.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "rodflow/campaign/runner.h"
#include "rodflow/campaign/slurm_executor.h"
#include "rodflow/common/error.h"
#include "rodflow/common/speed_cache.h"

namespace rodflow::tools {

void register_reproduce(CLI::App& root) {
  struct Options {
    campaign::RunnerOptions runner;
    std::string output, work, executor = "local";
    int threads = -1;
    double rate = 0;
    bool dry_run = false, status = false, json = false;
    ProgressFlags progress;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "reproduce", "Run a campaign (simulate/import, analyze, fit, report): the paper's reproduction");
  cmd->add_option("--campaign", opt->runner.campaign, "quick | paper | FILE.toml (docs/campaign.md)")->capture_default_str();
  cmd->add_option("-o,--output", opt->output, "report directory (default reports/<campaign>/; replaced as a whole)");
  cmd->add_option("--work", opt->work, "work directory for scenes, trajectories, analyses (default runs/<campaign>/)");
  cmd->add_option("--executor", opt->executor,
                  "local: child processes here (--jobs at once); slurm: one sbatch job per realisation, then a fit "
                  "and report job (returns once submitted)")
      ->capture_default_str();
  cmd->add_option("--threads", opt->threads,
                  "OpenMP threads of each simulation (default: the scene's; with --jobs J > 1, cores / J)");
  cmd->add_option("--jobs", opt->runner.jobs, "realisations simulated and analysed at once (fit and report after all)")
      ->capture_default_str();
  cmd->add_option("--rate", opt->rate,
                  "grain-sphere steps/s of one minimal_dem simulation on every core, for the ETA and --dry-run "
                  "(default: measured by earlier runs in --work, else by `rodflow bench dem`, else 4e6)");
  cmd->add_option("--partition", opt->runner.slurm.partition, "slurm: sbatch --partition (over [executor.slurm])");
  cmd->add_option("--account", opt->runner.slurm.account, "slurm: sbatch --account (over [executor.slurm])");
  cmd->add_option("--sbatch-arg", opt->runner.slurm.sbatch, "slurm: a further sbatch option, e.g. --sbatch-arg=--qos=long")
      ->allow_extra_args(false);
  cmd->add_option("--srun-arg", opt->runner.slurm.srun,
                  "slurm: a further srun option of the LIGGGHTS cases, e.g. --srun-arg=--mpi=pmix")
      ->allow_extra_args(false);
  cmd->add_flag("--dry-run", opt->dry_run, "list the cases, what would run and the estimated cost; run nothing");
  cmd->add_flag("--status", opt->status, "print each realisation's state (work directory, squeue, sacct); run nothing");
  cmd->add_flag("--report-only", opt->runner.report_only,
                "only fit and report: every realisation is done (the slurm executor's last job runs this)");
  cmd->add_flag("--resimulate", opt->runner.resimulate, "simulate every case even when its trajectory is reusable");
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  add_progress_options(cmd, opt->progress);
  cmd->callback([opt] {
    campaign::RunnerOptions o = opt->runner;
    if (!opt->output.empty()) o.output = opt->output;
    if (!opt->work.empty()) o.work = opt->work;
    if (opt->threads >= 0) o.threads = opt->threads;
    if (opt->rate != 0) o.rate = opt->rate;
    o.executor = campaign::executor_from_string(opt->executor);
    o.speed_cache = dem_speed_cache_path();
    o.command_line = command_line();
    auto meter = std::make_shared<ProgressMeter>(opt->progress.options());
    if (meter->mode() != ProgressMode::kQuiet) {
      o.progress = [meter](const std::string& line) { meter->notice(line); };
      o.status = [meter](const std::string& line) { meter->update([&] { return line; }); };
      o.status_period = std::min(1.0, opt->progress.interval);  // the meter keeps to the interval
    }
    // Children print lines into a batch log; under the live display (or --quiet) they are quiet.
    o.child_progress = meter->mode() == ProgressMode::kLines ? ProgressMode::kLines : ProgressMode::kQuiet;
    o.progress_interval = opt->progress.interval;
    campaign::CampaignPlan plan;
    campaign::plan_campaign(o, plan);
    auto print = [&](const auto& result, auto&& text) {
      if (opt->json) std::cout << campaign::to_json(plan, result).dump(2) << "\n";
      else text(std::cout);
    };
    if (opt->status) {
      const campaign::CampaignState st = campaign::campaign_state(plan);
      return print(st, [&](std::ostream& os) { campaign::print_state(plan, st, os); });
    }
    if (opt->dry_run) {
      const campaign::DryRun dry = campaign::dry_run(plan, o);
      if (opt->json) std::cout << campaign::to_json(plan, dry, o).dump(2) << "\n";
      else campaign::print_dry_run(plan, dry, o, std::cout);
      return;
    }
    if (o.executor == campaign::Executor::kSlurm && !o.report_only) {
      const campaign::Submission sub = campaign::submit_campaign(plan, o);
      return print(sub, [&](std::ostream& os) { campaign::print_submission(plan, sub, os); });
    }
    const auto folder = plan.output.parent_path();  // created by the runner, only on success
    const bool new_folder = !folder.empty() && !std::filesystem::exists(folder);
    const campaign::CampaignSummary s = [&] {
      try {
        return campaign::reproduce(plan, o);
      } catch (...) {
        meter->finish();  // the error line must start a clean line
        throw;
      }
    }();
    meter->finish();
    if (new_folder) notice_line("created directory " + folder.string() + " for " + plan.output.string());
    print(s, [&](std::ostream& os) { campaign::print_summary(plan, s, os); });
  });
}

}  // namespace rodflow::tools
