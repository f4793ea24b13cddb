// The report's case table, b by definition and by derivative method, the relations (case_table.h).
#include "rodflow/report/case_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "rodflow/common/error.h"

namespace rodflow::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double scene_number(const analysis::AnalysisFile& f, const std::string& key) {
  const auto it = f.scene.numbers.find(key);
  return it == f.scene.numbers.end() ? kNaN : it->second;
}

std::string cell(double v, int digits = 4) { return std::isfinite(v) ? format_value(v, digits) : "–"; }

}  // namespace

std::string case_name(const analysis::AnalysisFile& file) {
  if (auto it = file.scene.strings.find("name"); it != file.scene.strings.end() && !it->second.empty())
    return it->second;
  std::string stem = file.path.filename().string();
  for (const std::string suffix : {".analysis.h5", ".analysis.hdf5", ".h5", ".hdf5"})
    if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0)
      return stem.substr(0, stem.size() - suffix.size());
  return stem;
}

const std::vector<double>& slice_order(const analysis::Profiles& p, const std::string& definition) {
  if (definition == "planar") return p.S_planar;
  if (definition == "director3d") return p.S_director3d;
  if (definition == "qtensor") return p.S_qtensor;
  throw DataError("unknown S definition '" + definition + "' (planar, director3d, qtensor)");
}

double global_order(const analysis::GlobalResult& g, const std::string& definition, double* error) {
  if (definition == "planar") return *error = g.S_planar_err, g.S_planar;
  if (definition == "director3d") return *error = g.S_director3d_err, g.S_director3d;
  if (definition == "qtensor") return *error = g.S_qtensor_err, g.S_qtensor;
  throw DataError("unknown S definition '" + definition + "' (planar, director3d, qtensor)");
}

std::vector<bool> used_slices(const analysis::CaseResult& r, const std::string& definition,
                              bool require_orientation_ok) {
  const analysis::Profiles& p = r.profiles;
  const std::vector<double>& S = slice_order(p, definition);
  const bool spheres = std::abs(r.global.aspect_ratio - 1.0) < 1e-9;
  std::vector<bool> used(p.z.size(), false);
  for (std::size_t k = 0; k < used.size(); ++k) {
    const bool order_ok = spheres || (std::isfinite(S[k]) && S[k] >= 0.0 && S[k] <= 1.0);
    used[k] = p.kinematic_ok[k] != 0 && (!require_orientation_ok || spheres || p.orientation_ok[k] != 0) &&
              std::isfinite(p.omega_paper[k]) && std::isfinite(p.gdot[k]) && p.gdot[k] > 0.0 && order_ok;
  }
  return used;
}

CaseRow case_row(const ReportCase& c, const std::string& definition, bool require_orientation_ok) {
  const analysis::AnalysisFile& f = c.analysis;
  const analysis::CaseResult& r = f.result;
  CaseRow row;
  row.name = c.name;
  row.group = r.options.group.empty() ? c.name : r.options.group;
  row.replica = r.options.replica;
  row.seed = scene_number(f, "seed");
  const auto kind = f.scene.strings.find("kind");
  row.kind = kind != f.scene.strings.end() && !kind->second.empty() ? kind->second : r.setup.kind;
  row.R = r.global.aspect_ratio;
  row.mu_p = scene_number(f, "mu_p");
  row.mu_w = scene_number(f, "mu_w");
  row.ly = scene_number(f, "ly");
  if (!std::isfinite(row.ly) && r.setup.ly > 0) row.ly = r.setup.ly;
  row.m_tilde = scene_number(f, "m_tilde");
  row.v_tilde = scene_number(f, "v_tilde");
  row.psi_deg = scene_number(f, "psi_deg");
  row.S = global_order(r.global, definition, &row.S_err);
  row.theta_bar = r.global.theta_bar;
  row.theta_bar_err = r.global.theta_bar_err;
  const std::vector<bool> used = used_slices(r, definition, require_orientation_ok);
  double phi_sum = 0, phi_var = 0;
  int phi_n = 0;
  for (std::size_t k = 0; k < used.size(); ++k) {
    if (!used[k]) continue;
    ++row.slices_used;
    if (std::isfinite(r.profiles.phi[k])) {
      phi_sum += r.profiles.phi[k];
      const double e = k < r.profiles.phi_err.size() ? r.profiles.phi_err[k] : kNaN;
      phi_var += e * e;
      ++phi_n;
    }
  }
  // The fit's own count when the case is in it (it knows which slices it took).
  if (c.fit) row.slices_used = c.fit->points;
  row.slices_total = static_cast<int>(used.size());
  row.phi = phi_n ? phi_sum / phi_n : kNaN;
  row.phi_err = phi_n ? std::sqrt(phi_var) / phi_n : kNaN;
  row.k_analysis = r.global.k;
  row.k_analysis_err = r.global.k_err;
  if (c.fit) {
    row.k = c.fit->k;
    row.k_err = std::isfinite(c.fit->k_err_scaled) ? c.fit->k_err_scaled : c.fit->k_err;
    row.k_source = "fit";
  } else {
    row.k = r.global.k;
    row.k_err = r.global.k_err;
    row.k_source = "analysis";
  }
  row.alpha = 2 * row.k;
  row.alpha_err = 2 * row.k_err;
  return row;
}

DataTable case_table(const std::vector<CaseRow>& rows, const std::string& definition) {
  DataTable t;
  t.caption = "Cases: S (" + definition +
              ") and theta_bar over the orientation_ok slices, phi averaged over the slices used, k of "
              "omega_paper = -k gdot (paper Eq. 2, alpha = 2k)";
  const CsvColumn used{"slices_used", false, "1", "slices the collapse fit used"};
  const CsvColumn total{"slices", false, "1", "slices of the profile"};
  t.columns = {text_column("case", "the realisation (analysis file's case name)"),
               text_column("group", "the case it realises"),
               number_column("replica", "replica", "1", "replica number, 1-based (empty: not a replica)"),
               number_column("seed", "seed", "1", "insertion seed of the scene (empty: not in the scene)"),
               text_column("scene", "scene kind: cs, ss, ssh, custom (empty: a dump without scene)", "kind"),
               number_column("R", "R", "1", "aspect ratio of the clumps"),
               number_column("mu_p", "mu_p", "1", "grain-grain friction coefficient"),
               number_column("mu_w", "mu_w", "1", "grain-wall friction coefficient"),
               number_column("L_y", "L_y", "d", "cell width between the sidewalls"),
               number_column("M_tilde", "M_tilde", "1", "top-wall mass over the grains' mass"),
               number_column("V_tilde", "V_tilde", "sqrt(g d)", "drive velocity"),
               number_column("psi [deg]", "psi", "deg", "inclination of the SSH heap"),
               value_error_column("S ± err", "S", "1", "global order parameter (" + definition + ") and its block error"),
               value_error_column("theta_bar [deg]", "theta_bar", "deg", "global mean orientation, mirrored (docs/conventions.md)"),
               value_error_column("phi", "phi", "1", "solid fraction averaged over the slices used"),
               value_error_column("k ± err", "k", "1", "slope of omega_paper = -k gdot (fit result, else the analysis)"),
               csv_only(text_column("", "where k comes from: fit (Birge-scaled error) or analysis", "k_source")),
               value_error_column("alpha = 2k", "alpha", "1", "hampering factor alpha = 2k (paper Eq. 2)"),
               fraction_column("slices used", used, total)};
  for (const CaseRow& r : rows) {
    Cell k = value_error_cell(r.k, r.k_err);
    if (r.k_source != "fit" && std::isfinite(r.k)) k.text += " (analysis)";
    t.rows.push_back({text_cell(r.name), text_cell(r.group),
                      r.replica > 0 ? count_cell(r.replica) : number_cell(kNaN),
                      custom_cell(std::isfinite(r.seed) ? format_value(r.seed, 17) : "", {r.seed}),
                      text_cell(r.kind), number_cell(r.R), number_cell(r.mu_p), number_cell(r.mu_w), number_cell(r.ly),
                      number_cell(r.m_tilde), number_cell(r.v_tilde), number_cell(r.psi_deg),
                      value_error_cell(r.S, r.S_err),
                      custom_cell(std::isfinite(r.theta_bar) ? format_value(r.theta_bar, 3) : "",
                                  {r.theta_bar, std::isfinite(r.theta_bar) ? r.theta_bar_err : kNaN}),
                      custom_cell(std::isfinite(r.phi) ? format_value(r.phi, 3) : "",
                                  {r.phi, std::isfinite(r.phi) ? r.phi_err : kNaN}),
                      k, Cell{"", {std::isfinite(r.k) ? r.k_source : ""}}, value_error_cell(r.alpha, r.alpha_err),
                      fraction_cell(r.slices_used, r.slices_total)});
  }
  return t;
}

DataTable definition_table(const FitResult& fit) {
  DataTable t;
  t.caption = "Collapse exponent b of alpha = 1 - S^b (paper Eq. 2) for each S definition; " + fit.order_parameter +
              " is the fit's choice (first row); 95% interval: " + (fit.ci_method.empty() ? "?" : fit.ci_method);
  t.columns = {text_column("S definition", "planar, director3d or qtensor (docs/conventions.md)", "definition"),
               csv_only(number_column("", "chosen", "1", "1 for the fit's own definition")),
               value_error_column("b ± err", "b", "1", "collapse exponent (empty: the fit failed)"),
               interval_column("95% CI", "b_ci95", "1", "95% interval of b"),
               number_column("chi2/dof", "chi2_dof", "1", "chi-square per degree of freedom"),
               number_column("cases", "cases", "1", "cases in the fit"),
               number_column("points", "points", "1", "slices in the fit")};
  for (const DefinitionFit& d : fit.by_definition) {
    const bool chosen = d.definition == fit.order_parameter;
    Cell name = text_cell(d.definition);
    if (chosen) name.text += " (chosen)";
    if (!d.ok) {
      t.rows.push_back({name, count_cell(chosen), custom_cell("fit failed", {kNaN, kNaN}), interval_cell(kNaN, kNaN, kNaN),
                        number_cell(kNaN), count_cell(d.n_cases), count_cell(d.n_points)});
      continue;
    }
    t.rows.push_back({name, count_cell(chosen), value_error_cell(d.b, d.b_err), interval_cell(d.ci95[0], d.ci95[1], d.b_err),
                      number_cell(d.chi2_dof, 3), count_cell(d.n_cases), count_cell(d.n_points)});
  }
  return t;
}

DataTable derivative_table(const std::string& main_method, const FitResult& main,
                           const std::vector<std::pair<std::string, FitResult>>& methods) {
  DataTable t;
  std::vector<std::pair<std::string, const FitResult*>> all = {{main_method, &main}};
  for (const auto& [m, f] : methods)
    if (m != main_method) all.emplace_back(m, &f);
  double lo = main.b, hi = main.b;
  for (const auto& [m, f] : all) {
    lo = std::min(lo, f->b);
    hi = std::max(hi, f->b);
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "systematic (half the spread over %zu methods) %s, statistical %s",
                all.size(), cell((hi - lo) / 2, 2).c_str(), cell(main.b_err, 2).c_str());
  t.caption = "b by shear-rate derivative method (rodflow analyze --derivative), S definition " +
              main.order_parameter + ": " + buf;
  t.columns = {text_column("derivative", "shear-rate derivative method: inslice, central or spline"),
               csv_only(number_column("", "main", "1", "1 for the main fit's method")),
               value_error_column("b ± err (stat.)", "b", "1", "collapse exponent with its statistical error"),
               interval_column("95% CI", "b_ci95", "1", "95% interval of b"),
               number_column("b - b_main", "b_minus_main", "1", "b minus the main fit's b"),
               number_column("chi2/dof", "chi2_dof", "1", "chi-square per degree of freedom"),
               number_column("points", "points", "1", "slices in the fit")};
  for (const auto& [m, f] : all) {
    const bool is_main = f == &main;
    Cell name = text_cell(m);
    if (is_main) name.text += " (main)";
    t.rows.push_back({name, count_cell(is_main), value_error_cell(f->b, f->b_err), interval_cell(f->ci95[0], f->ci95[1], f->b_err),
                      is_main ? custom_cell("0", {0.0}) : number_cell(f->b - main.b, 3), number_cell(f->chi2_dof, 3),
                      count_cell(f->n_points)});
  }
  return t;
}

DataTable relations_table(const FitResult& fit) {
  DataTable t;
  t.caption = "Relations evaluated on the fit's slices (no fitted parameter except b in eq2): chi2/dof of "
              "omega - pred gdot, collapse rms of omega/(pred gdot) - 1, spread of the case means";
  t.columns = {text_column("relation", "spheres, eq2 (paper Eq. 2), jeffery or talbot"),
               number_column("cases", "cases", "1", "cases evaluated"),
               number_column("points", "points", "1", "slices evaluated"),
               number_column("chi2/dof", "chi2_dof", "1", "chi-square per degree of freedom of omega - pred gdot"),
               number_column("collapse rms", "collapse_rms", "1", "rms of omega/(pred gdot) - 1"),
               number_column("case spread", "case_spread", "1", "spread of the case means of omega/(pred gdot)"),
               text_column("note", "why a relation is not available, or what it covers")};
  for (const RelationFit& r : fit.relations) {
    if (!r.available) {
      t.rows.push_back({text_cell(r.name), count_cell(0), count_cell(0), custom_cell("n/a", {kNaN}),
                        custom_cell("n/a", {kNaN}), custom_cell("n/a", {kNaN}),
                        text_cell(r.note.empty() ? "not available" : r.note)});
      continue;
    }
    t.rows.push_back({text_cell(r.name), count_cell(r.n_cases), count_cell(r.n_points), number_cell(r.chi2_dof, 3),
                      number_cell(r.collapse_rms, 3), number_cell(r.case_spread, 3), Cell{r.note, {r.note}}});
  }
  return t;
}

}  // namespace rodflow::report
