// `rodflow reproduce` as a library entry point (docs/campaign.md): reads a campaign manifest,
// plans the realisations of its cases (plan.h: a case with replicas = N has N, <case>.r1 ..
// <case>.rN) and runs every realisation through the subcommands themselves, spawned as child
// processes of this binary (common/child_process.h), so that the result is byte-for-byte what the
// same commands typed by hand give:
//   minimal_dem case:  <work>/<name>.scene.toml (the scene library, as `rodflow scene`), then
//                      `rodflow simulate` (skipped when <name>.h5 is complete and records the same
//                      scene sha256), then `rodflow analyze --group <case> --replica <k>`;
//   shipped dump:      `rodflow import liggghts`, then `rodflow analyze --group <case> --replica 1`;
//   up to --jobs realisations at once (job_pool.h), then `rodflow fit` over the realisations with
//   fit = true (and again on analyses with each other shear-rate derivative method: b's
//   systematic uncertainty) and `rodflow report` over all.
// The report directory is staged in <work>/report, copied into a temporary sibling of the output
// with the Campaign section (campaign_report.h) added to report.md and campaign.csv, then renamed
// into place as a whole (report/directory_output.h).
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
#include "rodflow/campaign/manifest.h"
#include "rodflow/campaign/plan.h"

namespace rodflow::campaign {

struct RunnerOptions {
  std::string campaign = "quick";                // quick | paper | FILE.toml
  std::optional<std::filesystem::path> output;   // unset: reports/<campaign>
  std::optional<std::filesystem::path> work;     // unset: runs/<campaign>
  std::optional<int> threads;                    // of each simulation; unset: the scene's (jobs = 1)
                                                 // or cores / jobs (jobs > 1)
  int jobs = 1;                                  // realisations simulated/analysed at once
  double rate = 4e6;  // grain-sphere steps per second before any run is measured (dense CS beds, 2 cores)
  bool resimulate = false;
  std::string command_line;  // for the report
  // Progress lines ("[reproduce i/N] case: stage  elapsed  ETA", notices), one at a time.
  std::function<void(const std::string&)> progress;

  // Messages name the field.
  bool IsValid(std::string* why) const;
};

// The most realisations run at once (--jobs): far above any one machine's cores.
inline constexpr int kMaxJobs = 256;

// The threads each simulation gets: options.threads when set; else, with jobs > 1, cores / jobs
// (at least 1, so that jobs x threads <= cores); else unset (the scene's threads).
std::optional<int> simulation_threads(const RunnerOptions& options, int cores);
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

// `--dry-run`: what would run (simulate / reuse / import / blocked) and the estimated cost.
struct DryRunCase {
  std::string action;  // simulate | reuse | import | "blocked: PATH REASON"
};
struct DryRun {
  std::vector<DryRunCase> cases;  // as plan.realisations
  double pending_cost = 0;        // grain-sphere steps still to simulate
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
  std::size_t count(Source source) const;
};
// Throws DataError naming the manifest and case when a stage fails, UsageError for bad options.
CampaignSummary reproduce(const CampaignPlan& plan, const RunnerOptions& options);
// The fit line, the case table (the report's cases.csv) and one summary line.
void print_summary(const CampaignPlan& plan, const CampaignSummary& s, std::ostream& os);
nlohmann::ordered_json to_json(const CampaignPlan& plan, const CampaignSummary& s);

}  // namespace rodflow::campaign
