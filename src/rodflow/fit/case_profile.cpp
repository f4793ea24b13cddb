// CaseProfile validation and order-parameter column selection (case_profile.h).
#include "rodflow/fit/case_profile.h"

#include <cmath>

#include "rodflow/common/error.h"

namespace rodflow::fit {
namespace {

void check_length(const CaseProfile& c, const std::vector<double>& col, const std::string& name, bool required) {
  if (col.empty()) {
    if (required) throw DataError(c.source + ": missing column '" + name + "'");
    return;
  }
  if (col.size() != c.z.size())
    throw DataError(c.source + ": column '" + name + "' has " + std::to_string(col.size()) + " values, z has " +
                    std::to_string(c.z.size()));
}

void check_errors(const CaseProfile& c, const std::vector<double>& col, const std::string& name) {
  check_length(c, col, name, false);
  for (std::size_t i = 0; i < col.size(); ++i)
    if (col[i] < 0)  // NaN passes: an unknown error for that slice
      throw DataError(c.source + ": column '" + name + "' is negative (" + std::to_string(col[i]) + ") in slice " +
                      std::to_string(i));
}

void check_flags(const CaseProfile& c, const std::vector<std::uint8_t>& col, const std::string& name) {
  if (!col.empty() && col.size() != c.z.size())
    throw DataError(c.source + ": column '" + name + "' has " + std::to_string(col.size()) + " values, z has " +
                    std::to_string(c.z.size()));
}

}  // namespace

void CaseProfile::validate() const {
  if (z.empty()) throw DataError(source + ": no slices (column 'z' is empty or missing)");
  check_length(*this, gdot, "gdot", true);
  check_length(*this, omega_paper, "omega_paper", true);
  bool any_by = false;
  for (OrderParameter p : kAllOrderParameters) any_by = any_by || !S_by[static_cast<int>(p)].empty();
  check_length(*this, S, "S", !any_by);
  check_errors(*this, gdot_err, "gdot_err");
  check_errors(*this, omega_err, "omega_err");
  check_errors(*this, S_err, "S_err");
  for (OrderParameter p : kAllOrderParameters) {
    const int k = static_cast<int>(p);
    check_length(*this, S_by[k], std::string("S_") + to_string(p), false);
    check_errors(*this, S_by_err[k], std::string("S_") + to_string(p) + "_err");
  }
  check_length(*this, theta_bar, "theta_bar", false);
  check_flags(*this, kinematic_ok, "kinematic_ok");
  check_flags(*this, orientation_ok, "orientation_ok");
  check_flags(*this, steady_ok, "steady_ok");
  check_length(*this, S_drift_z, "S_drift_z", false);
  check_length(*this, k_drift_z, "k_drift_z", false);
  if (replica < 0) throw DataError(source + ": replica " + std::to_string(replica) + " is negative");
  for (std::size_t i = 0; i < gdot.size(); ++i)
    if (gdot[i] < 0)
      throw DataError(source + ": gdot is negative (" + std::to_string(gdot[i]) + ") in slice " + std::to_string(i) +
                      "; it must be |dv_x/dz|");
  if (!s_definition.empty()) {
    OrderParameter p;
    if (!from_string(s_definition, &p))
      throw DataError(source + ": unknown order parameter definition '" + s_definition +
                      "' (planar, director3d or qtensor)");
  }
  if (!std::isnan(aspect_ratio) && !(aspect_ratio >= 1.0))
    throw DataError(source + ": aspect ratio " + std::to_string(aspect_ratio) + " is below 1");
}

bool CaseProfile::has_definition(OrderParameter p) const {
  return !S_by[static_cast<int>(p)].empty() || (!S.empty() && s_definition == to_string(p));
}

CaseProfile::OrderColumns CaseProfile::order_columns(OrderParameter p, bool allow_unlabelled) const {
  const int k = static_cast<int>(p);
  if (!S_by[k].empty()) {
    // S_<p> without S_<p>_err: the error of S serves when S is declared to be p.
    const bool borrow = S_by_err[k].empty() && !S_err.empty() && s_definition == to_string(p);
    return {&S_by[k], borrow ? &S_err : &S_by_err[k], false};
  }
  if (!S.empty() && s_definition == to_string(p)) return {&S, &S_err, false};
  bool any_by = false;
  for (const auto& col : S_by) any_by = any_by || !col.empty();
  if (allow_unlabelled && !S.empty() && s_definition.empty() && !any_by) return {&S, &S_err, true};
  throw DataError(source + ": no order parameter column for the '" + to_string(p) + "' definition (S_" +
                  to_string(p) + ")");
}

}  // namespace rodflow::fit
