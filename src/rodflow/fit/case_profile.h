// CaseProfile: the per-slice profiles of one case (one run), as the fits need them — a
// structure of arrays with fixed column names (those of the analysis file, docs/analysis-file.md) and a
// validate() that throws when the columns disagree.
//
// Columns (one value per slice; an empty optional column means "not given"):
//   z             slice centre [d]                                      required
//   gdot          |dv_x/dz| [sqrt(g/d)]                                 required, >= 0 or NaN
//   omega_paper   -omega_y sign(dv_x/dz), the paper's sign (§3)          required
//   S             the order parameter the analysis chose (s_definition)  required unless S_by given
//   gdot_err, omega_err, S_err                                          optional, >= 0
//   S_by[p], S_by_err[p]   S for each definition p (planar, director3d, qtensor)  optional
//   theta_bar     axial mean orientation [deg], paper sense              optional (Talbot relation)
//   kinematic_ok, orientation_ok   0/1 strain criteria of §5             optional (all 1)
//   S_drift_z, k_drift_z  z-score of second minus first half of the window  optional
//   steady_ok     0/1: 0 when |z| > 2 for S or k, or not tested (drift test) optional (all 1)
//   S_drift_z, k_drift_z   the drift test's z-scores (NaN: not tested)      optional
// One CaseProfile is one realisation (one run): `group` names the case it realises (several
// replicas share it) and `replica` is its 1-based number (0: not a replica).
// A slice with a NaN in a column a fit needs is skipped by that fit (empty slices are NaN).
//
// The model these feed is the paper's Eq. 2, omega_paper = -(alpha/2) gdot, alpha = 1 - S^b
// (Pol, Artoni, Richard, "Collective alignment controls rotation frustration in granular flows
// of elongated particles").
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "rodflow/fit/types.h"

namespace rodflow::fit {

struct CaseProfile {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

  std::string name;    // case name (file header, /parameters, or the file stem)
  std::string source;  // the file it was read from (used in every error message)
  double aspect_ratio = kUnknown;  // R = a/d; NaN when the file does not say
  std::string s_definition;        // which definition the column S is ("" when not stated)
  std::string group;               // the case this run realises ("" is read as the name)
  int replica = 0;                 // 1-based replica number; 0 when not a replica

  std::vector<double> z, gdot, gdot_err, omega_paper, omega_err, S, S_err, theta_bar;
  std::array<std::vector<double>, 3> S_by, S_by_err;  // indexed by OrderParameter
  std::vector<std::uint8_t> kinematic_ok, orientation_ok;
  std::vector<double> S_drift_z, k_drift_z;  // drift z-scores (NaN: not tested)
  std::vector<std::uint8_t> steady_ok;       // 1: the drift test passed; 0: flagged or not tested

  // Case-level values from /global (NaN when absent), copied into the fit output.
  double global_S = kUnknown, global_S_err = kUnknown, global_theta_bar = kUnknown;
  // /parameters attributes as text (provenance and the report's case table).
  std::map<std::string, std::string> parameters;

  std::size_t size() const { return z.size(); }
  // Throws DataError("<source>: ...") when a required column is missing, a column's length
  // differs from z's, an error is negative, or gdot is negative.
  void validate() const;

  bool kinematic(std::size_t i) const { return kinematic_ok.empty() || kinematic_ok[i] != 0; }
  bool oriented(std::size_t i) const { return orientation_ok.empty() || orientation_ok[i] != 0; }
  // The drift test ran on slice i (a finite z for S or k; docs/analysis-file.md).
  bool drift_tested(std::size_t i) const {
    return (!S_drift_z.empty() && std::isfinite(S_drift_z[i])) || (!k_drift_z.empty() && std::isfinite(k_drift_z[i]));
  }
  // False only for a slice the drift test flagged: an untested slice (window too short, gdot not
  // resolved) is not evidence of drift; the fit counts those apart (untested_slices).
  bool steady(std::size_t i) const { return steady_ok.empty() || steady_ok[i] != 0 || !drift_tested(i); }
  // The group, or the name when no group is recorded.
  const std::string& group_name() const { return group.empty() ? name : group; }

  // True when S for definition p is available: its own column, or the column S declared as p.
  bool has_definition(OrderParameter p) const;
  // The S column (and its error column, possibly empty) for definition p; S_<p> without an
  // S_<p>_err borrows S_err when S is declared as p. When the case has no
  // column for p and allow_unlabelled is true, an S column whose definition is not stated (and
  // no per-definition columns at all) is taken as p. Throws DataError when nothing fits.
  struct OrderColumns {
    const std::vector<double>* value = nullptr;
    const std::vector<double>* error = nullptr;  // may point to an empty vector
    bool assumed = false;                        // true when an unlabelled S was taken as p
  };
  OrderColumns order_columns(OrderParameter p, bool allow_unlabelled) const;
};

}  // namespace rodflow::fit
