// The three hampering laws fitted on the same slices and compared by AIC (functional_forms.h).
#include "rodflow/fit/functional_forms.h"

#include <algorithm>
#include <cmath>

#include "rodflow/fit/collapse_fit.h"

namespace rodflow::fit {
namespace {

double starting_value(CollapseForm form) {
  switch (form) {
    case CollapseForm::kPower: return 2.6;  // the paper's b
    case CollapseForm::kComplement: return 1.0;
    case CollapseForm::kLinear: return 0.5;
  }
  return 1.0;
}

}  // namespace

const char* form_parameter(CollapseForm form) {
  switch (form) {
    case CollapseForm::kPower: return "b";
    case CollapseForm::kComplement: return "p";
    case CollapseForm::kLinear: return "c";
  }
  return "?";
}

const char* form_formula(CollapseForm form) {
  switch (form) {
    case CollapseForm::kPower: return "1 - S^b";
    case CollapseForm::kComplement: return "(1 - S)^p";
    case CollapseForm::kLinear: return "1 - c S";
  }
  return "?";
}

FormComparison compare_forms(const std::vector<CollapsePoint>& points, const std::vector<int>& use,
                             const ModelSettings& base, bool weighted) {
  constexpr int kParameters = 1;
  FormComparison out;
  double best_aic = std::numeric_limits<double>::infinity();
  for (CollapseForm form : kAllCollapseForms) {
    ModelSettings m = base;
    m.form = form;
    FormFit f;
    f.form = form;
    f.n_points = static_cast<int>(use.size());
    f.dof = f.n_points - kParameters;
    if (f.dof < 1) {
      f.message = "fewer than two slices";
      out.forms.push_back(f);
      continue;
    }
    const double start = std::min(std::max(starting_value(form), m.min_q * 1.01), m.max_q * 0.99);
    const CollapseSolve s = solve_collapse(points, use, m, weighted, start);
    f.message = s.last.message;
    f.q = s.q;
    if (s.ok) {
      f.chi2 = 0;
      for (std::size_t k = 0; k < use.size(); ++k) {
        const double r = slice_residual(points[use[k]], s.q, s.sigma[k], m);
        f.chi2 += r * r;
      }
      f.chi2_dof = f.chi2 / f.dof;
      const bool known = weighted && m.residual != ResidualKind::kRelative;
      if (s.last.covariance_ok)
        f.q_err = std::sqrt(std::max(s.last.covariance(0, 0), 0.0) * (known ? 1.0 : f.chi2_dof));
      f.aic = known ? f.chi2 + 2 * kParameters : f.n_points * std::log(f.chi2 / f.n_points) + 2 * kParameters;
      f.ok = std::isfinite(f.aic);
    } else {
      f.message = "did not converge inside the bounds: " + f.message;
    }
    if (f.ok && f.aic < best_aic) {
      best_aic = f.aic;
      out.preferred = form;
    }
    out.forms.push_back(f);
  }
  double total = 0;
  for (const FormFit& f : out.forms) {
    if (!f.ok) continue;
    total += std::exp(-(f.aic - best_aic) / 2);
    if (f.form != out.preferred && !(f.aic - best_aic >= out.delta_aic_next)) out.delta_aic_next = f.aic - best_aic;
  }
  for (FormFit& f : out.forms)
    f.aic_weight = f.ok ? std::exp(-(f.aic - best_aic) / 2) / total : 0.0;
  return out;
}

}  // namespace rodflow::fit
