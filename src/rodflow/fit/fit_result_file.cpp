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

ordered_json summary_json(const CollapseFitSummary& s) {
  ordered_json j;
  j["ok"] = s.ok;
  j["b"] = s.b;
  j["b_err"] = s.b_err;
  j["b_err_scaled"] = s.b_err_scaled;
  j["b_ci95"] = ci_json(s.ci95);
  j["ci_method"] = s.ci_method ? fit::to_string(*s.ci_method) : "";
  j["chi2"] = s.chi2;
  j["dof"] = s.dof;
  j["chi2_dof"] = s.chi2_dof;
  j["n_cases"] = s.n_cases;
  j["n_points"] = s.n_points;
  j["n_excluded"] = s.n_excluded;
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
  j["b"] = best.b;
  j["b_err"] = best.b_err;
  j["b_err_scaled"] = best.b_err_scaled;
  j["b_ci95"] = ci_json(best.ci95);
  j["ci_method"] = best.ci_method ? fit::to_string(*best.ci_method) : "";
  j["chi2_dof"] = best.chi2_dof;
  j["n_cases"] = best.n_cases;
  j["n_points"] = best.n_points;
  j["order_parameter"] = to_string(best.order_parameter);
  j["fixed_b"] = best.fixed;
  j["summary"] = best.BriefReport();
  ordered_json defs = ordered_json::object();
  for (const auto& s : run.by_definition) defs[to_string(s.order_parameter)] = summary_json(s);
  j["b_by_definition"] = defs;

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
                  {"require_orientation_ok", co.require_orientation_ok},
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
