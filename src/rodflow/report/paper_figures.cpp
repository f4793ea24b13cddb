#include "rodflow/report/paper_figures.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace rodflow::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSphereTolerance = 1e-9;  // |R - 1| below this: spheres (the fit's rule)
constexpr std::size_t kCurveSamples = 121;
const char* const kModelColour = "#000000";

// Axis labels (gnuplot enhanced text) with the reduced units of docs/conventions.md.
const char* const kHeight = "height z [d]";
const char* const kVelocity = "velocity v_x [√(g d)]";
const char* const kOmega = "rotation rate ω [√(g/d)]";
const char* const kShearRate = "shear rate γ̇ [√(g/d)]";
const char* const kTheta = "orientation θ [°]";
constexpr double kThetaTicStep = 30;  // degrees

bool spheres(const ReportCase& c) { return std::abs(c.analysis.result.global.aspect_ratio - 1.0) < kSphereTolerance; }

std::string r_label(double R) { return "R = " + format_value(R, 3); }

// A case and its realisations, with its style.
struct Group {
  CaseStyle style;
  double R = kNaN;
  std::vector<const ReportCase*> members;
  std::string label() const { return style.group + " (" + r_label(R) + ")"; }
};

std::vector<Group> groups_of(const std::vector<ReportCase>& cases, const std::function<bool(const ReportCase&)>& keep) {
  std::vector<Group> out;
  for (const CaseStyle& s : case_styles(cases)) {
    Group g;
    g.style = s;
    for (const auto& c : cases)
      if (case_group(c) == s.group && keep(c)) g.members.push_back(&c);
    if (g.members.empty()) continue;
    g.R = g.members.front()->analysis.result.global.aspect_ratio;
    out.push_back(std::move(g));
  }
  return out;
}

// A series in the group's style, titled with the case (the plot shows each title once: figure.h).
Series styled(const Group& g, SeriesStyle style) {
  Series s;
  s.title = g.label();
  s.style = style;
  s.colour = g.style.colour;
  s.point_type = g.style.point_type;
  return s;
}

Series key_entry(const std::string& title, SeriesStyle style, int dash_type) {
  Series s;
  s.title = title;
  s.style = style;
  s.colour = kModelColour;
  s.dash_type = dash_type;
  s.key_only = true;
  return s;
}

// y = f(x) at kCurveSamples points over [lo, hi] (logarithmically spaced when log).
Series curve(const std::string& title, const std::function<double(double)>& f, double lo, double hi, int dash_type,
             bool log = false) {
  Series s;
  s.title = title;
  s.style = SeriesStyle::kLines;
  s.colour = kModelColour;
  s.dash_type = dash_type;
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return s;
  for (std::size_t i = 0; i < kCurveSamples; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(kCurveSamples - 1);
    const double x = log ? lo * std::pow(hi / lo, t) : lo + t * (hi - lo);
    s.x.push_back(x);
    s.y.push_back(f(x));
  }
  return s;
}

// The slices of a profile with data (n > 0 and a finite value).
void fill_profile(const ReportCase& c, const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<double>* err, Series* s) {
  const analysis::Profiles& p = c.analysis.result.profiles;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!(p.n[k] > 0) || !std::isfinite(x[k]) || !std::isfinite(y[k])) continue;
    s->x.push_back(x[k]);
    s->y.push_back(y[k]);
    if (err) s->y_err.push_back(k < err->size() ? (*err)[k] : kNaN);
  }
}

// One figure per kCasesPerFigure consecutive groups: fig, fig_2, ... (one figure when they fit).
std::vector<Figure> split(const Figure& base, const std::vector<Group>& groups,
                          const std::function<void(Figure&, const Group&)>& add,
                          const std::vector<Series>& extra = {}) {
  std::vector<Figure> out;
  const std::size_t n = groups.size();
  for (std::size_t first = 0; first < n || (n == 0 && out.empty()); first += kCasesPerFigure) {
    Figure f = base;
    const std::size_t last = std::min(n, first + kCasesPerFigure);
    if (n > kCasesPerFigure) {
      const std::size_t part = first / kCasesPerFigure + 1;
      if (part > 1) f.name += "_" + std::to_string(part);
      f.title += ", cases " + std::to_string(first + 1) + "–" + std::to_string(last) + "/" + std::to_string(n);
    }
    for (std::size_t i = first; i < last; ++i) add(f, groups[i]);
    f.series.insert(f.series.end(), extra.begin(), extra.end());
    out.push_back(std::move(f));
    if (n == 0) break;
  }
  return out;
}

Figure base(const std::string& name, const std::string& title, const std::string& x, const std::string& y) {
  Figure f;
  f.name = name;
  f.title = title;
  f.x_label = x;
  f.y_label = y;
  f.enhanced = true;
  return f;
}

std::vector<Figure> velocity_figures(const std::vector<Group>& groups) {
  return split(base("fig2_velocity", "Velocity profiles (paper Fig. 2)", kHeight, kVelocity), groups,
               [](Figure& f, const Group& g) {
                 for (std::size_t m = 0; m < g.members.size(); ++m) {
                   const auto& p = g.members[m]->analysis.result.profiles;
                   Series s = styled(g, SeriesStyle::kErrorLines);
                   fill_profile(*g.members[m], p.z, p.v, &p.v_err, &s);
                   f.series.push_back(std::move(s));
                 }
               });
}

std::vector<Figure> omega_figures(const std::vector<Group>& groups) {
  return split(
      base("fig2_omega", "Rotation-rate profiles ω(z) (paper Fig. 2)", kHeight, kOmega), groups,
      [](Figure& f, const Group& g) {
        for (std::size_t m = 0; m < g.members.size(); ++m) {
          const auto& p = g.members[m]->analysis.result.profiles;
          Series s = styled(g, SeriesStyle::kErrorLines);
          fill_profile(*g.members[m], p.z, p.omega_paper, &p.omega_err, &s);
          f.series.push_back(std::move(s));
          std::vector<double> half(p.gdot.size());
          for (std::size_t k = 0; k < half.size(); ++k) half[k] = -p.gdot[k] / 2;
          Series h = styled(g, SeriesStyle::kLines);
          h.title.clear();
          h.dash_type = 2;
          fill_profile(*g.members[m], p.z, half, nullptr, &h);
          f.series.push_back(std::move(h));
        }
      },
      {key_entry("dashed: −γ̇/2 (spheres)", SeriesStyle::kLines, 2)});
}

// One member's curve over the orientation bins: with error bars when it has one per bin.
Series theta_series(const Group& g, const std::vector<double>& theta, const std::vector<double>& y,
                    const std::vector<double>& y_err) {
  Series s = styled(g, SeriesStyle::kErrorLines);
  s.x = theta;
  s.y = y;
  if (y_err.size() == y.size()) s.y_err = y_err;
  else s.style = SeriesStyle::kLinesPoints;
  return s;
}

std::vector<Figure> pdf_figures(const std::vector<Group>& groups) {
  Figure fig = base("fig3_pdf_theta", "Orientation distribution pdf(θ) (paper Fig. 3a)", kTheta, "pdf(θ) [1/°]");
  fig.x_tic_step = kThetaTicStep;
  return split(fig, groups,
               [](Figure& f, const Group& g) {
                 for (std::size_t m = 0; m < g.members.size(); ++m) {
                   const auto& o = g.members[m]->analysis.result.orientation;
                   f.series.push_back(theta_series(g, o.theta_centres, o.pdf, o.pdf_err));
                 }
               });
}

std::vector<Figure> omega_theta_figures(const std::vector<Group>& groups) {
  Figure fig = base("fig3_omega_theta",
                    "Rotation rate by orientation ω_θ(θ)/γ̇ (paper Fig. 3b)", kTheta, "ω_θ / γ̇");
  fig.x_tic_step = kThetaTicStep;
  return split(
      fig, groups,
      [](Figure& f, const Group& g) {
        // Data before every case's Jeffery curve, so that the curves are drawn on top.
        const auto curves = std::find_if(f.series.begin(), f.series.end(),
                                         [](const Series& s) { return s.style == SeriesStyle::kLines; });
        std::vector<Series> data;
        for (std::size_t m = 0; m < g.members.size(); ++m) {
          const auto& o = g.members[m]->analysis.result.orientation;
          data.push_back(theta_series(g, o.theta_centres, o.omega_theta, o.omega_theta_err));
        }
        f.series.insert(curves, data.begin(), data.end());
        const auto& o = g.members.front()->analysis.result.orientation;
        Series j = styled(g, SeriesStyle::kLines);
        j.title.clear();
        j.dash_type = 2;
        j.x = o.theta_centres;
        j.y = o.jeffery;
        f.series.push_back(std::move(j));
      },
      {key_entry("dashed: Jeffery, each case's R", SeriesStyle::kLines, 2)});
}

// The slices the collapse fit used (case_table.h used_slices, less the drifting ones unless the
// fit kept them: the fit's own rule, fit/collapse_points.cpp).
std::vector<bool> fit_slices(const ReportCase& c, const FitResult& fit) {
  const auto& p = c.analysis.result.profiles;
  std::vector<bool> used = used_slices(c.analysis.result, fit.order_parameter, fit.require_orientation_ok);
  for (std::size_t k = 0; k < used.size(); ++k) {
    const bool tested = k < p.drift_tested.size() && p.drift_tested[k] != 0;
    const bool steady = k >= p.steady_ok.size() || p.steady_ok[k] != 0 || !tested;
    if (!fit.keep_drifting && !steady) used[k] = false;
  }
  return used;
}

std::string b_text(const FitResult& fit) { return format_with_error(fit.b, fit.b_err); }

std::vector<Figure> collapse_figures(const std::vector<ReportCase>& cases, const FitResult& fit) {
  const bool any_in_fit = std::any_of(cases.begin(), cases.end(), [](const ReportCase& c) { return c.fit; });
  const auto groups = groups_of(cases, [&](const ReportCase& c) { return !any_in_fit || c.fit; });
  Figure alpha_s = base("", "", "order parameter S", "α = −2ω/γ̇");
  alpha_s.key = KeyPlace::kBottomLeft;
  Figure lin = base("", "", kShearRate, "ω / α [√(g/d)]");
  Figure log = base("fig4_collapse_log",
                    "|ω/α| against γ̇, α = 1 − S^b with b = " + b_text(fit) + " (paper Fig. 4 inset)", kShearRate,
                    "|ω / α| [√(g/d)]");
  log.log_x = log.log_y = true;
  double gdot_lo = std::numeric_limits<double>::infinity(), gdot_hi = 0;
  for (const Group& g : groups) {
    for (std::size_t m = 0; m < g.members.size(); ++m) {
      const ReportCase& c = *g.members[m];
      const auto& p = c.analysis.result.profiles;
      const std::vector<bool> used = fit_slices(c, fit);
      const std::vector<double>& S = slice_order(p, fit.order_parameter);
      const std::vector<double>& S_err = fit.order_parameter == "planar" ? p.S_planar_err
                                         : fit.order_parameter == "director3d" ? p.S_director3d_err
                                                                               : p.S_qtensor_err;
      const bool sphere = spheres(c);
      Series a = styled(g, SeriesStyle::kErrorBars), l = a, lg = a;
      for (std::size_t k = 0; k < used.size(); ++k) {
        if (!used[k]) continue;
        const double s = sphere ? 0.0 : S[k], s_err = sphere ? 0.0 : (k < S_err.size() ? S_err[k] : kNaN);
        const double w = p.omega_paper[k], w_err = p.omega_err[k], gd = p.gdot[k], gd_err = p.gdot_err[k];
        const double alpha = sphere ? 1.0 : 1.0 - std::pow(s, fit.b);
        const double alpha_err = sphere ? 0.0 : fit.b * std::pow(s, fit.b - 1) * (std::isfinite(s_err) ? s_err : 0.0);
        // alpha of the slice itself, omega = -(alpha/2) gdot, and its error.
        a.x.push_back(s);
        a.x_err.push_back(s_err);
        a.y.push_back(-2 * w / gd);
        a.y_err.push_back(2 * std::hypot(w_err / gd, w * gd_err / (gd * gd)));
        if (!(alpha > 0)) continue;
        const double y_err = std::hypot(w_err / alpha, w * alpha_err / (alpha * alpha));
        for (Series* t : {&l, &lg}) {
          t->x.push_back(gd);
          t->x_err.push_back(gd_err);
          t->y_err.push_back(y_err);
        }
        l.y.push_back(w / alpha);
        lg.y.push_back(std::abs(w / alpha));
        gdot_lo = std::min(gdot_lo, gd);
        gdot_hi = std::max(gdot_hi, gd);
      }
      a.title.clear();  // the cases' legend is the right panel's
      alpha_s.series.push_back(std::move(a));
      lin.series.push_back(std::move(l));
      log.series.push_back(std::move(lg));
    }
  }
  const double b = fit.b;
  alpha_s.series.push_back(curve("paper: α = 1 − S^{" + format_value(kPaperB, 3) + "}",
                                 [](double s) { return 1 - std::pow(s, kPaperB); }, 0.0, 1.0, 2));
  alpha_s.series.push_back(curve("this run: α = 1 − S^{" + format_value(b, 3) + "}",
                                 [b](double s) { return 1 - std::pow(s, b); }, 0.0, 1.0, 1));
  for (std::size_t i = alpha_s.series.size() - 2; i < alpha_s.series.size(); ++i) alpha_s.series[i].enhanced_title = true;
  lin.series.push_back(curve("−γ̇/2", [](double g) { return -g / 2; }, 0.0, gdot_hi, 2));
  log.series.push_back(curve("γ̇/2", [](double g) { return g / 2; }, gdot_lo, gdot_hi, 2, true));
  Figure collapse;
  collapse.name = "fig4_collapse";
  collapse.title = "Collapse: α = 1 − S^b with b = " + b_text(fit) + " (paper: b = " + format_value(kPaperB, 3) +
                   ") (paper Fig. 4)";
  collapse.enhanced = true;
  collapse.panels = {alpha_s, lin};
  return {collapse, log};
}

std::vector<Figure> order_vs_R_figures(const std::vector<ReportCase>& cases, const FitResult& fit) {
  const auto groups = groups_of(cases, [](const ReportCase&) { return true; });
  Figure S = base("", "", "aspect ratio R", "order parameter S (" + fit.order_parameter + ")");
  S.key = KeyPlace::kNone;
  Figure phi = base("", "", "aspect ratio R", "solid fraction φ");
  for (const Group& g : groups)
    for (std::size_t m = 0; m < g.members.size(); ++m) {
      const CaseRow row = case_row(*g.members[m], fit.order_parameter, fit.require_orientation_ok);
      Series s = styled(g, SeriesStyle::kErrorBars), f = s;
      s.x = {row.R};
      s.y = {row.S};
      s.y_err = {row.S_err};
      f.x = {row.R};
      f.y = {row.phi};
      f.y_err = {row.phi_err};
      S.series.push_back(std::move(s));
      phi.series.push_back(std::move(f));
    }
  Figure out;
  out.name = "fig3a_inset_S_phi";
  out.title = "Order parameter S and solid fraction φ against R (paper Fig. 3a inset)";
  out.enhanced = true;
  out.panels = {S, phi};
  return {out};
}

std::vector<Figure> transient_figures(const std::vector<Group>& groups) {
  return split(base("fig5a_inset_S_strain", "S of the bulk against the global strain (paper Fig. 5a inset)",
                    "global strain γ_g = V t / L_z", "order parameter S"),
               groups, [](Figure& f, const Group& g) {
                 for (std::size_t m = 0; m < g.members.size(); ++m) {
                   const auto& t = g.members[m]->analysis.result.transient;
                   Series s = styled(g, SeriesStyle::kLines);
                   s.x = t.gamma_g;
                   s.y = t.S;
                   f.series.push_back(std::move(s));
                 }
               });
}

}  // namespace

std::string case_group(const ReportCase& c) {
  const std::string& g = c.analysis.result.options.group;
  return g.empty() ? c.name : g;
}

std::vector<CaseStyle> case_styles(const std::vector<ReportCase>& cases) {
  std::vector<CaseStyle> out;
  for (const auto& c : cases) {
    const std::string g = case_group(c);
    if (std::any_of(out.begin(), out.end(), [&](const CaseStyle& s) { return s.group == g; })) continue;
    CaseStyle s;
    s.group = g;
    s.index = out.size();
    s.colour = kPalette[s.index % kPalette.size()];
    s.point_type = kPointTypes[(s.index / kPalette.size()) % kPointTypes.size()];
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Figure> paper_figures(const std::vector<ReportCase>& cases, const FitResult& fit) {
  const auto all = groups_of(cases, [](const ReportCase&) { return true; });
  std::vector<Figure> out;
  for (auto* make : {&velocity_figures, &omega_figures, &pdf_figures, &omega_theta_figures})
    for (Figure& f : (*make)(all)) out.push_back(std::move(f));
  for (Figure& f : collapse_figures(cases, fit)) out.push_back(std::move(f));
  for (Figure& f : order_vs_R_figures(cases, fit)) out.push_back(std::move(f));
  for (Figure& f : transient_figures(all)) out.push_back(std::move(f));
  return out;
}

}  // namespace rodflow::report
