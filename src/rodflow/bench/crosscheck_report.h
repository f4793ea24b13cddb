// The report of `rodflow bench crosscheck` (see crosscheck_compare.h for the verdict): the
// comparison table (Markdown and crosscheck.csv), each engine's slice profiles as CSV, the figure
// of each compared profile, report.md (scene, runs, analysis options, rule, result, notes), and
// the JSON and one-paragraph summaries printed on the terminal. Rendering only: every number
// arrives in a CrosscheckRun.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "rodflow/analysis/case_analysis.h"
#include "rodflow/bench/crosscheck_compare.h"
#include "rodflow/report/figure.h"
#include "rodflow/report/table.h"
#include "rodflow/scene/scene.h"

namespace rodflow::bench {

struct EngineSummary {
  std::string command;  // as the report shows it
  double wall_seconds = 0;
  std::size_t frames = 0;           // frames analysed (t <= the common end)
  std::size_t window_frames = 0;    // of those, in the averaging window
  double analysis_seconds = 0;
};

// Everything report.md says, gathered by run_crosscheck (crosscheck.h).
struct CrosscheckRun {
  std::string command_line, version, timestamp;  // provenance
  scene::Scene scene;                            // resolved
  EngineSummary minimal_dem, liggghts;
  bool sequential = false;  // engines one after the other (else side by side)
  bool reused = false;      // wall times read back from an earlier run (--reuse)
  std::size_t dump_files = 0;
  std::string import_summary;  // io::ImportSummary::one_line()
  std::vector<std::string> import_warnings, liggghts_notes;
  analysis::AnalysisOptions analysis;
  double window_end = 0;  // the common last frame time of the two trajectories
  std::vector<ComparisonRow> rows;
  std::vector<std::string> figures;  // figure names under figures/
  std::string figure_note;           // why figures were not rendered ("" when they were)
  std::string notes;                 // Markdown appended as the Notes section ("" for none)
  double total_seconds = 0;
};

report::Table comparison_table(const std::vector<ComparisonRow>& rows);
std::string comparison_csv(const std::vector<ComparisonRow>& rows);
std::string profiles_csv(const analysis::Profiles& p);

// One figure per compared profile: both engines' slices with error bars, offset by -/+0.05 d in z.
report::Figure profile_figure(const ProfileQuantity& q, const analysis::Profiles& minimal_dem,
                              const analysis::Profiles& liggghts, double window_start);

std::string crosscheck_markdown(const CrosscheckRun& run);

// What the terminal shows: the JSON document of --json, or the table and a summary line.
std::string crosscheck_json(const CrosscheckRun& run, const std::string& report_dir, const std::string& work_dir);
std::string crosscheck_summary(const CrosscheckRun& run, const std::string& report_dir, const std::string& kept_work_dir);

}  // namespace rodflow::bench
