// Study 2 of `rodflow bench accuracy`: statistics against run length. One or more CS
// trajectories (given, else the quick campaign's runs/quick/*.h5, else downscaled CS cases run
// here) analysed over growing averaging windows (window_study.h): S, theta_bar and k with their
// block-averaged errors against what the run cost, and the global b (fit/collapse_fit.h, paper
// Eq. 2) per window when there are >= 2 cases.
//
// Realisations: trajectories named <case>.r<k> (campaign replicas), or the cases run here with
// replicas > 1 (independent seeds of the same scene: the scene key seed = 1 ... N, for each cell
// length in cell_lengths), form groups; per group and window the table of realisations shows the
// mean of S and k, their spread between realisations (sample standard deviation) beside the mean
// block-averaged error of one realisation, and the core-seconds one realisation that long costs,
// so a reader sees what an error bar of a given size costs and whether block errors understate
// the realisation spread.
#pragma once
#include <filesystem>
#include <limits>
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

// The realisation group of a case name: "<case>.r<k>" -> "<case>" (k digits), else the name.
std::string realisation_group(const std::string& case_name);

// The realisations of one scene: their window rows and the OpenMP threads each ran on (for
// core-seconds = wall seconds x threads; NaN when unknown).
struct RealisationGroup {
  std::string name;
  std::vector<WindowCase> replicas;
  double threads = std::numeric_limits<double>::quiet_NaN();
};

// Groups cases by realisation_group(case name), in order of first appearance.
std::vector<RealisationGroup> group_realisations(const std::vector<WindowCase>& cases, double threads);

struct SpreadRow {
  std::string group;
  double fraction = 0;
  std::size_t replicas = 0;  // realisations with this fraction
  std::size_t S_count = 0, k_count = 0;  // of which with a finite S, k
  double S_mean = 0, S_spread = 0, S_block_err = 0;  // spread: sd between realisations (NaN below 2)
  double k_mean = 0, k_spread = 0, k_block_err = 0;  // block_err: mean of the realisations' errors
  double core_seconds = 0;                           // mean per realisation (NaN when unknown)
};

// One row per group with >= 2 realisations and per fraction; non-finite values are left out of
// the means and spreads.
std::vector<SpreadRow> realisation_spread(const std::vector<RealisationGroup>& groups, const std::vector<double>& fractions);
report::Table spread_table(const std::vector<SpreadRow>& rows);

struct StatisticsOptions {
  std::vector<std::string> trajectories;  // empty: the quick campaign's, else runs here
  bool quick = false;                     // the runs here: 10 time units sheared instead of 40
  int threads = 0;                        // of the runs here (0: its default)
  int replicas = 1;                       // realisations (seeds 1..N) of each cell run here
  std::vector<double> cell_lengths = {21.0};  // Lx of the cells run here (clumps scaled with Lx)
  bool IsValid(std::string* why) const;   // the message names the field
};

// Runs the study and appends section 2 (text, statistics.csv, the figure) to the report in dir;
// work: where a case run here is written.
void statistics_study(const StatisticsOptions& o, const std::filesystem::path& work, const std::filesystem::path& dir,
                      std::ostream& md);

}  // namespace rodflow::bench
