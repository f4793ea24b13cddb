#include "rodflow/report/claim_inputs.h"

#include <cmath>
#include <map>
#include <string>

#include "rodflow/common/error.h"
#include "rodflow/fit/case_reader.h"
#include "rodflow/fit/collapse_fit.h"

namespace rodflow::report {
namespace {

// cs | ss | ssh | ss_no_gravity, or "" for a case of no flow the claims compare.
std::string flow_of(const ClaimRealisation& r) {
  if (r.kind == "ss") return r.gravity ? "ss" : "ss_no_gravity";
  if (r.kind == "cs" || r.kind == "ssh") return r.gravity ? r.kind : "";
  return "";
}

ExponentFit exponent_fit(const fit::CollapseFitSummary& s) {
  ExponentFit f;
  f.ok = s.ok;
  f.b = s.b;
  f.b_err = s.b_err;
  f.ci_lo = s.ci95[0];
  f.ci_hi = s.ci95[1];
  f.realisations = s.n_realisations;  // those with a slice in the fit
  f.drifting = s.n_drifting;
  if (!s.ok) f.why = s.message;
  return f;
}

}  // namespace

ClaimInputs claim_inputs(const std::vector<ReportCase>& cases, const std::vector<CaseRow>& rows, const FitResult& fit) {
  ClaimInputs in;
  std::map<std::string, std::vector<fit::CaseProfile>> by_flow;
  std::map<std::string, int> elongated;  // realisations with R > 1 per flow: those carry b
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const ReportCase& c = cases[i];
    const CaseRow& row = rows[i];
    ClaimRealisation r;
    r.name = row.name;
    r.group = row.group.empty() ? row.name : row.group;
    r.kind = row.kind;
    const auto g = c.analysis.scene.numbers.find("gravity");
    r.gravity = g == c.analysis.scene.numbers.end() || g->second != 0.0;
    r.R = row.R, r.mu_p = row.mu_p, r.mu_w = row.mu_w, r.ly = row.ly, r.m_tilde = row.m_tilde, r.v_tilde = row.v_tilde;
    r.S = row.S, r.S_err = row.S_err;
    r.phi = row.phi, r.phi_err = row.phi_err;
    r.theta_bar = row.theta_bar, r.theta_bar_err = row.theta_bar_err;
    r.k = row.k, r.k_err = row.k_err;
    in.realisations.push_back(r);
    const std::string flow = flow_of(r);
    if (!c.fit || flow.empty()) continue;
    by_flow[flow].push_back(fit::read_case_file(c.analysis.path));
    if (std::isfinite(r.R) && r.R > 1.0) ++elongated[flow];
  }

  in.all.ok = std::isfinite(fit.b) && !fit.fixed_b;
  in.all.b = fit.b, in.all.b_err = fit.b_err, in.all.ci_lo = fit.ci95[0], in.all.ci_hi = fit.ci95[1];
  in.all.realisations = fit.n_realisations > 0 ? fit.n_realisations : fit.n_cases;  // 0 in older files
  for (const RelationFit& rel : fit.relations) in.relations.push_back({rel.name, rel.available, rel.chi2_dof, rel.case_spread});

  fit::CollapseFitOptions options;
  if (!fit::from_string(fit.order_parameter, &options.order_parameter))
    throw DataError(fit.path.string() + ": unknown S definition '" + fit.order_parameter + "'");
  // The per-flow refits use the main fit's slice selection and interval method.
  options.require_orientation_ok = fit.require_orientation_ok;
  options.keep_drifting = fit.keep_drifting;
  // ci_method records the outcome: covariance (too few realisations) or fixed are not options.
  fit::CiMethod method = fit::CiMethod::kJackknifeT;
  if (!fit.ci_method.empty() && !fit::from_string(fit.ci_method, &method))
    throw DataError(fit.path.string() + ": unknown interval method '" + fit.ci_method + "'");
  if (method == fit::CiMethod::kBootstrapT) options.interval = method;
  for (const auto& [flow, profiles] : by_flow) {
    if (elongated[flow] < 2) continue;  // one elongated realisation: no interval on b
    in.by_flow[flow] = exponent_fit(fit::CollapseFit(options).compute(profiles));
  }
  return in;
}

}  // namespace rodflow::report
