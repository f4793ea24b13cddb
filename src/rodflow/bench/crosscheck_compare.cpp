// The 2 sigma verdict of the cross-check (see crosscheck_compare.h).
#include "rodflow/bench/crosscheck_compare.h"

#include <algorithm>
#include <cmath>

namespace rodflow::bench {

double ComparisonRow::sigma() const { return std::sqrt(a_err * a_err + b_err * b_err); }

double ComparisonRow::score() const { return std::abs(difference()) / sigma(); }

bool ComparisonRow::comparable() const {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(sigma()) && sigma() > 0;
}

bool ComparisonRow::agree() const { return comparable() && std::abs(difference()) <= kAgreementSigmas * sigma(); }

std::string ComparisonRow::verdict() const { return comparable() ? (agree() ? "agree" : "DISAGREE") : "n/a"; }

const std::vector<ProfileQuantity>& compared_profiles() {
  using P = analysis::Profiles;
  static const std::vector<ProfileQuantity> q = {
      {"v", "v_x (sqrt(g d))", &P::v, &P::v_err},
      {"omega", "omega_paper (sqrt(g/d))", &P::omega_paper, &P::omega_err},
      {"gdot", "gdot (sqrt(g/d))", &P::gdot, &P::gdot_err},
      {"S", "S", &P::S, &P::S_err},
      {"theta_bar", "theta_bar (deg)", &P::theta_bar, &P::theta_bar_err},
  };
  return q;
}

std::vector<ComparisonRow> compare_analyses(const analysis::CaseResult& a, const analysis::CaseResult& b) {
  std::vector<ComparisonRow> rows;
  const std::size_t n = std::min(a.profiles.z.size(), b.profiles.z.size());
  for (const ProfileQuantity& q : compared_profiles())
    for (std::size_t k = 0; k < n; ++k) {
      if (a.profiles.n[k] <= 0 || b.profiles.n[k] <= 0) continue;
      const ComparisonRow r{q.name, a.profiles.z[k], (a.profiles.*q.value)[k], (a.profiles.*q.error)[k],
                            (b.profiles.*q.value)[k], (b.profiles.*q.error)[k]};
      if (std::isfinite(r.a) || std::isfinite(r.b)) rows.push_back(r);
    }
  const auto& ga = a.global;
  const auto& gb = b.global;
  const double global = std::numeric_limits<double>::quiet_NaN();
  rows.push_back({"S (global)", global, ga.S, ga.S_err, gb.S, gb.S_err});
  rows.push_back({"theta_bar (global)", global, ga.theta_bar, ga.theta_bar_err, gb.theta_bar, gb.theta_bar_err});
  rows.push_back({"k (global)", global, ga.k, ga.k_err, gb.k, gb.k_err});
  return rows;
}

Tally tally(const std::vector<ComparisonRow>& rows) {
  Tally t;
  for (const ComparisonRow& r : rows) {
    t.comparable += r.comparable();
    t.agree += r.agree();
  }
  return t;
}

}  // namespace rodflow::bench
