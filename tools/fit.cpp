// rodflow fit: the per-case slopes and the global collapse fit of the paper's Eq. 2,
// omega = -(alpha/2) gdot with alpha = 1 - S^b (src/rodflow/fit/), from rodflow analysis files
// (CASE.analysis.h5) and/or CSV profile tables (docs/fit-csv.md). Writes the JSON of DESIGN.md §8
// "Fit result" atomically and prints the fit line
//   b = 2.61 ± 0.05 (95% CI 2.50–2.72), chi2/dof 1.3, 12 cases, 143 points
// followed by b for the other S definitions and the comparison relations. Bad input: one line
// naming the file, exit 1; bad options: exit 2.
//
// Manifest (--manifest cases.toml), paths relative to the manifest's folder:
//   cases = ["R1.analysis.h5", "R2.analysis.h5"]     # and/or (these come first)
//   [[case]]
//   file = "published/R4.csv"
//   name = "R4"            # optional: overrides the file's case name
//   aspect_ratio = 4.0     # optional: overrides the file's R
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "commands.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/fit/case_fit.h"
#include "rodflow/fit/case_reader.h"
#include "rodflow/fit/collapse_fit.h"
#include "rodflow/fit/relations.h"
#include "rodflow/version.h"

namespace rodflow::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct CaseInput {
  fs::path file;
  std::string name;                     // override, "" for the file's
  double aspect_ratio = fit::CaseProfile::kUnknown;  // override, NaN for the file's
};

std::vector<CaseInput> read_manifest(const fs::path& path) {
  toml::table t;
  try {
    t = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw DataError(path.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const fs::path base = path.parent_path();
  std::vector<CaseInput> out;
  for (const auto& [key, node] : t)
    if (key != "cases" && key != "case")
      throw DataError(path.string() + ": unknown key '" + std::string(key.str()) + "' (cases, [[case]])");
  // `cases` first, then the [[case]] tables, each in file order.
  for (const char* section : {"cases", "case"}) {
    const std::string key = section;
    const toml::node* found = t.get(key);
    if (!found) continue;
    const toml::node& node = *found;
    if (key == "cases") {
      const toml::array* a = node.as_array();
      if (!a) throw DataError(path.string() + ": 'cases' must be an array of file names");
      for (const auto& f : *a) {
        if (!f.is_string()) throw DataError(path.string() + ": 'cases' must hold file names (strings)");
        out.push_back({base / f.as_string()->get(), "", fit::CaseProfile::kUnknown});
      }
    } else if (key == "case") {
      const toml::array* a = node.as_array();
      if (!a || !a->is_array_of_tables()) throw DataError(path.string() + ": 'case' must be [[case]] tables");
      for (const auto& entry : *a) {
        const toml::table& c = *entry.as_table();
        CaseInput in;
        for (const auto& [k, v] : c) {
          if (k == "file" && v.is_string()) {
            in.file = base / v.as_string()->get();
          } else if (k == "name" && v.is_string()) {
            in.name = v.as_string()->get();
          } else if (k == "aspect_ratio" && (v.is_floating_point() || v.is_integer())) {
            in.aspect_ratio = v.value<double>().value();
          } else {
            throw DataError(path.string() + ": [[case]] key '" + std::string(k.str()) +
                            "' is unknown or has the wrong type (file, name, aspect_ratio)");
          }
        }
        if (in.file.empty()) throw DataError(path.string() + ": a [[case]] has no 'file'");
        out.push_back(in);
      }
    }
  }
  return out;
}

ordered_json ci_json(const std::array<double, 2>& ci) { return ordered_json::array({ci[0], ci[1]}); }

ordered_json summary_json(const fit::CollapseFitSummary& s) {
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

struct Options {
  std::vector<std::string> inputs;
  std::string manifest;
  std::string output;
  std::string order_parameter = "planar";
  std::string loss = "none";
  double loss_scale = 1.0;
  std::string residual = "absolute";
  double fixed_b = 0.0;  // 0: fit
  int bootstrap = 1000;
  std::uint64_t seed = 1;
  bool all_orientations = false;
  bool json = false;
  bool verbose = false;
};

void run_fit(const Options& opt) {
  fit::CollapseFitOptions co;
  if (!fit::from_string(opt.order_parameter, &co.order_parameter))
    throw UsageError("--order-parameter: '" + opt.order_parameter + "' is not planar, director3d or qtensor");
  if (!fit::from_string(opt.loss, &co.loss)) throw UsageError("--loss: '" + opt.loss + "' is not none, huber or cauchy");
  if (!fit::from_string(opt.residual, &co.residual))
    throw UsageError("--residual: '" + opt.residual + "' is not absolute, relative or log");
  co.loss_scale = opt.loss_scale;
  if (opt.fixed_b != 0.0) co.fixed_b = opt.fixed_b;
  co.bootstrap_samples = opt.bootstrap;
  co.seed = opt.seed;
  co.require_orientation_ok = !opt.all_orientations;
  std::string why;
  if (!co.IsValid(&why)) throw UsageError(why);

  std::vector<CaseInput> inputs;
  if (!opt.manifest.empty()) inputs = read_manifest(opt.manifest);
  for (const auto& f : opt.inputs) inputs.push_back({f, "", fit::CaseProfile::kUnknown});
  if (inputs.empty()) throw UsageError("no cases: give analysis files (.h5), CSV tables (.csv) or --manifest");

  std::vector<fit::CaseProfile> cases;
  ordered_json provenance_inputs = ordered_json::array();
  for (const CaseInput& in : inputs) {
    fit::CaseProfile c = fit::read_case_file(in.file);
    if (!in.name.empty()) c.name = in.name;
    if (!std::isnan(in.aspect_ratio)) c.aspect_ratio = in.aspect_ratio;
    c.validate();
    for (const auto& other : cases)
      if (other.name == c.name)
        throw DataError(c.source + ": case name '" + c.name + "' is also the name of " + other.source +
                        " (rename one in a manifest)");
    provenance_inputs.push_back({{"path", in.file.string()},
                                 {"sha256", sha256_file(in.file)},
                                 {"bytes", static_cast<std::uint64_t>(fs::file_size(in.file))}});
    cases.push_back(std::move(c));
  }

  const std::vector<fit::CollapseFitSummary> by_def = fit::fit_by_definition(cases, co);
  const fit::CollapseFitSummary& best = by_def.front();
  if (!best.ok) throw DataError("collapse fit failed: " + best.message);

  ordered_json j;
  j["b"] = best.b;
  j["b_err"] = best.b_err;
  j["b_err_scaled"] = best.b_err_scaled;
  j["b_ci95"] = ci_json(best.ci95);
  j["ci_method"] = best.ci_method ? fit::to_string(*best.ci_method) : "";
  j["chi2_dof"] = best.chi2_dof;
  j["n_cases"] = best.n_cases;
  j["n_points"] = best.n_points;
  j["order_parameter"] = fit::to_string(best.order_parameter);
  j["fixed_b"] = best.fixed;
  j["summary"] = best.BriefReport();
  ordered_json defs = ordered_json::object();
  for (const auto& s : by_def) defs[fit::to_string(s.order_parameter)] = summary_json(s);
  j["b_by_definition"] = defs;

  const std::vector<fit::CollapsePoint> points = fit::collapse_points(cases, co, nullptr, nullptr);
  ordered_json jc = ordered_json::array();
  fit::CaseFitOptions case_options;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fit::CaseProfile& c = cases[i];
    const fit::CaseFitSummary k = fit::fit_case_slope(c, case_options);
    const fit::ImpliedOrder implied = fit::implied_order(k.k, k.k_err, best.b);
    const fit::CaseResidual& r = best.cases[i];
    ordered_json e;
    e["name"] = c.name;
    e["file"] = c.source;
    e["aspect_ratio"] = c.aspect_ratio;
    e["k"] = k.ok ? k.k : fit::CaseProfile::kUnknown;
    e["k_err"] = k.ok ? k.k_err : fit::CaseProfile::kUnknown;
    e["k_err_scaled"] = k.ok ? k.k_err_scaled : fit::CaseProfile::kUnknown;
    e["k_chi2_dof"] = k.chi2_dof;
    e["k_points"] = k.n_points;
    e["k_weighted"] = k.weighted;
    e["alpha"] = k.ok ? k.alpha() : fit::CaseProfile::kUnknown;
    e["alpha_err"] = k.ok ? k.alpha_err() : fit::CaseProfile::kUnknown;
    // S of the case: the analysis file's global value; for tables without one, the mean of the
    // chosen definition's slice values over the slices the collapse fit used.
    double S_case = c.global_S, S_case_err = c.global_S_err;
    std::string S_source = "global";
    if (std::isnan(S_case)) {
      S_case = fit::CaseProfile::kUnknown;
      S_source = "none";
      double sum = 0, sum2 = 0;
      int n = 0;
      for (const auto& p : points)
        if (p.case_index == static_cast<int>(i)) {
          sum += p.S;
          sum2 += p.S * p.S;
          ++n;
        }
      if (n > 0) {
        S_case = sum / n;
        S_case_err = n > 1 ? std::sqrt(std::max(0.0, sum2 / n - S_case * S_case) / (n - 1)) : fit::CaseProfile::kUnknown;
        S_source = "slice_mean";
      }
    }
    e["S"] = S_case;
    e["S_err"] = S_case_err;
    e["S_source"] = S_source;
    e["theta_bar"] = c.global_theta_bar;
    e["S_implied"] = implied.S;
    e["S_implied_err"] = implied.S_err;
    e["residual_rms"] = r.residual_rms;
    e["residual_mean"] = r.residual_mean;
    e["omega_rms"] = r.omega_rms;
    e["points"] = r.n_points;
    if (!k.ok) e["note"] = k.message;
    e["parameters"] = c.parameters;
    jc.push_back(std::move(e));
  }
  j["cases"] = jc;

  ordered_json jr = ordered_json::object();
  const auto relations = fit::compare_relations(cases, co, best.b);
  for (const auto& r : relations) {
    ordered_json e;
    e["available"] = r.available;
    e["n_cases"] = r.n_cases;
    e["n_points"] = r.n_points;
    e["chi2_dof"] = r.chi2_dof;
    e["collapse_rms"] = r.collapse_rms;
    e["case_spread"] = r.case_spread;
    e["case_mean"] = r.case_mean;
    if (!r.note.empty()) e["note"] = r.note;
    jr[r.name] = e;
  }
  j["relations"] = jr;

  j["options"] = {{"order_parameter", opt.order_parameter},
                  {"loss", opt.loss},
                  {"loss_scale", opt.loss_scale},
                  {"residual", opt.residual},
                  {"fixed_b", best.fixed ? ordered_json(opt.fixed_b) : ordered_json(nullptr)},
                  {"bootstrap", opt.bootstrap},
                  {"seed", opt.seed},
                  {"require_orientation_ok", co.require_orientation_ok},
                  {"spheres_have_zero_order", co.spheres_have_zero_order},
                  {"initial_b", co.initial_b},
                  {"b_bounds", {co.min_b, co.max_b}}};
  j["provenance"] = {{"rodflow_version", kVersion},
                     {"command_line", command_line()},
                     {"created", utc_timestamp()},
                     {"manifest", opt.manifest.empty() ? ordered_json(nullptr)
                                                       : ordered_json({{"path", opt.manifest},
                                                                       {"sha256", sha256_file(opt.manifest)}})},
                     {"inputs", provenance_inputs}};

  write_text_atomically(opt.output, j.dump(2) + "\n");

  if (opt.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << best.BriefReport() << "\n";
  for (std::size_t i = 1; i < by_def.size(); ++i)
    std::cout << "  " << fit::to_string(by_def[i].order_parameter) << ": " << by_def[i].BriefReport() << "\n";
  std::cout << "  relations chi2/dof:";
  for (const auto& r : relations) {
    char buf[64];
    if (r.available)
      std::snprintf(buf, sizeof buf, " %s %.3g (collapse rms %.2g)", r.name.c_str(), r.chi2_dof, r.collapse_rms);
    else
      std::snprintf(buf, sizeof buf, " %s n/a", r.name.c_str());
    std::cout << buf;
  }
  std::cout << "\n";
  if (opt.verbose) {
    for (const auto& s : by_def) std::cerr << s.FullReport();
    return;
  }
  for (const auto& note : best.notes) std::cerr << "note: " << note << "\n";
}

}  // namespace

void register_fit(CLI::App& root) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "fit", "Fit omega = -k gdot per case and one b in alpha = 1 - S^b for all cases (paper Eq. 2)");
  cmd->add_option("cases", opt->inputs, "analysis files (.h5) and/or CSV profile tables (.csv, docs/fit-csv.md)");
  cmd->add_option("--manifest", opt->manifest, "TOML list of cases: cases = [...] and/or [[case]] file/name/aspect_ratio")
      ->check(CLI::ExistingFile);
  cmd->add_option("--order-parameter", opt->order_parameter, "S definition for b: planar | director3d | qtensor")
      ->capture_default_str();
  cmd->add_option("--loss", opt->loss, "robust loss: none | huber | cauchy")->capture_default_str();
  cmd->add_option("--loss-scale", opt->loss_scale, "scale of the robust loss, in units of the normalised residual")
      ->capture_default_str();
  cmd->add_option("--residual", opt->residual, "absolute | relative | log (Fig. 4 inset)")->capture_default_str();
  cmd->add_option("--fixed-b", opt->fixed_b, "evaluate at this b instead of fitting");
  cmd->add_option("--bootstrap", opt->bootstrap, "bootstrap samples over cases (0: interval from the covariance)")
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "bootstrap seed")->capture_default_str();
  cmd->add_flag("--all-orientations", opt->all_orientations,
                "use slices that are kinematic_ok but not orientation_ok in the collapse fit");
  cmd->add_option("-o,--output", opt->output, "fit result JSON (DESIGN.md §8)")->required();
  cmd->add_flag("--json", opt->json, "print the JSON instead of the summary");
  cmd->add_flag("--verbose,-v", opt->verbose, "print the full report of each fit on stderr");
  cmd->callback([opt] { run_fit(*opt); });
}

}  // namespace rodflow::tools
