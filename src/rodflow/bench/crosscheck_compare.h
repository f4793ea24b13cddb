// The verdict of `rodflow bench crosscheck`: two analyses of the same scene (minimal_dem and
// LIGGGHTS, analysis/case_analysis.h with the same options) compared quantity by quantity —
// the slice profiles v_x(z), omega_paper(z), gdot(z), S(z), theta_bar(z) slice by slice, then the
// global S, theta_bar and k. Each comparison agrees when |a - b| <= 2 sigma_c with the combined
// error sigma_c = sqrt(err_a^2 + err_b^2) (block-averaged standard errors in time).
#pragma once
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "rodflow/analysis/case_analysis.h"

namespace rodflow::bench {

inline constexpr double kAgreementSigmas = 2.0;  // agree when |difference| <= 2 sigma_c

struct ComparisonRow {
  std::string quantity;
  double z = std::numeric_limits<double>::quiet_NaN();  // slice centre (d); NaN: a global quantity
  double a = std::numeric_limits<double>::quiet_NaN(), a_err = std::numeric_limits<double>::quiet_NaN();
  double b = std::numeric_limits<double>::quiet_NaN(), b_err = std::numeric_limits<double>::quiet_NaN();
  double difference() const { return a - b; }
  double sigma() const;  // sqrt(a_err^2 + b_err^2)
  double score() const;  // |difference| / sigma
  // Both values finite and a finite, positive sigma_c.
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

// Rows for every compared profile at the slices present in both (slice k is the same layer:
// same thickness and reference) where both have bodies and either value is finite, then the
// global S, theta_bar and k.
std::vector<ComparisonRow> compare_analyses(const analysis::CaseResult& a, const analysis::CaseResult& b);

struct Tally {
  std::size_t agree = 0, comparable = 0;
};
Tally tally(const std::vector<ComparisonRow>& rows);

}  // namespace rodflow::bench
