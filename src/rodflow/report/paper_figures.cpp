#include "rodflow/report/paper_figures.h"

#include <algorithm>
#include <cmath>

namespace rodflow::report {
namespace {

std::string label(const ReportCase& c) { return c.name + " (R = " + format_value(c.analysis.result.global.aspect_ratio, 3) + ")"; }

// The slices of a profile with data (n > 0 and a finite value).
Series profile_series(const ReportCase& c, const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>* err, SeriesStyle style, const std::string& title) {
  Series s;
  s.title = title;
  s.style = style;
  const analysis::Profiles& p = c.analysis.result.profiles;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!(p.n[k] > 0) || !std::isfinite(x[k]) || !std::isfinite(y[k])) continue;
    s.x.push_back(x[k]);
    s.y.push_back(y[k]);
    if (err) s.y_err.push_back((*err)[k]);
  }
  return s;
}

Figure velocity_figure(const std::vector<ReportCase>& cases) {
  Figure f;
  f.name = "fig2_velocity";
  f.title = "Velocity profiles (paper Fig. 2)";
  f.x_label = "z [d]";
  f.y_label = "v_x [sqrt(g d)]";
  for (const auto& c : cases) {
    const auto& p = c.analysis.result.profiles;
    f.series.push_back(profile_series(c, p.z, p.v, &p.v_err, SeriesStyle::kErrorBars, label(c)));
  }
  return f;
}

Figure omega_figure(const std::vector<ReportCase>& cases) {
  Figure f;
  f.name = "fig2_omega";
  f.title = "Rotation rate omega_paper(z) and -gdot/2 (spheres) (paper Fig. 2)";
  f.x_label = "z [d]";
  f.y_label = "omega_paper [sqrt(g/d)]";
  for (const auto& c : cases) {
    const auto& p = c.analysis.result.profiles;
    f.series.push_back(profile_series(c, p.z, p.omega_paper, &p.omega_err, SeriesStyle::kErrorBars, label(c)));
    std::vector<double> half(p.gdot.size());
    for (std::size_t k = 0; k < half.size(); ++k) half[k] = -p.gdot[k] / 2;
    f.series.push_back(profile_series(c, p.z, half, nullptr, SeriesStyle::kLines, c.name + ": -gdot/2"));
  }
  return f;
}

Figure pdf_figure(const std::vector<ReportCase>& cases) {
  Figure f;
  f.name = "fig3_pdf_theta";
  f.title = "Orientation distribution pdf(theta) (paper Fig. 3a)";
  f.x_label = "theta [deg]";
  f.y_label = "pdf(theta) [1/deg]";
  for (const auto& c : cases) {
    const auto& o = c.analysis.result.orientation;
    Series s{label(c), o.theta_centres, o.pdf, o.pdf_err, SeriesStyle::kErrorBars};
    if (s.y_err.size() != s.y.size()) s.y_err.clear(), s.style = SeriesStyle::kLinesPoints;
    f.series.push_back(std::move(s));
  }
  return f;
}

Figure omega_theta_figure(const std::vector<ReportCase>& cases) {
  Figure f;
  f.name = "fig3_omega_theta";
  f.title = "omega_theta(theta) = <omega_paper/gdot> and Jeffery's curve (paper Fig. 3b)";
  f.x_label = "theta [deg]";
  f.y_label = "omega / gdot";
  std::vector<double> curves;  // one Jeffery curve per distinct R
  for (const auto& c : cases) {
    const auto& o = c.analysis.result.orientation;
    Series s{label(c), o.theta_centres, o.omega_theta, o.omega_theta_err, SeriesStyle::kErrorBars};
    if (s.y_err.size() != s.y.size()) s.y_err.clear(), s.style = SeriesStyle::kLinesPoints;
    f.series.push_back(std::move(s));
    const double R = c.analysis.result.global.aspect_ratio;
    if (std::any_of(curves.begin(), curves.end(), [R](double r) { return std::abs(r - R) < 1e-9; })) continue;
    curves.push_back(R);
    f.series.push_back({"Jeffery, R = " + format_value(R, 3), o.theta_centres, o.jeffery, {}, SeriesStyle::kLines});
  }
  return f;
}

std::vector<Figure> collapse_figures(const std::vector<ReportCase>& cases, const FitResult& fit) {
  Figure lin;
  lin.name = "fig4_collapse";
  lin.title = "Collapse omega_paper/alpha, alpha = 1 - S^b, b = " + format_value(fit.b, 3) + " (paper Fig. 4)";
  lin.x_label = "gdot [sqrt(g/d)]";
  lin.y_label = "omega_paper / alpha";
  Figure log = lin;
  log.name = "fig4_collapse_log";
  log.title = "|omega_paper/alpha| vs gdot, log-log (paper Fig. 4 inset)";
  log.y_label = "|omega_paper / alpha|";
  log.log_x = log.log_y = true;
  for (const auto& c : cases) {
    const auto& r = c.analysis.result;
    const auto& p = r.profiles;
    const std::vector<bool> used = used_slices(r, fit.order_parameter, fit.require_orientation_ok);
    const std::vector<double>& S = slice_order(p, fit.order_parameter);
    const bool spheres = std::abs(r.global.aspect_ratio - 1.0) < 1e-9;
    Series s{label(c), {}, {}, {}, SeriesStyle::kPoints};
    Series a = s;
    for (std::size_t k = 0; k < used.size(); ++k) {
      if (!used[k]) continue;
      const double alpha = spheres ? 1.0 : 1.0 - std::pow(S[k], fit.b);
      if (!(alpha > 0)) continue;
      s.x.push_back(p.gdot[k]);
      s.y.push_back(p.omega_paper[k] / alpha);
      a.x.push_back(p.gdot[k]);
      a.y.push_back(std::abs(p.omega_paper[k] / alpha));
    }
    lin.series.push_back(std::move(s));
    log.series.push_back(std::move(a));
  }
  lin.functions.push_back({"-0.5*x", "-gdot/2"});
  log.functions.push_back({"0.5*x", "gdot/2"});
  return {lin, log};
}

Figure order_vs_R_figure(const std::vector<ReportCase>& cases, const FitResult& fit) {
  Figure f;
  f.name = "fig3a_inset_S_phi";
  f.title = "S (" + fit.order_parameter + ") and phi vs aspect ratio (paper Fig. 3a inset)";
  f.x_label = "R";
  f.y_label = "S, phi";
  std::vector<std::size_t> order(cases.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cases[a].analysis.result.global.aspect_ratio < cases[b].analysis.result.global.aspect_ratio;
  });
  Series S{"S", {}, {}, {}, SeriesStyle::kErrorBars}, phi{"phi", {}, {}, {}, SeriesStyle::kPoints};
  for (std::size_t i : order) {
    const CaseRow row = case_row(cases[i], fit.order_parameter, fit.require_orientation_ok);
    S.x.push_back(row.R);
    S.y.push_back(row.S);
    S.y_err.push_back(row.S_err);
    phi.x.push_back(row.R);
    phi.y.push_back(row.phi);
  }
  f.series = {S, phi};
  return f;
}

Figure transient_figure(const std::vector<ReportCase>& cases) {
  Figure f;
  f.name = "fig5a_inset_S_strain";
  f.title = "Order parameter S of the bulk vs global strain (paper Fig. 5a inset)";
  f.x_label = "gamma_g";
  f.y_label = "S";
  for (const auto& c : cases) {
    const auto& t = c.analysis.result.transient;
    f.series.push_back({label(c), t.gamma_g, t.S, {}, SeriesStyle::kLines});
  }
  return f;
}

}  // namespace

std::vector<Figure> paper_figures(const std::vector<ReportCase>& cases, const FitResult& fit) {
  std::vector<Figure> out = {velocity_figure(cases), omega_figure(cases), pdf_figure(cases),
                             omega_theta_figure(cases)};
  for (Figure& f : collapse_figures(cases, fit)) out.push_back(std::move(f));
  out.push_back(order_vs_R_figure(cases, fit));
  out.push_back(transient_figure(cases));
  return out;
}

}  // namespace rodflow::report
