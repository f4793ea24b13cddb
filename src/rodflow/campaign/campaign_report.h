// What `rodflow reproduce` adds to the report of a campaign (docs/campaign.md): the "Campaign"
// section at the end of report.md (manifest path and SHA-256, work directory, command line, wall
// times, jobs and threads; per realisation its case, replica, seed, kind, engine, trajectory source,
// R, N_p, steps, cost in grain-sphere steps, cores, wall seconds, core-seconds, import and analyze
// seconds and measured rate; the manifest text) and campaign.csv, the same table with its units
// sidecar campaign.units.csv (report/data_table.h).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rodflow/campaign/campaign_csv.h"
#include "rodflow/campaign/plan.h"
#include "rodflow/report/data_table.h"

namespace rodflow::campaign {

// Where a case's trajectory came from.
enum class Source { kSimulated, kReused, kImported };
std::string to_string(Source source);

// What running one case took.
struct CaseRun {
  Source source = Source::kImported;
  // Wall seconds of the producer: `rodflow simulate` (minimal_dem), the LIGGGHTS run around its
  // launcher (mpirun/srun), or `rodflow import` (a shipped dump); 0 when reused.
  double produce_seconds = 0, analyze_seconds = 0;
  int cores = 0;               // simulated: threads (minimal_dem) or ranks (LIGGGHTS) of the run that made it
  double core_seconds = 0;     // simulated now: produce_seconds x cores
  double import_seconds = 0;   // `rodflow import liggghts`: LIGGGHTS dumps, or a shipped dump (= produce_seconds)
  double rate = 0;             // measured grain-sphere steps/s (simulated, or the earlier run of a reused one)
  double earlier_seconds = 0;  // reused: the wall time of the run that simulated it (0: unknown)
  nlohmann::json analysis;     // what `rodflow analyze --json` printed
};

// The campaign as run, for its report section.
struct CampaignRecord {
  const Manifest* manifest = nullptr;
  std::filesystem::path manifest_path;  // as found (find_manifest)
  std::filesystem::path work;
  std::string command_line;
  double wall_seconds = 0, fit_seconds = 0, report_seconds = 0;
  int jobs = 1;                        // realisations run at once
  std::optional<int> threads;          // of each simulation (unset: the scene's)
  const std::vector<CasePlan>* plans = nullptr;  // one per realisation
  const std::vector<CaseRun>* runs = nullptr;
  bool report_only = false;  // --report-only: the realisations ran before (earlier runs, batch jobs)
};

// "H:MM:SS" (negative or non-finite: 0:00:00).
std::string hms(double seconds);

// Grain-sphere steps simulated at this run (the cases whose source is kSimulated).
double simulated_cost(const CampaignRecord& record);

// The Markdown section appended to report.md (starts with "\n## Campaign\n"), ending with the
// manifest text (manifest_text: the file's bytes).
std::string campaign_section(const CampaignRecord& record, const std::string& manifest_text);

// campaign.csv: one row per realisation, numbers only in its number columns (campaign.units.csv
// beside it: report/data_table.h).
report::DataTable campaign_table(const CampaignRecord& record);

}  // namespace rodflow::campaign
