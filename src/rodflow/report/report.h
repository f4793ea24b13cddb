// `rodflow report` (issue 5 item 4; docs/report.md): from a fit result (`rodflow fit`,
// fit_result.h) and the case analysis files it was fitted on (analysis_file.h), writes
//   <output>/report.md     the main page: b of this run beside the paper's (the main fit and
//                          each flow's refit), the fit line exactly as `rodflow fit` printed it,
//                          the same b with statistical and systematic parts combined beside the
//                          paper's values (fit_result.h), the spheres' k, the functional forms, b
//                          for each S definition (paper Eq. 2), b for each shear-rate derivative
//                          method when fits for them are given (systematic beside statistical),
//                          the Jeffery/Talbot comparison numbers, the case table, the
//                          realisation spread table, the figures
//                          (paper Figs. 2-5, paper_figures.h), notes, and provenance (rodflow
//                          version, every input file with its sha256, options, command line, date)
//   <output>/tables.tex    the tables as LaTeX (booktabs)
//   <output>/*.csv         every table as numbers (data_table.h: value and error in separate
//                          columns, empty cells for missing values), each with its units sidecar
//                          NAME.units.csv: cases (one row per realisation), case_spread (the
//                          spread between a case's realisations, case_spread.h), b_vs_paper,
//                          b_by_definition, b_by_derivative (when given), functional_forms (when
//                          compared), relations, claims and claim_values (claims.h), steadiness
//                          (steadiness.h), inputs
//   <output>/figures/      <name>.gp, and .png, .svg and .pdf when gnuplot is installed
// Every number is computed from the input files at this run. The directory is written as a whole:
// into a temporary sibling, renamed over <output> only when everything succeeded (an existing
// report is replaced then, and left untouched on failure).
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rodflow/analysis/analysis_options.h"

namespace rodflow::report {

struct ReportOptions {
  std::filesystem::path fit;                                               // fit.json
  std::vector<std::pair<analysis::DerivativeMethod, std::filesystem::path>> derivative_fits;  // {method, fit.json}
  std::vector<std::filesystem::path> cases;                                // analysis files
  std::filesystem::path output;                                            // reports/<name>/
  std::string title;            // "" : "rodflow report: <name>"
  std::string command_line;     // for provenance

  bool IsValid(std::string* why) const;
};

struct ReportSummary {
  std::filesystem::path output;
  std::string fit_line;
  int n_cases = 0;
  int figures = 0;           // figures written (scripts)
  int figures_rendered = 0;  // of which rendered to PNG and SVG
  std::vector<std::string> notices;
  std::vector<std::string> files;  // relative to output

  // "report of 2 cases, 8 figures (8 rendered) -> reports/x"
  std::string BriefReport() const;
};

// Throws UsageError when !options.IsValid(), DataError naming the file for bad input.
ReportSummary write_report(const ReportOptions& options);

}  // namespace rodflow::report
