// rodflow reproduce [--campaign quick|paper|FILE.toml] [-o reports/DIR] [--work DIR] [--jobs J]
// [--dry-run]: the paper's reproduction as one command (campaign/runner.h; docs/campaign.md).
// Progress (realisation i/N, stage, elapsed, ETA) goes to stderr; stdout gets the fit line, the
// case table and one summary line (or JSON); --dry-run lists what would run and its estimated cost.
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "rodflow/campaign/runner.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"

namespace rodflow::tools {

void register_reproduce(CLI::App& root) {
  struct Options {
    campaign::RunnerOptions runner;
    std::string output, work;
    int threads = -1;
    bool dry_run = false;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "reproduce", "Run a campaign (simulate/import, analyze, fit, report): the paper's reproduction");
  cmd->add_option("--campaign", opt->runner.campaign, "quick | paper | FILE.toml (docs/campaign.md)")->capture_default_str();
  cmd->add_option("-o,--output", opt->output, "report directory (default reports/<campaign>/; replaced as a whole)");
  cmd->add_option("--work", opt->work, "work directory for scenes, trajectories, analyses (default runs/<campaign>/)");
  cmd->add_option("--threads", opt->threads,
                  "OpenMP threads of each simulation (default: the scene's; with --jobs J > 1, cores / J)");
  cmd->add_option("--jobs", opt->runner.jobs, "realisations simulated and analysed at once (fit and report after all)")
      ->capture_default_str();
  cmd->add_option("--rate", opt->runner.rate, "grain-sphere steps/s assumed for the ETA until a run is measured")
      ->capture_default_str();
  cmd->add_flag("--dry-run", opt->dry_run, "list the cases, what would run and the estimated cost; run nothing");
  cmd->add_flag("--resimulate", opt->runner.resimulate, "simulate every case even when its trajectory is reusable");
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  cmd->callback([opt] {
    campaign::RunnerOptions o = opt->runner;
    if (!opt->output.empty()) o.output = opt->output;
    if (!opt->work.empty()) o.work = opt->work;
    if (opt->threads >= 0) o.threads = opt->threads;
    o.command_line = command_line();
    o.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    campaign::CampaignPlan plan;
    campaign::plan_campaign(o, plan);
    if (opt->dry_run) {
      const campaign::DryRun dry = campaign::dry_run(plan, o);
      if (opt->json)
        std::cout << campaign::to_json(plan, dry, o).dump(2) << "\n";
      else
        campaign::print_dry_run(plan, dry, o, std::cout);
      return;
    }
    const auto folder = plan.output.parent_path();  // created by the runner, only on success
    const bool new_folder = !folder.empty() && !std::filesystem::exists(folder);
    const campaign::CampaignSummary s = campaign::reproduce(plan, o);
    if (new_folder) notice_line("created directory " + folder.string() + " for " + plan.output.string());
    if (opt->json)
      std::cout << campaign::to_json(plan, s).dump(2) << "\n";
    else
      campaign::print_summary(plan, s, std::cout);
  });
}

}  // namespace rodflow::tools
