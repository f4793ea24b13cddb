// The verdict of `rodflow bench crosscheck`: N independent realisations (insertion seeds) per
// engine of the same scene (minimal_dem and LIGGGHTS, analysis/case_analysis.h with the same
// options) compared quantity by quantity — the slice profiles v_x(z), omega_paper(z), gdot(z),
// S(z), theta_bar(z) slice by slice, then the global S, theta_bar and k.
//
// Per quantity and engine: the mean over realisations, the between-realisation standard
// deviation s (n - 1 in the denominator), the standard error of that mean s / sqrt(n), and the
// mean of the realisations' block-averaged errors in time (analysis/block_average.h). A block
// error measures the time noise of one run only; s also holds what differs between insertions
// (the packing's memory), so s / (mean block error) shows how far a single run's error bar
// understates the spread.
//
// Rule: agree when |mean_a - mean_b| <= 2 sigma_c, sigma_c = sqrt(sem_a^2 + sem_b^2), the
// standard errors of the two means over realisations (each realisation's value already carries
// its own time noise, so the block errors are not added again). With one realisation per engine
// there is no spread to measure: sigma_c falls back to the block errors of the single runs (the
// single-run rule), and the row says so (RuleBasis).
#pragma once
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "rodflow/analysis/case_analysis.h"

namespace rodflow::bench {

inline constexpr double kAgreementSigmas = 2.0;  // agree when |difference| <= 2 sigma_c

// One quantity from one engine: a value and its block error per realisation (NaN where the
// realisation has none, e.g. an empty slice). Statistics use the realisations with a finite value.
struct RealisationEstimate {
  std::vector<double> values, block_errors;
  std::size_t count() const;          // realisations with a finite value
  double mean() const;                // NaN with none
  double spread() const;              // sample standard deviation between realisations; NaN for count < 2
  double standard_error() const;      // spread / sqrt(count)
  double mean_block_error() const;    // mean of the finite block errors of those realisations
  double spread_ratio() const;        // spread / mean_block_error
  // The error of mean() the rule uses: standard_error() with two or more realisations, the
  // block error with one (the single-run rule), NaN with none.
  double error() const;
};

// What sigma_c of a row is made of.
enum class RuleBasis {
  kRealisations,  // both engines: standard error of the mean over >= 2 realisations
  kBlockErrors,   // both engines: one realisation, its block error (the single-run rule)
  kMixed,         // one engine has a single finite realisation (its block error), the other several
};
std::string to_string(RuleBasis b);  // "realisations" | "block errors" | "mixed"
bool from_string(const std::string& text, RuleBasis* b);

struct ComparisonRow {
  std::string quantity;
  double z = std::numeric_limits<double>::quiet_NaN();  // slice centre (d); NaN: a global quantity
  RealisationEstimate a, b;                             // minimal_dem, LIGGGHTS
  double difference() const { return a.mean() - b.mean(); }
  double sigma() const;  // sqrt(a.error()^2 + b.error()^2)
  double score() const;  // |difference| / sigma
  RuleBasis basis() const;
  // Both means finite and a finite, positive sigma_c.
  bool comparable() const;
  bool agree() const;
  // "agree", "DISAGREE" or "n/a" (not comparable).
  std::string verdict() const;
};

// A profile compared slice by slice: its name (crosscheck.csv, figure names), axis label, and
// the value and error columns of analysis::Profiles.
struct ProfileQuantity {
  std::string name, label;
  std::vector<double> analysis::Profiles::*value;
  std::vector<double> analysis::Profiles::*error;
};
const std::vector<ProfileQuantity>& compared_profiles();

// Rows for every compared profile at every slice (slice k is the same layer in every
// realisation: same thickness and reference) that has bodies in at least one realisation of each
// engine and a finite value somewhere, then the global S, theta_bar and k. A realisation without
// bodies in a slice (or without the slice) contributes NaN there.
std::vector<ComparisonRow> compare_realisations(std::span<const analysis::CaseResult> a,
                                                std::span<const analysis::CaseResult> b);

struct Tally {
  std::size_t agree = 0, comparable = 0;
  std::size_t by_realisations = 0;  // comparable rows judged on the realisation spread
};
Tally tally(const std::vector<ComparisonRow>& rows);

}  // namespace rodflow::bench
