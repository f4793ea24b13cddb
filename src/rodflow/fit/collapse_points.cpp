// The slices the collapse fit uses (collapse_fit.h): the flags (kinematic_ok, orientation_ok,
// steady_ok), finite values, gdot > 0, 0 <= S <= 1 and the log residual's domain; spheres take
// S = 0 and are flagged.
#include <cmath>

#include "rodflow/fit/collapse_fit.h"

namespace rodflow::fit {

ModelSettings model_settings(const CollapseFitOptions& o) {
  ModelSettings m;
  m.form = CollapseForm::kPower;
  m.residual = o.residual;
  m.loss = o.loss;
  m.loss_scale = o.loss_scale;
  m.min_q = o.min_b;
  m.max_q = o.max_b;
  m.max_reweighting_iterations = o.max_reweighting_iterations;
  m.reweighting_tolerance = o.reweighting_tolerance;
  m.solver = o.solver;
  return m;
}

std::vector<CollapsePoint> collapse_points(const std::vector<CaseProfile>& cases, const CollapseFitOptions& o,
                                           int* excluded, std::vector<std::string>* notes, int* drifting) {
  constexpr double kNaN = CaseProfile::kUnknown;
  std::vector<CollapsePoint> points;
  int dropped = 0, unsteady = 0, untested = 0;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const CaseProfile& c = cases[ci];
    const bool sphere = o.spheres_have_zero_order && c.aspect_ratio == 1.0;
    CaseProfile::OrderColumns cols{};
    if (!sphere) {
      cols = c.order_columns(o.order_parameter, o.allow_unlabelled_S);
      if (cols.assumed && notes)
        notes->push_back(c.source + ": S of unstated definition taken as " + to_string(o.order_parameter));
    }
    auto at = [](const std::vector<double>* v, std::size_t i) { return v && !v->empty() ? (*v)[i] : kNaN; };
    for (std::size_t i = 0; i < c.size(); ++i) {
      CollapsePoint p;
      p.case_index = static_cast<int>(ci);
      p.slice = static_cast<int>(i);
      p.sphere = sphere;
      p.gdot = c.gdot[i];
      p.omega = c.omega_paper[i];
      p.S = sphere ? 0.0 : at(cols.value, i);
      const double serr = sphere ? 0.0 : at(cols.error, i);
      p.S_err = std::isfinite(serr) ? serr : 0.0;
      const double gerr = c.gdot_err.empty() ? kNaN : c.gdot_err[i];
      p.gdot_err = std::isfinite(gerr) ? gerr : 0.0;
      p.omega_err = c.omega_err.empty() ? kNaN : c.omega_err[i];
      bool keep = c.kinematic(i) && (!o.require_orientation_ok || sphere || c.oriented(i));
      keep = keep && std::isfinite(p.gdot) && std::isfinite(p.omega) && std::isfinite(p.S);
      keep = keep && p.gdot > 0 && p.S >= 0 && p.S <= 1;
      if (o.residual == ResidualKind::kLog) keep = keep && p.omega < 0 && p.S < 1;
      const bool steady = o.keep_drifting || c.steady(i);
      if (keep && !steady) ++unsteady;
      if (keep && steady && !sphere && !c.steady_ok.empty() && !c.drift_tested(i)) ++untested;
      if (keep && steady)
        points.push_back(p);
      else
        ++dropped;
    }
  }
  if (excluded) *excluded = dropped;
  if (drifting) *drifting = unsteady;
  if (untested > 0 && notes)
    notes->push_back(std::to_string(untested) + " slice(s) used could not be drift-tested (a window half with too "
                     "few blocks, or gdot not resolved from 0): their steadiness rests on the strain criterion alone");
  return points;
}

}  // namespace rodflow::fit
