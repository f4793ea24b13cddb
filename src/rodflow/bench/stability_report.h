// `rodflow bench stability`: the rows of the stiff and extreme matrix (stability.h) whose name
// matches a pattern, each run with its verdicts, as the Markdown table of the README's
// "Stability matrix" with the bounds and the provenance line under it.
#pragma once
#include <string>
#include <vector>

#include "rodflow/bench/stability.h"
#include "rodflow/report/table.h"

namespace rodflow::bench {

struct StabilityReportOptions {
  std::string rows = ".*";  // ECMAScript regex: the rows whose name it matches
  bool small = false;       // the ctest cells (MatrixSize::kTest) instead of the bench cells
  bool IsValid(std::string* why) const;  // the message names the field
};

// The header of the table and the cells of one row ("–" where a refused scene has no value).
report::Table stability_table();
std::vector<std::string> stability_cells(const StabilityResult& r);

// The table and the lines below it; threads: OpenMP threads of the runs, for the provenance line.
std::string stability_markdown(const report::Table& t, bool small, const std::string& version,
                               const std::string& timestamp, int threads, double seconds);

struct StabilityReport {
  std::string markdown;
  int failed = 0;  // rows that failed
};

StabilityReport run_stability(const StabilityReportOptions& o);

}  // namespace rodflow::bench
