// The fit result of `rodflow fit` and its JSON file (fit_result_file.h).
#include "rodflow/fit/fit_result_file.h"

#include <algorithm>
#include <cmath>

#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"
#include "rodflow/fit/case_fit.h"

namespace rodflow::fit {
namespace {

using nlohmann::ordered_json;

ordered_json ci_json(const std::array<double, 2>& ci) { return ordered_json::array({ci[0], ci[1]}); }

// The estimate and its uncertainty, shared by the top level and b_by_definition.
void put_estimate(const CollapseFitSummary& s, ordered_json* j) {
  ordered_json& o = *j;
  o["b"] = s.b;
  o["b_err"] = s.b_err;
  o["b_se"] = s.b_se;
  o["b_ci95"] = ci_json(s.ci95);
  o["ci_method"] = s.ci_method ? fit::to_string(*s.ci_method) : "";
  o["ci_dof"] = s.ci_dof;
  o["t_quantile"] = s.t_quantile;
  o["b_err_covariance"] = s.b_err_covariance;
  o["b_err_covariance_scaled"] = s.b_err_covariance_scaled;
  o["chi2_dof"] = s.chi2_dof;
  o["n_cases"] = s.n_cases;
  o["n_realisations"] = s.n_realisations;
  o["n_groups"] = s.n_groups;
  o["n_points"] = s.n_points;
}

ordered_json spheres_json(const SphereRotation& r) {
  ordered_json j;
  j["available"] = r.available();
  j["k"] = r.k;
  j["k_err"] = r.k_err;
  j["k_ci95"] = ci_json(r.ci95);
  j["expected"] = 0.5;
  j["pull"] = r.pull;
  j["method"] = r.method;
  j["n_realisations"] = r.n_used;
  ordered_json list = ordered_json::array();
  for (const SphereRealisation& e : r.realisations)
    list.push_back({{"name", e.name}, {"group", e.group}, {"replica", e.replica}, {"ok", e.ok}, {"k", e.k},
                    {"k_err", e.k_err}, {"points", e.points}});
  j["realisations"] = list;
  j["summary"] = r.BriefReport();
  return j;
}

ordered_json forms_json(const FormComparison& c) {
  ordered_json j;
  j["preferred"] = c.preferred ? ordered_json(fit::to_string(*c.preferred)) : ordered_json(nullptr);
  j["criterion"] = "aic";
  j["delta_aic_next"] = c.delta_aic_next;
  j["decisive"] = c.decisive();
  ordered_json list = ordered_json::array();
  for (const FormFit& f : c.forms)
    list.push_back({{"form", fit::to_string(f.form)}, {"alpha", form_formula(f.form)},
                    {"parameter", form_parameter(f.form)}, {"ok", f.ok}, {"value", f.q}, {"error", f.q_err},
                    {"chi2", f.chi2}, {"dof", f.dof}, {"chi2_dof", f.chi2_dof}, {"aic", f.aic},
                    {"aic_weight", f.aic_weight}, {"message", f.message}});
  j["forms"] = list;
  return j;
}

ordered_json summary_json(const CollapseFitSummary& s) {
  ordered_json j;
  j["ok"] = s.ok;
  put_estimate(s, &j);
  j["chi2"] = s.chi2;
  j["dof"] = s.dof;
  j["n_sphere_points"] = s.n_sphere_points;
  j["n_excluded"] = s.n_excluded;
  j["n_drifting"] = s.n_drifting;
  j["weighted"] = s.weighted;
  j["bootstrap_samples"] = s.bootstrap_requested;
  j["bootstrap_used"] = s.bootstrap_used;
  j["bootstrap_mean"] = s.bootstrap_mean;
  j["bootstrap_sd"] = s.bootstrap_sd;
  j["reweighting_iterations"] = s.reweighting_iterations;
  j["message"] = s.message;
  j["notes"] = s.notes;
  j["summary"] = s.BriefReport();
  return j;
}

ordered_json case_json(const CaseProfile& c, const CaseFitSummary& k, const ImpliedOrder& implied,
                       const CaseResidual& r, const CaseOrderEstimate& order) {
  constexpr double kUnknown = CaseProfile::kUnknown;
  ordered_json e;
  e["name"] = c.name;
  e["group"] = c.group_name();
  e["replica"] = c.replica;
  e["file"] = c.source;
  e["aspect_ratio"] = c.aspect_ratio;
  e["k"] = k.ok ? k.k : kUnknown;
  e["k_err"] = k.ok ? k.k_err : kUnknown;
  e["k_err_scaled"] = k.ok ? k.k_err_scaled : kUnknown;
  e["k_chi2_dof"] = k.chi2_dof;
  e["k_points"] = k.n_points;
  e["k_weighted"] = k.weighted;
  e["alpha"] = k.ok ? k.alpha() : kUnknown;
  e["alpha_err"] = k.ok ? k.alpha_err() : kUnknown;
  e["S"] = order.S;
  e["S_err"] = order.S_err;
  e["S_source"] = order.source;
  e["theta_bar"] = c.global_theta_bar;
  e["S_implied"] = implied.S;
  e["S_implied_err"] = implied.S_err;
  e["residual_rms"] = r.residual_rms;
  e["residual_mean"] = r.residual_mean;
  e["omega_rms"] = r.omega_rms;
  e["points"] = r.n_points;
  e["b_without"] = r.b_without;
  if (!k.ok) e["note"] = k.message;
  e["parameters"] = c.parameters;
  return e;
}

ordered_json relation_json(const RelationSummary& r) {
  ordered_json e;
  e["available"] = r.available;
  e["n_cases"] = r.n_cases;
  e["n_points"] = r.n_points;
  e["chi2_dof"] = r.chi2_dof;
  e["collapse_rms"] = r.collapse_rms;
  e["case_spread"] = r.case_spread;
  e["case_mean"] = r.case_mean;
  if (!r.note.empty()) e["note"] = r.note;
  return e;
}

ordered_json input_json(const FitInputRecord& in) {
  return {{"path", in.path}, {"sha256", in.sha256}, {"bytes", in.bytes}};
}

}  // namespace

FitRun run_collapse_fits(std::vector<CaseProfile> cases, const CollapseFitOptions& options) {
  FitRun run;
  run.cases = std::move(cases);
  run.options = options;
  run.by_definition = fit_by_definition(run.cases, options);
  const CollapseFitSummary& best = run.by_definition.front();
  if (!best.ok) throw DataError("collapse fit failed: " + best.message);
  run.relations = compare_relations(run.cases, options, best.b);
  return run;
}

CaseOrderEstimate case_order_estimate(const CaseProfile& c, std::span<const CollapsePoint> points, int case_index) {
  CaseOrderEstimate out;
  if (!std::isnan(c.global_S)) {
    out.S = c.global_S;
    out.S_err = c.global_S_err;
    out.source = "global";
    return out;
  }
  // Without a global value the error is that of the slice mean, or unknown.
  out.S_err = c.global_S_err;
  double sum = 0, sum2 = 0;
  int n = 0;
  for (const auto& p : points)
    if (p.case_index == case_index) {
      sum += p.S;
      sum2 += p.S * p.S;
      ++n;
    }
  if (n > 0) {
    out.S = sum / n;
    out.S_err = n > 1 ? std::sqrt(std::max(0.0, sum2 / n - out.S * out.S) / (n - 1)) : CaseProfile::kUnknown;
    out.source = "slice_mean";
  }
  return out;
}

ordered_json fit_result_json(const FitRun& run, const FitRequest& request, const FitProvenance& provenance) {
  const CollapseFitSummary& best = run.by_definition.front();
  const CollapseFitOptions& co = run.options;
  ordered_json j;
  put_estimate(best, &j);
  j["n_excluded"] = best.n_excluded;
  j["n_drifting"] = best.n_drifting;
  j["order_parameter"] = to_string(best.order_parameter);
  j["fixed_b"] = best.fixed;
  j["summary"] = best.BriefReport();
  ordered_json defs = ordered_json::object();
  for (const auto& s : run.by_definition) defs[to_string(s.order_parameter)] = summary_json(s);
  j["b_by_definition"] = defs;
  j["spheres"] = spheres_json(best.spheres);
  j["functional_forms"] = forms_json(best.forms);

  const std::vector<CollapsePoint> points = collapse_points(run.cases, co, nullptr, nullptr);
  ordered_json jc = ordered_json::array();
  const CaseFitOptions case_options;
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    const CaseProfile& c = run.cases[i];
    const CaseFitSummary k = fit_case_slope(c, case_options);
    const ImpliedOrder implied = implied_order(k.k, k.k_err, best.b);
    jc.push_back(case_json(c, k, implied, best.cases[i], case_order_estimate(c, points, static_cast<int>(i))));
  }
  j["cases"] = jc;

  ordered_json jr = ordered_json::object();
  for (const auto& r : run.relations) jr[r.name] = relation_json(r);
  j["relations"] = jr;

  j["options"] = {{"order_parameter", request.order_parameter},
                  {"loss", request.loss},
                  {"loss_scale", request.loss_scale},
                  {"residual", request.residual},
                  {"fixed_b", best.fixed ? ordered_json(request.fixed_b) : ordered_json(nullptr)},
                  {"bootstrap", request.bootstrap},
                  {"seed", request.seed},
                  {"ci_method", fit::to_string(co.interval)},
                  {"require_orientation_ok", co.require_orientation_ok},
                  {"keep_drifting", co.keep_drifting},
                  {"spheres_have_zero_order", co.spheres_have_zero_order},
                  {"initial_b", co.initial_b},
                  {"b_bounds", {co.min_b, co.max_b}}};
  ordered_json inputs = ordered_json::array();
  for (const auto& in : provenance.inputs) inputs.push_back(input_json(in));
  j["provenance"] = {{"rodflow_version", provenance.rodflow_version},
                     {"command_line", provenance.command_line},
                     {"created", provenance.created},
                     {"manifest", provenance.manifest ? ordered_json({{"path", provenance.manifest->path},
                                                                      {"sha256", provenance.manifest->sha256}})
                                                      : ordered_json(nullptr)},
                     {"inputs", inputs}};
  return j;
}

void write_fit_result(const std::filesystem::path& path, const nlohmann::ordered_json& json) {
  write_text_atomically(path, json.dump(2) + "\n");
}

}  // namespace rodflow::fit
