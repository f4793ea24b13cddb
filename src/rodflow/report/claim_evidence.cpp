// How a claim's evidence is compared and written (see claim_evidence.h).
#include "rodflow/report/claim_evidence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rodflow/report/fit_result.h"

namespace rodflow::report::evidence {

namespace {

// The paper's base case (Table 1): the parameters the R series holds fixed.
constexpr double kBaseMuP = 0.3, kBaseMuW = 0.3, kBaseLy = 10.0, kBaseMTilde = 1.2;

}  // namespace

double err0(double e) { return std::isfinite(e) ? e : 0.0; }

bool same(double a, double b) { return std::isfinite(a) && std::isfinite(b) && std::abs(a - b) <= kSameParameter; }
// a - b in units of the combined error (0 when the errors are both 0 and the values equal).
double z_difference(const Measured& a, const Measured& b) {
  const double s = std::hypot(err0(a.error), err0(b.error));
  const double d = a.value - b.value;
  return s > 0 ? d / s : (d == 0 ? 0.0 : std::copysign(INFINITY, d));
}
bool greater(const Measured& a, const Measured& b) { return z_difference(a, b) > kSignificance; }
bool differ(const Measured& a, const Measured& b) { return std::abs(z_difference(a, b)) > kSignificance; }
bool known(const Measured& m) { return m.n > 0 && std::isfinite(m.value); }

std::string fmt(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}
std::string fmt(const Measured& m) {
  if (!known(m)) return "–";
  std::string s = std::isfinite(m.error) && m.error > 0 ? format_with_error(m.value, m.error) : format_value(m.value, 3);
  if (m.n == 1) s += " (1 run)";
  return s;
}
std::string fmt(const ExponentFit& f) {
  if (!f.ok)
    return "fit failed (" + std::to_string(f.drifting) + " slices left out by the drift test" +
           (f.why.empty() ? "" : "; " + f.why) + ")";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s (95%% CI %.2f–%.2f, %d runs)", format_with_error(f.b, f.b_err).c_str(), f.ci_lo,
                f.ci_hi, f.realisations);
  return buf;
}

// The drive velocity of the series: the V~ most CS cases share (the paper's base is 1; a reduced
// campaign may drive faster to reach the strain thresholds sooner). Ties: the smaller V~.
double series_drive(const std::vector<ClaimGroup>& groups) {
  std::vector<std::pair<double, int>> counts;
  for (const auto& g : groups) {
    if (g.kind != "cs" || !std::isfinite(g.v_tilde)) continue;
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return same(c.first, g.v_tilde); });
    if (it == counts.end()) counts.emplace_back(g.v_tilde, 1);
    else ++it->second;
  }
  double best = 1.0;
  int most = 0;
  for (const auto& [v, n] : counts)
    if (n > most || (n == most && v < best)) best = v, most = n;
  return best;
}

// A CS case at the base parameters (at the series' drive velocity) except the one left free.
bool base_except(const ClaimGroup& g, Free free, double drive) {
  if (g.kind != "cs" || !g.gravity) return false;
  return (free == Free::kMuP || same(g.mu_p, kBaseMuP)) && (free == Free::kMuW || same(g.mu_w, kBaseMuW)) &&
         (free == Free::kLy || same(g.ly, kBaseLy)) && (free == Free::kMTilde || same(g.m_tilde, kBaseMTilde)) &&
         same(g.v_tilde, drive);
}

// Groups passing `keep`, sorted by `key` (ties: first seen).
std::vector<const ClaimGroup*> series(const std::vector<ClaimGroup>& groups,
                                      const std::function<bool(const ClaimGroup&)>& keep,
                                      const std::function<double(const ClaimGroup&)>& key) {
  std::vector<const ClaimGroup*> s;
  for (const auto& g : groups)
    if (keep(g)) s.push_back(&g);
  std::stable_sort(s.begin(), s.end(), [&](const ClaimGroup* a, const ClaimGroup* b) { return key(*a) < key(*b); });
  return s;
}

ClaimValue value_of(const std::string& quantity, const ClaimGroup& g, const std::string& parameter, double parameter_value,
                    const Measured& m) {
  ClaimValue v;
  v.quantity = quantity;
  v.subject = g.group;
  v.parameter = parameter;
  v.parameter_value = parameter_value;
  v.value = known(m) ? m.value : kClaimUnknown;
  v.error = known(m) ? m.error : kClaimUnknown;
  v.realisations = m.n;
  return v;
}

ClaimValue value_of(const std::string& quantity, const std::string& subject, const ExponentFit& f) {
  ClaimValue v;
  v.quantity = quantity;
  v.subject = subject;
  v.realisations = f.realisations;
  if (!f.ok) return v;
  v.value = f.b, v.error = f.b_err, v.ci_lo = f.ci_lo, v.ci_hi = f.ci_hi;
  return v;
}

// "R 1.5: 0.560 ± 0.017; R 1.8: ..." and each number into *values (quantity: its name there).
std::string listing(const std::vector<const ClaimGroup*>& s, const std::string& key_name,
                    const std::function<double(const ClaimGroup&)>& key,
                    const std::function<const Measured&(const ClaimGroup&)>& value, const std::string& quantity,
                    std::vector<ClaimValue>* values) {
  std::string out;
  for (const ClaimGroup* g : s) {
    if (!out.empty()) out += "; ";
    out += key_name + " " + fmt(key(*g)) + ": " + fmt(value(*g));
    values->push_back(value_of(quantity, *g, key_name, key(*g), value(*g)));
  }
  return out;
}


// No step of the series decreases beyond kSignificance (for increasing = true), and the last
// value exceeds the first beyond it.
bool monotonic(const std::vector<const ClaimGroup*>& s, const std::function<const Measured&(const ClaimGroup&)>& v,
               bool increasing) {
  if (s.size() < 2) return false;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double z = z_difference(v(*s[i]), v(*s[i - 1]));
    if (increasing ? z < -kSignificance : z > kSignificance) return false;
  }
  return increasing ? greater(v(*s.back()), v(*s.front())) : greater(v(*s.front()), v(*s.back()));
}

ClaimResult untested(int n, std::string claim, std::string why, std::vector<ClaimValue> values) {
  return {n, std::move(claim), std::move(why), "", Verdict::kNotTested, std::move(values)};
}
Verdict verdict(bool pass) { return pass ? Verdict::kReproduced : Verdict::kNotReproduced; }

std::vector<const ClaimGroup*> with(std::vector<const ClaimGroup*> s,
                                    const std::function<const Measured&(const ClaimGroup&)>& v) {
  s.erase(std::remove_if(s.begin(), s.end(), [&](const ClaimGroup* g) { return !known(v(*g)); }), s.end());
  return s;
}

const Measured& S_of(const ClaimGroup& g) { return g.S; }
const Measured& phi_of(const ClaimGroup& g) { return g.phi; }
const Measured& theta_of(const ClaimGroup& g) { return g.theta_bar; }
const Measured& k_of(const ClaimGroup& g) { return g.k; }
double R_of(const ClaimGroup& g) { return g.R; }


// The base CS case at the same R as g.
const ClaimGroup* base_of(const std::vector<ClaimGroup>& groups, const ClaimGroup& g, double drive) {
  for (const auto& b : groups)
    if (base_except(b, Free::kNone, drive) && same(b.R, g.R)) return &b;
  return nullptr;
}

}  // namespace rodflow::report::evidence
