// The paper's claims one by one (see claims.h); their evidence is compared and written by
// claim_evidence.h.
#include "rodflow/report/claims.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "rodflow/report/claim_evidence.h"
#include "rodflow/report/fit_result.h"

namespace rodflow::report {
namespace {

using namespace evidence;

constexpr double kPhiMaximumLo = 1.2, kPhiMaximumHi = 1.8;  // "a maximum around R = 1.5"
constexpr double kNarrowLy = 5.0;           // the paper's "very narrow cell"
constexpr double kMuPSeriesR = 2.0;         // the mu_p series runs at R = 2

ClaimResult claim1(const ClaimInputs& in) {
  const std::string claim = "One b collapses CS, SS and SSH, b ≈ 2.6";
  if (!in.all.ok) return untested(1, claim, "the collapse fit failed");
  std::vector<std::pair<std::string, const ExponentFit*>> flows;
  for (const std::string f : {"cs", "ss", "ssh"})
    if (auto it = in.by_flow.find(f); it != in.by_flow.end() && it->second.ok) flows.emplace_back(f, &it->second);
  std::string measured = "all: b = " + fmt(in.all);
  std::vector<ClaimValue> values{value_of("b", "all", in.all)};
  for (const auto& [name, f] : flows) {
    measured += "; " + name + ": b = " + fmt(*f);
    values.push_back(value_of("b", name, *f));
  }
  const bool paper_inside = in.all.ci_lo <= kPaperB && kPaperB <= in.all.ci_hi;
  bool consistent = true;
  for (std::size_t i = 0; i < flows.size(); ++i)
    for (std::size_t j = i + 1; j < flows.size(); ++j) {
      const Measured a{flows[i].second->b, flows[i].second->b_err, 1}, b{flows[j].second->b, flows[j].second->b_err, 1};
      if (differ(a, b)) consistent = false;
    }
  const std::string rule = "2.6 inside the 95% interval of all; the flows' b agree pairwise within " +
                           fmt(kSignificance) + " sigma";
  if (!paper_inside || !consistent) return {1, claim, measured, rule, Verdict::kNotReproduced, values};
  if (flows.size() < 2)
    return {1, claim, measured + " (only " + (flows.empty() ? std::string("one flow") : flows[0].first) +
                          " fitted: one b across flows untested)",
            rule, Verdict::kNotTested, values};
  return {1, claim, measured, rule, Verdict::kReproduced, values};
}

ClaimResult claim2(const ClaimInputs& in) {
  const std::string claim = "b ≈ 2.9 in SS without gravity";
  const auto it = in.by_flow.find("ss_no_gravity");
  if (it == in.by_flow.end()) return untested(2, claim, "no SS case without gravity in the fit");
  const ExponentFit& f = it->second;
  std::string measured = "SS, g = 0: b = " + fmt(f);
  std::vector<ClaimValue> values{value_of("b", "ss_no_gravity", f)};
  if (auto ss = in.by_flow.find("ss"); ss != in.by_flow.end() && ss->second.ok) {
    measured += "; SS with gravity: b = " + fmt(ss->second);
    values.push_back(value_of("b", "ss", ss->second));
  }
  if (!f.ok) return untested(2, claim, measured, values);
  return {2, claim, measured, "2.9 inside the 95% interval",
          verdict(f.ci_lo <= kPaperBNoGravity && kPaperBNoGravity <= f.ci_hi), values};
}

ClaimResult claim3(const std::vector<ClaimGroup>& groups) {
  const std::string claim = "Spheres rotate at -gdot/2 (k = 1/2) for every mu_p";
  auto spheres = with(series(groups, [](const ClaimGroup& g) { return same(g.R, 1.0); },
                             [](const ClaimGroup& g) { return g.mu_p; }),
                      k_of);
  if (spheres.empty()) return untested(3, claim, "no sphere case");
  bool pass = true;
  std::vector<double> mus;
  for (const ClaimGroup* g : spheres) {
    const double d = std::abs(g->k.value - 0.5);
    if (d > std::max(kSignificance * err0(g->k.error), kSphereSlopeTolerance)) pass = false;
    if (std::none_of(mus.begin(), mus.end(), [&](double m) { return same(m, g->mu_p); })) mus.push_back(g->mu_p);
  }
  std::vector<ClaimValue> values;
  const std::string measured = listing(spheres, "mu_p", [](const ClaimGroup& g) { return g.mu_p; }, k_of, "k", &values);
  const std::string rule = "every |k - 1/2| <= max(" + fmt(kSignificance) + " sigma, " + fmt(kSphereSlopeTolerance) +
                           "); at least two mu_p values";
  if (!pass) return {3, claim, measured, rule, Verdict::kNotReproduced, values};
  if (mus.size() < 2) return {3, claim, measured + " (one mu_p only)", rule, Verdict::kNotTested, values};
  return {3, claim, measured, rule, Verdict::kReproduced, values};
}

auto r_series(const std::vector<ClaimGroup>& groups, bool with_spheres, double drive) {
  return series(groups, [&](const ClaimGroup& g) { return base_except(g, Free::kR, drive) && (with_spheres || g.R > 1.0 + kSameParameter); },
                R_of);
}

ClaimResult claim4(const std::vector<ClaimGroup>& groups, double drive) {
  const std::string claim = "S rises with R and saturates";
  const auto s = with(r_series(groups, false, drive), S_of);
  std::vector<ClaimValue> values;
  const std::string measured = listing(s, "R", R_of, S_of, "S", &values);
  if (s.size() < 3) return untested(4, claim, "needs three base-case R > 1, has " + std::to_string(s.size()) +
                                                  (measured.empty() ? "" : ": " + measured), values);
  const bool rises = monotonic(s, S_of, true);
  const double first = (s[1]->S.value - s[0]->S.value) / (s[1]->R - s[0]->R);
  const double last = (s.back()->S.value - s[s.size() - 2]->S.value) / (s.back()->R - s[s.size() - 2]->R);
  const bool saturates = first > 0 && last < kSaturationRatio * first;
  ClaimValue slope;
  slope.subject = "R series";
  slope.quantity = "dS/dR first";
  slope.value = first;
  values.push_back(slope);
  slope.quantity = "dS/dR last";
  slope.value = last;
  values.push_back(slope);
  return {4, claim,
          measured + "; dS/dR first " + fmt(first, 2) + ", last " + fmt(last, 2),
          "S increases (no step down beyond " + fmt(kSignificance) + " sigma, last above first) and the last dS/dR < " +
              fmt(kSaturationRatio) + " x the first",
          verdict(rises && saturates), values};
}

ClaimResult claim5(const std::vector<ClaimGroup>& groups, double drive) {
  const std::string claim = "phi is non-monotonic in R with a maximum near R = 1.5";
  const auto s = with(r_series(groups, true, drive), phi_of);
  std::vector<ClaimValue> values;
  const std::string measured = listing(s, "R", R_of, phi_of, "phi", &values);
  if (s.size() < 3 || s.front()->R >= kPhiMaximumLo || s.back()->R <= kPhiMaximumHi)
    return untested(5, claim, "needs base-case R below " + fmt(kPhiMaximumLo) + " and above " + fmt(kPhiMaximumHi) +
                                  " and one between" + (measured.empty() ? "" : ": " + measured), values);
  const auto top = std::max_element(s.begin(), s.end(), [](const ClaimGroup* a, const ClaimGroup* b) {
    return a->phi.value < b->phi.value;
  });
  const bool near = (*top)->R >= kPhiMaximumLo && (*top)->R <= kPhiMaximumHi;
  const bool peak = greater((*top)->phi, s.front()->phi) && greater((*top)->phi, s.back()->phi);
  ClaimValue top_R;
  top_R.quantity = "R of the largest phi";
  top_R.subject = "R series";
  top_R.value = (*top)->R;
  values.push_back(top_R);
  return {5, claim, measured + "; maximum at R = " + fmt((*top)->R),
          "the largest phi at " + fmt(kPhiMaximumLo) + " <= R <= " + fmt(kPhiMaximumHi) + ", above both ends by " +
              fmt(kSignificance) + " sigma",
          verdict(near && peak), values};
}

ClaimResult claim6(const std::vector<ClaimGroup>& groups, double drive) {
  const std::string claim = "Lower mu_p gives higher S, higher phi and slower rotation";
  const auto s = series(groups, [&](const ClaimGroup& g) { return base_except(g, Free::kMuP, drive) && same(g.R, kMuPSeriesR); },
                        [](const ClaimGroup& g) { return g.mu_p; });
  auto mu = [](const ClaimGroup& g) { return g.mu_p; };
  if (s.size() < 2) return untested(6, claim, "needs CS R = 2 at two or more mu_p, has " + std::to_string(s.size()));
  std::vector<ClaimValue> values;
  const std::string measured = "S: " + listing(s, "mu_p", mu, S_of, "S", &values) +
                               " | phi: " + listing(s, "mu_p", mu, phi_of, "phi", &values) +
                               " | k: " + listing(s, "mu_p", mu, k_of, "k", &values);
  // Each quantity over the mu_p values where it is known (S and phi need orientation_ok slices).
  const auto S_s = with(s, S_of), phi_s = with(s, phi_of), k_s = with(s, k_of);
  if (S_s.size() < 2 || phi_s.size() < 2 || k_s.size() < 2)
    return untested(6, claim, measured + " (S, phi and k each need two mu_p values with data)", values);
  const bool S_ok = monotonic(S_s, S_of, false), phi_ok = monotonic(phi_s, phi_of, false),
             k_ok = monotonic(k_s, k_of, true);
  std::string rule = "with mu_p rising: S and phi fall, k rises (each beyond " + fmt(kSignificance) +
                     " sigma end to end, over the mu_p values where it is known)";
  if (!(S_ok && phi_ok && k_ok))
    rule += std::string("; failed:") + (S_ok ? "" : " S") + (phi_ok ? "" : " phi") + (k_ok ? "" : " k");
  return {6, claim, measured, rule, verdict(S_ok && phi_ok && k_ok), values};
}


ClaimResult claim7(const std::vector<ClaimGroup>& groups, double drive) {
  const std::string claim = "mu_w, L_y and M~ change the profiles but not pdf(theta)";
  std::string measured;
  std::vector<ClaimValue> values;
  int compared = 0;
  bool pass = true;
  const std::pair<Free, const char*> frees[] = {{Free::kMuW, "mu_w"}, {Free::kLy, "L_y"}, {Free::kMTilde, "M~"}};
  for (const auto& [free, name] : frees)
    for (const auto& g : groups) {
      if (!base_except(g, free, drive) || base_except(g, Free::kNone, drive) || (free == Free::kLy && same(g.ly, kNarrowLy))) continue;
      const ClaimGroup* b = base_of(groups, g, drive);
      if (!b || !known(g.S) || !known(b->S)) continue;
      ++compared;
      const bool differs = differ(g.S, b->S) || (known(g.theta_bar) && known(b->theta_bar) && differ(g.theta_bar, b->theta_bar));
      if (differs) pass = false;
      const double v = free == Free::kMuW ? g.mu_w : free == Free::kLy ? g.ly : g.m_tilde;
      measured += std::string(measured.empty() ? "" : "; ") + g.group + " (" + name + " " + fmt(v) + "): S " + fmt(g.S) +
                  ", theta_bar " + fmt(g.theta_bar) + " vs base " + fmt(b->S) + ", " + fmt(b->theta_bar);
      const double base_v = free == Free::kMuW ? b->mu_w : free == Free::kLy ? b->ly : b->m_tilde;
      values.push_back(value_of("S", g, name, v, g.S));
      values.push_back(value_of("theta_bar", g, name, v, g.theta_bar));
      values.push_back(value_of("S", *b, name, base_v, b->S));
      values.push_back(value_of("theta_bar", *b, name, base_v, b->theta_bar));
    }
  if (compared == 0) return untested(7, claim, "no CS case that differs from a base case in mu_w, L_y (> 5 d) or M~ only");
  return {7, claim, measured,
          "pdf(theta) summarised by S and theta_bar: each equal to the base case's within " + fmt(kSignificance) +
              " sigma (the profile part is shown in the figures, not judged)",
          verdict(pass), values};
}

ClaimResult claim8(const std::vector<ClaimGroup>& groups, double drive) {
  const std::string claim = "L_y = 5 d shows finite-size effects";
  for (const auto& g : groups) {
    if (!base_except(g, Free::kLy, drive) || !same(g.ly, kNarrowLy)) continue;
    const ClaimGroup* b = base_of(groups, g, drive);
    if (!b) continue;
    const bool S_d = known(g.S) && known(b->S) && differ(g.S, b->S);
    const bool t_d = known(g.theta_bar) && known(b->theta_bar) && differ(g.theta_bar, b->theta_bar);
    const bool k_d = known(g.k) && known(b->k) && differ(g.k, b->k);
    std::vector<ClaimValue> values;
    for (const ClaimGroup* c : {&g, b}) {
      const std::pair<const char*, const Measured*> quantities[] = {{"S", &c->S}, {"theta_bar", &c->theta_bar}, {"k", &c->k}};
      for (const auto& [q, m] : quantities) values.push_back(value_of(q, *c, "L_y", c->ly, *m));
    }
    return {8, claim,
            g.group + " vs " + b->group + ": S " + fmt(g.S) + " vs " + fmt(b->S) + ", theta_bar " + fmt(g.theta_bar) +
                " vs " + fmt(b->theta_bar) + ", k " + fmt(g.k) + " vs " + fmt(b->k),
            "S, theta_bar or k differs from L_y = 10 d beyond " + fmt(kSignificance) + " sigma", verdict(S_d || t_d || k_d),
            values};
  }
  return untested(8, claim, "no CS case at L_y = 5 d with a base case of the same R");
}

ClaimResult claim9(const std::vector<ClaimGroup>& groups, double drive) {
  const std::string claim = "The mean orientation tilts away from the flow direction, less as R grows";
  const auto s = with(r_series(groups, false, drive), theta_of);
  std::vector<ClaimValue> values;
  const std::string measured = listing(s, "R", R_of, theta_of, "theta_bar", &values);
  if (s.size() < 2)
    return untested(9, claim, "needs two base-case R > 1" + (measured.empty() ? "" : ": " + measured), values);
  const double sign = std::copysign(1.0, s.front()->theta_bar.value);
  bool tilted = true;
  std::vector<ClaimGroup> magnitude;  // |theta_bar| in the series' order
  for (const ClaimGroup* g : s) {
    const Measured zero{0.0, 0.0, 1};
    if (std::copysign(1.0, g->theta_bar.value) != sign || !differ(g->theta_bar, zero)) tilted = false;
    ClaimGroup m = *g;
    m.theta_bar.value = std::abs(m.theta_bar.value);
    magnitude.push_back(m);
  }
  std::vector<const ClaimGroup*> mag;
  for (const auto& m : magnitude) mag.push_back(&m);
  const bool shrinks = monotonic(mag, theta_of, false);
  return {9, claim, measured,
          "every theta_bar of one sign and beyond " + fmt(kSignificance) + " sigma from 0; |theta_bar| falls with R",
          verdict(tilted && shrinks), values};
}

ClaimResult claim10(const ClaimInputs& in) {
  const std::string claim = "Jeffery's and Talbot et al.'s relations do not collapse the data; Eq. 2 does";
  auto find = [&](const std::string& n) -> const RelationChi2* {
    for (const auto& r : in.relations)
      if (r.name == n && r.available && std::isfinite(r.chi2_dof)) return &r;
    return nullptr;
  };
  const RelationChi2 *eq2 = find("eq2"), *jef = find("jeffery"), *tal = find("talbot");
  if (!eq2 || (!jef && !tal)) return untested(10, claim, "the fit result has no Eq. 2 and Jeffery/Talbot comparison");
  std::string measured = "chi2/dof: eq2 " + fmt(eq2->chi2_dof);
  std::vector<ClaimValue> values;
  const auto chi2 = [&](const RelationChi2& r) {
    ClaimValue v;
    v.quantity = "chi2/dof";
    v.subject = r.name;
    v.value = r.chi2_dof;
    values.push_back(v);
  };
  chi2(*eq2);
  bool pass = true;
  for (const RelationChi2* r : {jef, tal}) {
    if (!r) continue;
    chi2(*r);
    measured += ", " + r->name + " " + fmt(r->chi2_dof);
    if (!(r->chi2_dof >= kCollapseChi2Ratio * eq2->chi2_dof)) pass = false;
  }
  if (!jef || !tal) measured += std::string(" (") + (jef ? "talbot" : "jeffery") + " not available)";
  return {10, claim, measured,
          "each relation's chi2/dof at least " + fmt(kCollapseChi2Ratio) + "x Eq. 2's on the same slices",
          jef && tal ? verdict(pass) : (pass ? Verdict::kNotTested : Verdict::kNotReproduced), values};
}

ClaimResult claim11(const std::vector<ClaimGroup>& groups, double drive) {
  const std::string claim = "Inhibition of rotation grows with R (k = -omega/gdot falls)";
  // Elongated grains only: every R > 1 rotates slower than spheres, so the spheres alone would
  // make any series "fall".
  const auto s = with(r_series(groups, false, drive), k_of);
  std::vector<ClaimValue> values;
  const std::string measured = listing(s, "R", R_of, k_of, "k", &values);
  if (s.size() < 3) return untested(11, claim, "needs three base-case R > 1, has " + std::to_string(s.size()) +
                                                   (measured.empty() ? "" : ": " + measured), values);
  return {11, claim, measured,
          "k falls with R: no step up beyond " + fmt(kSignificance) + " sigma, last below first beyond it",
          verdict(monotonic(s, k_of, false)), values};
}

Measured average(std::span<const ClaimRealisation> rs, double ClaimRealisation::*value,
                 double ClaimRealisation::*error) {
  double sum = 0, sum2 = 0, err2 = 0;
  int n = 0, n_err = 0;
  for (const auto& r : rs) {
    if (!std::isfinite(r.*value)) continue;
    ++n;
    sum += r.*value;
    sum2 += r.*value * r.*value;
    if (std::isfinite(r.*error)) err2 += r.*error * r.*error, ++n_err;
  }
  if (n == 0) return {NAN, NAN, 0};
  const double mean = sum / n;
  const double block = n_err ? std::sqrt(err2 / n_err) : NAN;  // rms block error of one realisation
  if (n == 1) return {mean, block, 1};
  const double var = std::max(0.0, (sum2 - n * mean * mean) / (n - 1));
  const double sem = std::sqrt(var / n);
  return {mean, std::isfinite(block) ? std::max(sem, block / std::sqrt(n)) : sem, n};
}

}  // namespace

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::kReproduced: return "reproduced";
    case Verdict::kNotReproduced: return "not reproduced";
    case Verdict::kNotTested: return "not tested";
  }
  return "?";
}

std::vector<ClaimGroup> claim_groups(std::span<const ClaimRealisation> realisations) {
  std::vector<ClaimGroup> groups;
  std::vector<std::vector<ClaimRealisation>> members;
  for (const auto& r : realisations) {
    const std::string& key = r.group.empty() ? r.name : r.group;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const ClaimGroup& g) { return g.group == key; });
    if (it == groups.end()) {
      ClaimGroup g;
      g.group = key;
      g.kind = r.kind;
      g.gravity = r.gravity;
      g.R = r.R, g.mu_p = r.mu_p, g.mu_w = r.mu_w, g.ly = r.ly, g.m_tilde = r.m_tilde, g.v_tilde = r.v_tilde;
      groups.push_back(g);
      members.emplace_back();
      it = groups.end() - 1;
    }
    members[static_cast<std::size_t>(it - groups.begin())].push_back(r);
  }
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::span<const ClaimRealisation> m(members[i]);
    groups[i].realisations = static_cast<int>(m.size());
    groups[i].S = average(m, &ClaimRealisation::S, &ClaimRealisation::S_err);
    groups[i].phi = average(m, &ClaimRealisation::phi, &ClaimRealisation::phi_err);
    groups[i].theta_bar = average(m, &ClaimRealisation::theta_bar, &ClaimRealisation::theta_bar_err);
    groups[i].k = average(m, &ClaimRealisation::k, &ClaimRealisation::k_err);
  }
  return groups;
}

std::vector<ClaimResult> evaluate_claims(const ClaimInputs& in) {
  const std::vector<ClaimGroup> groups = claim_groups(in.realisations);
  const double drive = series_drive(groups);
  return {claim1(in),      claim2(in),      claim3(groups), claim4(groups, drive), claim5(groups, drive), claim6(groups, drive),
          claim7(groups, drive),  claim8(groups, drive),  claim9(groups, drive), claim10(in),    claim11(groups, drive)};
}

DataTable claims_table(const std::vector<ClaimResult>& results) {
  DataTable t;
  t.caption = "The paper's claims, each with the numbers measured here (mean ± standard error over replicas; "
              "\"1 run\": block-averaged error of a single realisation) and the verdict its rule gives";
  t.columns = {number_column("#", "claim_number", "1", "the claim's number (docs/report.md)"),
               text_column("claim", "the paper's claim in words"),
               text_column("measured", "the numbers measured here, in words (claim_values.csv has them one by one)"),
               text_column("rule", "how the verdict follows from them"),
               text_column("verdict", "reproduced, not reproduced or not tested")};
  for (const auto& r : results)
    t.rows.push_back({count_cell(r.number), text_cell(r.claim), text_cell(r.measured), text_cell(r.rule),
                      text_cell(to_string(r.verdict))});
  return t;
}

DataTable claim_values_table(const std::vector<ClaimResult>& results) {
  DataTable t;
  t.caption = "The numbers behind each claim's verdict";
  const std::string unit = "1 (theta_bar: deg)";
  t.columns = {number_column("#", "claim_number", "1", "the claim's number"),
               text_column("quantity", "S, phi, theta_bar, k, b, chi2/dof, dS/dR first|last, R of the largest phi"),
               text_column("subject", "the case (group), flow or series it belongs to"),
               text_column("parameter", "the parameter the series runs over (R, mu_p, mu_w, L_y, M~; empty: none)"),
               number_column("parameter value", "parameter_value", "1 (L_y: d)", "the parameter's value"),
               value_error_column("value", "value", unit, "the number, mean over realisations, and its standard error"),
               number_column("realisations", "realisations", "1", "realisations behind it (0: not from realisations)"),
               interval_column("95% CI", "ci95", "1", "95% interval (exponents b only)")};
  for (const auto& r : results)
    for (const ClaimValue& v : r.values)
      t.rows.push_back({count_cell(r.number), text_cell(v.quantity), text_cell(v.subject), text_cell(v.parameter),
                        number_cell(v.parameter_value), value_error_cell(v.value, v.error), count_cell(v.realisations),
                        interval_cell(v.ci_lo, v.ci_hi, v.error)});
  return t;
}

}  // namespace rodflow::report
