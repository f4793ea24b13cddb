// The report of `rodflow bench crosscheck` (see crosscheck_compare.h for the verdict): the
// comparison table (Markdown and crosscheck.csv), the realisations table (the kinetic energy of
// each bed when the shear starts, the global values; realisations.csv), each realisation's slice
// profiles as CSV, the figure of each compared profile, report.md (scene, runs, analysis options,
// rule, result, notes), and the JSON and one-paragraph summaries printed on the terminal. Rendering only: every number
// arrives in a CrosscheckRun.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <filesystem>
#include <string>
#include <vector>

#include "rodflow/analysis/case_analysis.h"
#include "rodflow/bench/crosscheck_compare.h"
#include "rodflow/report/figure.h"
#include "rodflow/report/table.h"
#include "rodflow/scene/scene.h"

namespace rodflow::bench {

// One realisation of one engine.
struct RealisationSummary {
  std::string name;  // minimal_dem.r2, liggghts.r2 (one realisation: minimal_dem, liggghts)
  std::int64_t seed = 0;
  double wall_seconds = std::numeric_limits<double>::quiet_NaN();
  std::size_t frames = 0;         // frames analysed (t <= the common end)
  std::size_t window_frames = 0;  // of those, in the averaging window
  double analysis_seconds = 0;
  // The bed at the start of shear: the frame nearest to it, and the grains' kinetic energy
  // (translational + rotational) per grain there, in m g d.
  double rest_time = std::numeric_limits<double>::quiet_NaN();
  double rest_kinetic_energy = std::numeric_limits<double>::quiet_NaN();
};

struct EngineSummary {
  std::string command;  // as the report shows it (realisation 1's)
  std::vector<RealisationSummary> realisations;
  double wall_seconds() const;  // summed over realisations
};

// Everything report.md says, gathered by run_crosscheck (crosscheck.h).
struct CrosscheckRun {
  std::string command_line, version, timestamp;  // provenance
  scene::Scene scene;                            // resolved, realisation 1's seed
  int replicas = 1;                              // realisations per engine
  EngineSummary minimal_dem, liggghts;
  int workers = 2;          // engine runs at a time (1: one after the other)
  bool reused = false;      // wall times read back from an earlier run (--reuse)
  std::size_t dump_files = 0;
  std::vector<std::string> import_summaries;  // io::ImportSummary::one_line() per LIGGGHTS realisation
  std::vector<std::string> import_warnings, liggghts_notes;
  analysis::AnalysisOptions analysis;
  double window_end = 0;  // the common last frame time of all trajectories
  double rest_threshold = 0;  // a bed is at rest below this kinetic energy per grain (m g d)
  std::vector<ComparisonRow> rows;
  std::vector<std::string> figures;  // figure names under figures/
  std::string figure_note;           // why figures were not rendered ("" when they were)
  std::string notes;                 // Markdown appended as the Notes section ("" for none)
  double total_seconds = 0;
  // The realisations whose bed was not at rest when the shear started (KE above the threshold
  // or not measured), by name.
  std::vector<std::string> not_at_rest() const;
};

report::Table comparison_table(const std::vector<ComparisonRow>& rows);
std::string comparison_csv(const std::vector<ComparisonRow>& rows);
std::string profiles_csv(const analysis::Profiles& p);

// The realisations one by one (engine, realisation, seed, KE at the start of shear, the global
// rows' values), Markdown and the long CSV of every row's value per realisation.
report::Table realisations_table(const CrosscheckRun& run);
std::string realisations_csv(const CrosscheckRun& run);

// One figure per compared profile from its rows: each engine's mean with the rule's error bar,
// and its realisations as points, offset by -/+0.05 d in z.
report::Figure profile_figure(const ProfileQuantity& q, const std::vector<ComparisonRow>& rows, double window_start);

std::string crosscheck_markdown(const CrosscheckRun& run);

// What the terminal shows: the JSON document of --json, or the table and a summary line.
std::string crosscheck_json(const CrosscheckRun& run, const std::string& report_dir, const std::string& work_dir);
std::string crosscheck_summary(const CrosscheckRun& run, const std::string& report_dir, const std::string& kept_work_dir);

}  // namespace rodflow::bench
