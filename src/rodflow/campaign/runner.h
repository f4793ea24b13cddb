// `rodflow reproduce` as a library entry point (docs/campaign.md): reads a campaign manifest,
// plans the realisations of its cases (plan.h: a case with replicas = N has N, <case>.r1 ..
// <case>.rN) and runs every realisation through the subcommands themselves, spawned as child
// processes of this binary (common/child_process.h), so that the result is byte-for-byte what the
// same commands typed by hand give:
//   minimal_dem case:  <work>/<name>.scene.toml (the scene library, as `rodflow scene`), then
//                      `rodflow simulate` (skipped when <name>.h5 is complete and records the same
//                      scene sha256), then `rodflow analyze --group <case> --replica <k>`;
//   LIGGGHTS case:     the scene file, then `rodflow deck --run` (LIGGGHTS under mpirun on its
//                      ranks) and `rodflow import liggghts` of its dumps (skipped when <name>.h5
//                      is complete and records the same scene text), then `rodflow analyze`;
//   shipped dump:      `rodflow import liggghts`, then `rodflow analyze --group <case> --replica 1`;
//   up to --jobs realisations at once (job_pool.h), then `rodflow fit` over the realisations with
//   fit = true (and again on analyses with each other shear-rate derivative method: b's
//   systematic uncertainty) and `rodflow report` over all.
// The report directory is staged in <work>/report, copied into a temporary sibling of the output
// with the Campaign section (campaign_report.h) added to report.md and campaign.csv, then renamed
// into place as a whole (report/directory_output.h).
// This is the local executor; the commands of a realisation are realisation_commands.h, shared
// with the Slurm executor (slurm_executor.h), whose last job runs the fit and report here
// (report_only). Progress: stage lines and, every status_period, the campaign's state.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rodflow/campaign/campaign_report.h"
#include "rodflow/campaign/cost_estimate.h"
#include "rodflow/campaign/manifest.h"
#include "rodflow/campaign/plan.h"
#include "rodflow/common/progress.h"

namespace rodflow::campaign {

// Where the realisations run: child processes of this one (--jobs at once), or one batch job each.
enum class Executor { kLocal, kSlurm };
std::string to_string(Executor executor);              // local | slurm
Executor executor_from_string(const std::string& text);  // throws UsageError

struct RunnerOptions {
  std::string campaign = "quick";                // quick | paper | FILE.toml
  std::optional<std::filesystem::path> output;   // unset: reports/<campaign>
  std::optional<std::filesystem::path> work;     // unset: runs/<campaign>
  std::optional<int> threads;                    // of each simulation; unset: the scene's (jobs = 1)
                                                 // or cores / jobs (jobs > 1)
  int jobs = 1;                                  // realisations simulated/analysed at once
  // Grain-sphere steps per second of one simulation on every core, assumed before a run is
  // measured; unset: estimated (cost_estimate.h: the work directory's earlier runs, the bench dem
  // cache, else kDefaultRate).
  std::optional<double> rate;
  std::filesystem::path speed_cache;  // the bench dem cache (common/speed_cache.h); empty: none
  bool resimulate = false;
  // Only fit and report: every realisation's trajectory and analysis are in the work directory
  // (as the Slurm executor's jobs leave them); nothing is simulated, imported or analysed but
  // the other derivative methods' analyses.
  bool report_only = false;
  Executor executor = Executor::kLocal;
  SlurmSettings slurm;  // added to the manifest's [executor.slurm] (partition, account: replace)
  std::string command_line;  // for the report
  // Progress lines ("[reproduce i/N] case: stage  elapsed  ETA", notices), one at a time.
  std::function<void(const std::string&)> progress;
  // The campaign's state ("[reproduce] D done, R running, L left  elapsed  ETA"), every
  // status_period seconds of wall clock while realisations run (0: never), one at a time with
  // the progress lines.
  std::function<void(const std::string&)> status;
  double status_period = 0;
  // The progress display of the simulate and import children: kLines (a line every
  // progress_interval s, their stderr being the campaign's) or kQuiet (--quiet).
  ProgressMode child_progress = ProgressMode::kLines;
  double progress_interval = kDefaultProgressInterval;

  // Messages name the field.
  bool IsValid(std::string* why) const;
};

// The most realisations run at once (--jobs): far above any one machine's cores.
inline constexpr int kMaxJobs = 256;

// The threads each simulation gets: options.threads when set; else, with jobs > 1, cores / jobs
// (at least 1, so that jobs x threads <= cores); else unset (the scene's threads).
std::optional<int> simulation_threads(const RunnerOptions& options, int cores);
// The costliest simulations first (longest processing time first: a campaign does not end with
// one long realisation running alone), ties and the realisations that need no simulation
// (reused, imported) in plan order after them. The Slurm executor submits in this order.
std::vector<std::size_t> costliest_first(const std::vector<CasePlan>& realisations, const std::vector<bool>& to_simulate);
// The order in which the local executor starts the realisations: plan order with one job,
// costliest_first with several.
std::vector<std::size_t> launch_order(const std::vector<CasePlan>& realisations, const std::vector<bool>& to_simulate,
                                      int jobs);
// The cores this process may run on (its CPU affinity mask).
int available_cores();

// The campaign read and planned, nothing run.
struct CampaignPlan {
  Manifest manifest;
  std::filesystem::path manifest_path;
  std::filesystem::path work, output;
  std::vector<CasePlan> realisations;  // every realisation of every case, in manifest order; point into manifest.cases
  double total_cost = 0;               // grain-sphere steps

  CampaignPlan() = default;
  CampaignPlan(const CampaignPlan&) = delete;  // cases point into manifest
  CampaignPlan& operator=(const CampaignPlan&) = delete;
};
// Throws UsageError for invalid options or an unknown campaign, DataError for a bad manifest.
void plan_campaign(const RunnerOptions& options, CampaignPlan& plan);

// `--dry-run`: what would run (simulate / reuse / import / blocked) and the estimated cost at
// the expected rate (cost_estimate.h).
struct DryRunCase {
  std::string action;  // simulate | reuse | import | "blocked: PATH REASON"
  int cpus = 1;        // the cores it gets: its resources' cpus (slurm), or the local threads; LIGGGHTS: its ranks
  double seconds = 0;  // its estimated wall time when simulated (0 otherwise)
  double core_hours = 0;  // at its engine's rate
};
struct DryRun {
  std::vector<DryRunCase> cases;  // as plan.realisations
  double pending_cost = 0;        // grain-sphere steps still to simulate
  double pending_liggghts_cost = 0;  // of which by LIGGGHTS
  RateEstimate rate;              // minimal_dem's
  RateEstimate liggghts_rate;     // LIGGGHTS's (used when a case has engine = "liggghts")
  bool liggghts = false;          // some case has
  int cores = 1;                  // of this machine (the local executor's)
  const RateEstimate& rate_of(const CasePlan& p) const { return p.liggghts() ? liggghts_rate : rate; }
};
DryRun dry_run(const CampaignPlan& plan, const RunnerOptions& options);
void print_dry_run(const CampaignPlan& plan, const DryRun& dry, const RunnerOptions& options, std::ostream& os);
nlohmann::ordered_json to_json(const CampaignPlan& plan, const DryRun& dry, const RunnerOptions& options);

// The campaign run to its report.
struct CampaignSummary {
  std::vector<CaseRun> runs;  // as plan.realisations
  nlohmann::json fit;         // fit.json
  nlohmann::json report;      // what `rodflow report --json` printed
  double wall_seconds = 0;
  double simulated_cost = 0;
  bool report_only = false;  // nothing ran but the fit and report (--report-only)
  std::size_t count(Source source) const;
};
// Throws DataError naming the manifest and case when a stage fails (with report_only: when a
// realisation is not done), UsageError for bad options. Runs locally whatever options.executor.
CampaignSummary reproduce(const CampaignPlan& plan, const RunnerOptions& options);
// The fit line, the case table (the report's cases.csv) and one summary line.
void print_summary(const CampaignPlan& plan, const CampaignSummary& s, std::ostream& os);
nlohmann::ordered_json to_json(const CampaignPlan& plan, const CampaignSummary& s);

}  // namespace rodflow::campaign
