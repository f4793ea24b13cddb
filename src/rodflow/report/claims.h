// The paper's claims, one by one (docs/report.md "Claims"): for each claim of Pol, Artoni and
// Richard, "Collective alignment controls rotation frustration in granular flows of elongated
// particles", the numbers this campaign measured and a verdict computed from them by a stated
// rule: reproduced, not reproduced, or not tested (and why: which cases are missing).
//
//   1  one b collapses CS, SS and SSH, b ~ 2.6                          (Sec. III, Fig. 4; Sec. V)
//   2  b ~ 2.9 in SS without gravity                                   (Sec. V)
//   3  spheres rotate at -gdot/2 for every mu_p                         (Sec. IV)
//   4  S rises with R and saturates                                     (Sec. III, Fig. 3a inset)
//   5  phi is non-monotonic in R with a maximum near R = 1.5            (Sec. III, Fig. 3a inset)
//   6  lower mu_p gives higher S, higher phi and slower rotation         (Sec. IV)
//   7  mu_w, L_y and M~ change the profiles but not pdf(theta)          (Sec. V, App. B)
//   8  L_y = 5 d shows finite-size effects                              (Sec. V)
//   9  the mean orientation tilts against the flow direction and the tilt shrinks as R grows (Sec. III)
//  10  Jeffery's and Talbot et al.'s relations do not collapse the data while Eq. 2 does (Sec. III)
//  11  inhibition of rotation (1 - 2k, k = -omega/gdot) grows with R > 1 (Sec. III)
//
// The unit of evidence is a case (a group of replicas, claim_groups()): its value is the mean
// over its realisations and its error the standard error of that mean from the spread between
// realisations (never below the block-averaged error / sqrt(n)); a single realisation carries
// its block-averaged error only, and the claims table says so. Two values differ when
// |a - b| > kSignificance * sqrt(err_a^2 + err_b^2).
//
// Series: the R series is the CS cases at the paper's base parameters (mu_p = mu_w = 0.3,
// L_y = 10 d, M~ = 1.2, gravity) and the drive velocity V~ most CS cases share (the paper's 1; a
// reduced campaign may drive faster to reach the strain thresholds sooner); the mu_p series is CS at R = 2 with the other base
// parameters; claims 7 and 8 compare a CS case that differs from the base in one parameter with
// the base case of the same R.
#pragma once
#include <limits>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "rodflow/report/data_table.h"

namespace rodflow::report {

enum class Verdict { kReproduced, kNotReproduced, kNotTested };
std::string to_string(Verdict v);  // "reproduced" | "not reproduced" | "not tested"

inline constexpr double kClaimUnknown = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kSignificance = 2.0;           // sigma: the threshold of "differ"
inline constexpr double kSphereSlopeTolerance = 0.025;  // |k - 1/2| allowed beside 2 sigma: 5% of 1/2
inline constexpr double kSaturationRatio = 0.5;         // last dS/dR below half the first: saturating
inline constexpr double kCollapseChi2Ratio = 2.0;       // a relation "does not collapse" at 2x Eq. 2's chi2/dof

// One realisation (a run) as the claims see it. NaN: not known.
struct ClaimRealisation {
  std::string name, group, kind;  // kind: cs | ss | ssh | custom | "" (dump without scene)
  bool gravity = true;
  double R = kClaimUnknown, mu_p = kClaimUnknown, mu_w = kClaimUnknown, ly = kClaimUnknown, m_tilde = kClaimUnknown, v_tilde = kClaimUnknown;
  double S = kClaimUnknown, S_err = kClaimUnknown, phi = kClaimUnknown, phi_err = kClaimUnknown, theta_bar = kClaimUnknown, theta_bar_err = kClaimUnknown, k = kClaimUnknown, k_err = kClaimUnknown;
};

struct Measured {
  double value = kClaimUnknown, error = kClaimUnknown;  // error: standard error of the mean over realisations (see above)
  int n = 0;            // realisations with a finite value
};

struct ClaimGroup {
  std::string group, kind;
  bool gravity = true;
  double R = kClaimUnknown, mu_p = kClaimUnknown, mu_w = kClaimUnknown, ly = kClaimUnknown, m_tilde = kClaimUnknown, v_tilde = kClaimUnknown;  // of the first realisation
  int realisations = 0;
  Measured S, phi, theta_bar, k;
};

// Groups realisations by `group` (in first-seen order) and averages them.
std::vector<ClaimGroup> claim_groups(std::span<const ClaimRealisation> realisations);

// A collapse fit of b on a subset of the realisations (or on all of them).
struct ExponentFit {
  bool ok = false;
  double b = kClaimUnknown, b_err = kClaimUnknown, ci_lo = kClaimUnknown, ci_hi = kClaimUnknown;
  int realisations = 0;
  int drifting = 0;  // slices left out by the drift test alone
  std::string why;   // why the fit failed ("" when ok)
};

struct RelationChi2 {
  std::string name;  // eq2 | jeffery | talbot | spheres
  bool available = false;
  double chi2_dof = kClaimUnknown, case_spread = kClaimUnknown;
};

struct ClaimInputs {
  std::vector<ClaimRealisation> realisations;
  ExponentFit all;                              // the main fit
  std::map<std::string, ExponentFit> by_flow;   // "cs", "ss", "ssh", "ss_no_gravity"
  std::vector<RelationChi2> relations;
};

// One number behind a claim's `measured` text, for claim_values.csv: the quantity (S, phi,
// theta_bar, k, b, chi2/dof, ...), the case or flow it belongs to, the parameter the series runs
// over (R, mu_p, ...; "" for none) with its value, the value with its error, the realisations
// behind it and, for an exponent b, its 95% interval.
struct ClaimValue {
  std::string quantity, subject, parameter;
  double parameter_value = kClaimUnknown;
  double value = kClaimUnknown, error = kClaimUnknown;
  int realisations = 0;
  double ci_lo = kClaimUnknown, ci_hi = kClaimUnknown;
};

struct ClaimResult {
  int number = 0;
  std::string claim;     // the paper's claim in words
  std::string measured;  // the numbers, in words
  std::string rule;      // how the verdict follows from them
  Verdict verdict = Verdict::kNotTested;
  std::vector<ClaimValue> values;  // the numbers of `measured`, one by one
};

std::vector<ClaimResult> evaluate_claims(const ClaimInputs& inputs);
// claims.csv and the report's table: one row per claim (its numbers in words);
// claim_values.csv: one row per number (ClaimValue), value and error in separate columns.
DataTable claims_table(const std::vector<ClaimResult>& results);
DataTable claim_values_table(const std::vector<ClaimResult>& results);

}  // namespace rodflow::report
