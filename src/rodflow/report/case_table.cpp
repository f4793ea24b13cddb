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
std::string cell_err(double v, double e) { return std::isfinite(v) ? format_with_error(v, e) : "–"; }
// "1.25–2.79": the interval to the decimal place format_with_error gives the value for this error.
std::string interval(const std::array<double, 2>& ci, double err) {
  if (!std::isfinite(ci[0]) || !std::isfinite(ci[1])) return "–";
  if (!std::isfinite(err) || err <= 0) return format_value(ci[0]) + "–" + format_value(ci[1]);
  const int decimals = std::max(0, 1 - static_cast<int>(std::floor(std::log10(err))));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f–%.*f", decimals, ci[0], decimals, ci[1]);
  return buf;
}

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

Table case_table(const std::vector<CaseRow>& rows, const std::string& definition) {
  Table t;
  t.caption = "Cases: S (" + definition +
              ") and theta_bar over the orientation_ok slices, phi averaged over the slices used, k of "
              "omega_paper = -k gdot (paper Eq. 2, alpha = 2k)";
  t.header = {"case", "group", "replica", "seed", "scene", "R", "mu_p", "mu_w", "L_y", "M_tilde", "V_tilde",
              "psi [deg]", "S ± err", "theta_bar [deg]", "phi", "k ± err", "alpha = 2k", "slices used"};
  for (const CaseRow& r : rows) {
    std::string k = cell_err(r.k, r.k_err);
    if (r.k_source != "fit" && k != "–") k += " (analysis)";
    t.rows.push_back({r.name, r.group, r.replica > 0 ? std::to_string(r.replica) : "–",
                      std::isfinite(r.seed) ? format_value(r.seed, 17) : "–", r.kind.empty() ? "–" : r.kind, cell(r.R), cell(r.mu_p), cell(r.mu_w), cell(r.ly),
                      cell(r.m_tilde), cell(r.v_tilde), cell(r.psi_deg), cell_err(r.S, r.S_err), cell(r.theta_bar, 3),
                      cell(r.phi, 3), k, cell_err(r.alpha, r.alpha_err),
                      std::to_string(r.slices_used) + "/" + std::to_string(r.slices_total)});
  }
  return t;
}

Table definition_table(const FitResult& fit) {
  Table t;
  t.caption = "Collapse exponent b of alpha = 1 - S^b (paper Eq. 2) for each S definition; " + fit.order_parameter +
              " is the fit's choice (first row); 95% interval: " + (fit.ci_method.empty() ? "?" : fit.ci_method);
  t.header = {"S definition", "b ± err", "95% CI", "chi2/dof", "cases", "points"};
  for (const DefinitionFit& d : fit.by_definition) {
    if (!d.ok) {
      t.rows.push_back({d.definition, "fit failed", "–", "–", std::to_string(d.n_cases), std::to_string(d.n_points)});
      continue;
    }
    t.rows.push_back({d.definition + (d.definition == fit.order_parameter ? " (chosen)" : ""),
                      cell_err(d.b, d.b_err), interval(d.ci95, d.b_err), cell(d.chi2_dof, 3), std::to_string(d.n_cases),
                      std::to_string(d.n_points)});
  }
  return t;
}

Table derivative_table(const std::string& main_method, const FitResult& main,
                       const std::vector<std::pair<std::string, FitResult>>& methods) {
  Table t;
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
  t.header = {"derivative", "b ± err (stat.)", "95% CI", "b - b_main", "chi2/dof", "points"};
  for (const auto& [m, f] : all)
    t.rows.push_back({m + (f == &main ? " (main)" : ""), cell_err(f->b, f->b_err), interval(f->ci95, f->b_err),
                      f == &main ? "0" : cell(f->b - main.b, 3), cell(f->chi2_dof, 3), std::to_string(f->n_points)});
  return t;
}

Table relations_table(const FitResult& fit) {
  Table t;
  t.caption = "Relations evaluated on the fit's slices (no fitted parameter except b in eq2): chi2/dof of "
              "omega - pred gdot, collapse rms of omega/(pred gdot) - 1, spread of the case means";
  t.header = {"relation", "cases", "points", "chi2/dof", "collapse rms", "case spread", "note"};
  for (const RelationFit& r : fit.relations) {
    if (!r.available) {
      t.rows.push_back({r.name, "0", "0", "n/a", "n/a", "n/a", r.note.empty() ? "not available" : r.note});
      continue;
    }
    t.rows.push_back({r.name, std::to_string(r.n_cases), std::to_string(r.n_points), cell(r.chi2_dof, 3),
                      cell(r.collapse_rms, 3), cell(r.case_spread, 3), r.note});
  }
  return t;
}

}  // namespace rodflow::report
