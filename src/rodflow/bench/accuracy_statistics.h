// Study 2 of `rodflow bench accuracy`: statistics against run length. One or more CS
// trajectories (given, else the quick campaign's runs/quick/*.h5, else one downscaled CS case run
// here) analysed over growing averaging windows (window_study.h): S, theta_bar and k with their
// block-averaged errors against what the run cost, and the global b (fit/collapse_fit.h, paper
// Eq. 2) per window when there are >= 2 cases.
#pragma once
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "rodflow/bench/window_study.h"
#include "rodflow/fit/collapse_fit.h"
#include "rodflow/report/figure.h"
#include "rodflow/report/table.h"

namespace rodflow::bench {

inline const std::vector<double> kWindowFractions = {0.125, 0.25, 0.5, 1.0};  // of the steady part

// One study case per trajectory (its rows: one per window fraction).
using WindowCase = std::vector<WindowRow>;

// b per fraction (ok = false where it could not be fitted: fewer than 2 cases at that fraction).
std::vector<fit::CollapseFitSummary> collapse_per_fraction(const std::vector<WindowCase>& cases,
                                                           const std::vector<double>& fractions);

report::Table statistics_table(const std::vector<WindowCase>& cases, const std::vector<double>& fractions,
                               const std::vector<fit::CollapseFitSummary>& b);
// Standard errors against the run's wall seconds (when any case knows it, else its simulated time).
report::Figure statistics_figure(const std::vector<WindowCase>& cases);

struct StatisticsOptions {
  std::vector<std::string> trajectories;  // empty: the quick campaign's, else one run here
  bool quick = false;                     // the run here: 10 time units sheared instead of 40
  int threads = 0;                        // of the run here (0: its default)
};

// Runs the study and appends section 2 (text, statistics.csv, the figure) to the report in dir;
// work: where a case run here is written.
void statistics_study(const StatisticsOptions& o, const std::filesystem::path& work, const std::filesystem::path& dir,
                      std::ostream& md);

}  // namespace rodflow::bench
