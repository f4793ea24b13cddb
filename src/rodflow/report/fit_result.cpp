// Reading the fit result JSON back (fit_result.h) and the report's statements made from it alone:
// the fit line with its systematic part and the paper's values, the functional-form table.
#include "rodflow/report/fit_result.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rodflow/common/error.h"
#include "rodflow/stats/bootstrap.h"

namespace rodflow::report {
namespace {

using nlohmann::ordered_json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what) const { throw DataError(file_ + ": " + what); }

  const ordered_json& at(const ordered_json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) fail("missing key " + where + key + " (not a `rodflow fit` result?)");
    return j.at(key);
  }
  double number(const ordered_json& j, const std::string& key, const std::string& where = "") const {
    const ordered_json& v = at(j, key, where);
    if (v.is_null()) return kNaN;
    if (!v.is_number()) fail(where + key + " is not a number");
    return v.get<double>();
  }
  // For keys added after the first fit format: NaN when absent.
  double optional_number(const ordered_json& j, const std::string& key) const {
    return j.is_object() && j.contains(key) ? number(j, key) : kNaN;
  }
  int integer(const ordered_json& j, const std::string& key, const std::string& where = "") const {
    const double v = number(j, key, where);
    return std::isfinite(v) ? static_cast<int>(std::lround(v)) : 0;
  }
  std::string text(const ordered_json& j, const std::string& key, const std::string& where = "") const {
    const ordered_json& v = at(j, key, where);
    if (v.is_null()) return "";
    if (!v.is_string()) fail(where + key + " is not a string");
    return v.get<std::string>();
  }
  bool flag(const ordered_json& j, const std::string& key, bool fallback) const {
    if (!j.is_object() || !j.contains(key) || !j.at(key).is_boolean()) return fallback;
    return j.at(key).get<bool>();
  }
  std::array<double, 2> interval(const ordered_json& j, const std::string& key, const std::string& where = "") const {
    const ordered_json& v = at(j, key, where);
    if (!v.is_array() || v.size() != 2) fail(where + key + " is not a pair [lo, hi]");
    std::array<double, 2> out{};
    for (std::size_t i = 0; i < 2; ++i) out[i] = v[i].is_number() ? v[i].get<double>() : kNaN;
    return out;
  }

 private:
  std::string file_;
};

}  // namespace

const CaseFit* FitResult::find_case(const std::string& name) const {
  for (const CaseFit& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

FitResult read_fit_result(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw DataError(file + (std::filesystem::exists(path) ? ": cannot read" : ": no such file"));
  ordered_json j;
  try {
    j = ordered_json::parse(in);
  } catch (const ordered_json::parse_error& e) {
    throw DataError(file + ": not JSON (" + std::string(e.what()) + ")");
  }
  const Reader r(file);
  if (!j.is_object()) r.fail("not a `rodflow fit` result (not a JSON object)");
  FitResult f;
  f.path = path;
  f.b = r.number(j, "b");
  f.b_err = r.number(j, "b_err");
  f.ci95 = r.interval(j, "b_ci95");
  f.ci_method = j.contains("ci_method") ? r.text(j, "ci_method") : "";
  f.b_err_covariance = r.optional_number(j, "b_err_covariance");
  f.chi2_dof = r.number(j, "chi2_dof");
  f.n_cases = r.integer(j, "n_cases");
  f.n_points = r.integer(j, "n_points");
  f.n_realisations = j.contains("n_realisations") ? r.integer(j, "n_realisations") : 0;
  f.order_parameter = r.text(j, "order_parameter");
  f.fixed_b = r.flag(j, "fixed_b", false);
  f.summary = r.text(j, "summary");

  const ordered_json& defs = r.at(j, "b_by_definition", "");
  if (!defs.is_object() || defs.empty()) r.fail("b_by_definition is empty");
  for (const auto& [name, d] : defs.items()) {
    const std::string where = "b_by_definition." + name + ".";
    DefinitionFit e;
    e.definition = name;
    e.ok = r.flag(d, "ok", true);
    e.b = r.number(d, "b", where);
    e.b_err = r.number(d, "b_err", where);
    e.ci95 = r.interval(d, "b_ci95", where);
    e.chi2_dof = r.number(d, "chi2_dof", where);
    e.n_cases = r.integer(d, "n_cases", where);
    e.n_points = r.integer(d, "n_points", where);
    e.summary = d.contains("summary") ? r.text(d, "summary", where) : "";
    f.by_definition.push_back(std::move(e));
  }

  const ordered_json& cases = r.at(j, "cases", "");
  if (!cases.is_array()) r.fail("cases is not an array");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const ordered_json& c = cases[i];
    const std::string where = "cases[" + std::to_string(i) + "].";
    CaseFit e;
    e.name = r.text(c, "name", where);
    e.file = c.contains("file") ? r.text(c, "file", where) : "";
    e.group = c.contains("group") ? r.text(c, "group", where) : "";
    e.replica = c.contains("replica") ? r.integer(c, "replica", where) : 0;
    e.aspect_ratio = r.optional_number(c, "aspect_ratio");
    e.k = r.number(c, "k", where);
    e.k_err = r.number(c, "k_err", where);
    e.k_err_scaled = r.optional_number(c, "k_err_scaled");
    e.alpha = r.optional_number(c, "alpha");
    e.alpha_err = r.optional_number(c, "alpha_err");
    e.S = r.number(c, "S", where);
    e.S_err = r.optional_number(c, "S_err");
    e.S_implied = r.optional_number(c, "S_implied");
    e.S_implied_err = r.optional_number(c, "S_implied_err");
    e.residual_rms = r.number(c, "residual_rms", where);
    e.k_points = c.contains("k_points") ? r.integer(c, "k_points", where) : 0;
    e.points = c.contains("points") ? r.integer(c, "points", where) : 0;
    f.cases.push_back(std::move(e));
  }

  if (j.contains("relations") && j["relations"].is_object()) {
    for (const auto& [name, rel] : j["relations"].items()) {
      const std::string where = "relations." + name + ".";
      RelationFit e;
      e.name = name;
      e.available = r.flag(rel, "available", false);
      e.n_cases = r.integer(rel, "n_cases", where);
      e.n_points = r.integer(rel, "n_points", where);
      e.chi2_dof = r.number(rel, "chi2_dof", where);
      e.collapse_rms = r.number(rel, "collapse_rms", where);
      e.case_spread = r.number(rel, "case_spread", where);
      e.note = rel.contains("note") ? r.text(rel, "note", where) : "";
      f.relations.push_back(std::move(e));
    }
  }

  if (j.contains("spheres") && j["spheres"].is_object()) {
    const ordered_json& sp = j["spheres"];
    f.spheres.available = r.flag(sp, "available", false);
    f.spheres.k = r.optional_number(sp, "k");
    f.spheres.k_err = r.optional_number(sp, "k_err");
    if (sp.contains("k_ci95")) f.spheres.ci95 = r.interval(sp, "k_ci95", "spheres.");
    f.spheres.n_realisations = sp.contains("n_realisations") ? r.integer(sp, "n_realisations", "spheres.") : 0;
    f.spheres.summary = sp.contains("summary") ? r.text(sp, "summary", "spheres.") : "";
  }
  if (j.contains("functional_forms") && j["functional_forms"].is_object()) {
    const ordered_json& ff = j["functional_forms"];
    f.preferred_form = ff.contains("preferred") ? r.text(ff, "preferred", "functional_forms.") : "";
    f.delta_aic_next = r.optional_number(ff, "delta_aic_next");
    if (ff.contains("forms") && ff["forms"].is_array())
      for (const auto& e : ff["forms"]) {
        const std::string where = "functional_forms.forms[].";
        FormRow row;
        row.form = r.text(e, "form", where);
        row.alpha = r.text(e, "alpha", where);
        row.parameter = r.text(e, "parameter", where);
        row.ok = r.flag(e, "ok", false);
        row.value = r.number(e, "value", where);
        row.error = r.number(e, "error", where);
        row.chi2 = r.number(e, "chi2", where);
        row.dof = r.integer(e, "dof", where);
        row.aic = r.number(e, "aic", where);
        row.aic_weight = r.number(e, "aic_weight", where);
        f.forms.push_back(std::move(row));
      }
  }

  const ordered_json& options = r.at(j, "options", "");
  f.options_json = options.dump();
  f.require_orientation_ok = r.flag(options, "require_orientation_ok", true);
  f.keep_drifting = r.flag(options, "keep_drifting", false);

  const ordered_json& prov = r.at(j, "provenance", "");
  f.rodflow_version = r.text(prov, "rodflow_version", "provenance.");
  f.command_line = r.text(prov, "command_line", "provenance.");
  f.created = r.text(prov, "created", "provenance.");
  if (prov.contains("inputs") && prov["inputs"].is_array())
    for (const auto& in : prov["inputs"])
      f.inputs.push_back({r.text(in, "path", "provenance.inputs[]."), r.text(in, "sha256", "provenance.inputs[].")});
  return f;
}

std::string fit_line_with_systematics(const FitResult& main, const std::string& main_method,
                                      const std::vector<std::pair<std::string, FitResult>>& by_derivative) {
  if (main.fixed_b || !std::isfinite(main.b)) return main.summary;
  const double stat = main.b_err;
  double lo = main.b, hi = main.b;
  int methods = 1;
  for (const auto& [m, f] : by_derivative) {
    if (!std::isfinite(f.b) || m == main_method) continue;
    lo = std::min(lo, f.b);
    hi = std::max(hi, f.b);
    ++methods;
  }
  const bool have_syst = methods > 1;
  const double syst = have_syst ? (hi - lo) / 2 : 0.0;
  const double combined = std::sqrt(stat * stat + syst * syst);
  const std::string method = main.ci_method.empty() ? "?" : main.ci_method;
  std::string line = "b = " + format_with_error(main.b, stat) + " (stat., " + method + ")";
  char buf[256];
  if (have_syst) {
    line += " ± " + format_value(syst, 2) + " (syst., half the spread over " + std::to_string(methods) +
            " shear-rate derivatives) = " + format_with_error(main.b, combined) + " combined";
  } else {
    line += "; syst. (shear-rate derivative) not evaluated: no fits for other derivative methods";
  }
  std::snprintf(buf, sizeof buf, " (95%% %.3g–%.3g)", main.b - stats::kNormalQuantile95TwoSided * combined,
                main.b + stats::kNormalQuantile95TwoSided * combined);
  line += buf;
  std::snprintf(buf, sizeof buf,
                "; paper: %.1f (CS, SS, SSH with gravity: %+.1f errors away), %.1f (SS without gravity: %+.1f)",
                kPaperB, (kPaperB - main.b) / combined, kPaperBNoGravity, (kPaperBNoGravity - main.b) / combined);
  return line + buf;
}

DataTable functional_forms_table(const FitResult& fit) {
  DataTable t;
  t.caption = "Functional form of the hampering factor alpha(S), each fitted on the same slices with the same "
              "residuals and weights (one parameter each): AIC = chi2 + 2, Akaike weight exp(-dAIC/2) normalised";
  t.columns = {text_column("alpha", "the form of alpha(S)"),
               display_only("parameter"),
               csv_only(text_column("", "its parameter's name", "parameter")),
               csv_only(value_error_column("", "value", "1", "the fitted parameter (empty: did not converge)")),
               number_column("chi2", "chi2", "1", "chi-square"),
               number_column("dof", "dof", "1", "degrees of freedom"),
               number_column("AIC", "aic", "1", "Akaike information criterion chi2 + 2"),
               number_column("Akaike weight", "akaike_weight", "1", "exp(-dAIC/2), normalised over the forms"),
               csv_only(number_column("", "converged", "1", "1 when the fit converged")),
               number_column("preferred", "preferred", "1", "1 for the form of least AIC")};
  for (const FormRow& f : fit.forms) {
    const bool preferred = f.form == fit.preferred_form;
    if (!f.ok) {
      t.rows.push_back({text_cell(f.alpha), display_cell("did not converge"), Cell{"", {f.parameter}},
                        Cell{"", {"", ""}}, number_cell(kNaN), count_cell(f.dof), number_cell(kNaN),
                        custom_cell("0", {0.0}), count_cell(0), Cell{"", {preferred ? "1" : "0"}}});
      continue;
    }
    t.rows.push_back({text_cell(f.alpha), display_cell(f.parameter + " = " + format_with_error(f.value, f.error)),
                      Cell{"", {f.parameter}}, Cell{"", {csv_number(f.value), csv_number(f.error)}},
                      number_cell(f.chi2), count_cell(f.dof), number_cell(f.aic), number_cell(f.aic_weight, 3),
                      count_cell(1), Cell{preferred ? "yes" : "", {preferred ? "1" : "0"}}});
  }
  return t;
}

namespace {
bool preference_is_decisive(const FitResult& fit) { return fit.delta_aic_next >= 2; }
}  // namespace

std::string functional_forms_sentence(const FitResult& fit) {
  const auto best = std::find_if(fit.forms.begin(), fit.forms.end(), [&](const FormRow& f) { return f.form == fit.preferred_form; });
  if (best == fit.forms.end()) return "";
  const bool decisive = preference_is_decisive(fit);
  std::string out = std::string(decisive ? "The data prefer" : "The data do not single out one form (dAIC < 2); least AIC:") +
                    " alpha = " + best->alpha + " (Akaike weight " + format_value(best->aic_weight, 3) + ")";
  for (const FormRow& f : fit.forms)
    if (&f != &*best && f.ok) out += "; alpha = " + f.alpha + ": dAIC " + format_value(f.aic - best->aic, 3);
  return out + ".";
}

}  // namespace rodflow::report
