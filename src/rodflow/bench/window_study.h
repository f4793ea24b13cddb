// Statistics against run length for `rodflow bench accuracy` (issue 6, item 1): one trajectory
// analysed (analysis/case_analysis.h, paper Sec. II-III) over averaging windows that start at
// the steady start (the analysis's automatic window start) and end after a growing fraction of
// the steady part, so that each row says what a run stopped at the window's end would give:
// S, theta_bar, k with their block-averaged errors, the frames used, the simulated time the run
// needs (window end - first frame) and the wall time that took (from the run's wall seconds per
// simulated time unit). Global b (fit/collapse_fit.h, paper Eq. 2) per window when >= 2 cases.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "rodflow/analysis/case_analysis.h"
#include "rodflow/fit/case_profile.h"
#include "rodflow/fit/collapse_fit.h"

namespace rodflow::bench {

struct WindowRow {
  std::string case_name;
  double fraction = 0;  // of the steady part
  double window_start = 0, window_end = 0;
  std::size_t frames = 0;
  double run_time_needed = 0;  // window_end - first frame time
  double wall_seconds = 0;     // of a run that long (NaN when the run's wall rate is unknown)
  double analysis_seconds = 0;
  analysis::GlobalResult global;
  analysis::CaseResult result;  // whole result (for the profiles handed to the b fit)
};

// wall_per_unit: wall seconds per simulated time unit of the run that wrote the trajectory
// (NaN: unknown). base: analysis options (window_start is set per row).
std::vector<WindowRow> window_study(const std::filesystem::path& trajectory, const std::vector<double>& fractions,
                                    const analysis::AnalysisOptions& base, double wall_per_unit);

// The per-slice columns the fits read, from an in-memory analysis (as read_analysis_h5 would
// give from its file).
fit::CaseProfile case_profile(const analysis::CaseResult& r, const std::string& name);

// Bulk solid fraction: mean phi over the kinematic_ok slices (NaN when none).
double bulk_solid_fraction(const analysis::CaseResult& r, double* error);

}  // namespace rodflow::bench
