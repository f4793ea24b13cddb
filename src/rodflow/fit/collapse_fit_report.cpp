// The collapse fit's one-line and full reports (collapse_fit.h) and the value ± error format.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rodflow/fit/collapse_fit.h"

namespace rodflow::fit {

int decimals_for(double error) {
  if (!(error > 0) || !std::isfinite(error)) return 2;
  const int exponent = static_cast<int>(std::floor(std::log10(error)));
  const double leading = error / std::pow(10.0, exponent);
  int d = -exponent + (leading < 3 ? 1 : 0);
  return std::clamp(d, 0, 8);
}

std::string format_value_error(double value, double error) {
  const int d = decimals_for(error);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f ± %.*f", d, value, d, error);
  return buf;
}

namespace {

// "jackknife-t over 12 realisations", "covariance", "fixed".
std::string method_phrase(const CollapseFitSummary& s) {
  if (!s.ci_method) return "?";
  const std::string m = to_string(*s.ci_method);
  if (*s.ci_method == CiMethod::kJackknifeT || *s.ci_method == CiMethod::kBootstrapT)
    return m + " over " + std::to_string(s.n_realisations) + " realisations";
  return m;
}

}  // namespace

std::string CollapseFitSummary::BriefReport() const {
  char buf[320];
  std::string head;
  if (!ok) return "b: fit failed: " + message;
  if (fixed) {
    std::snprintf(buf, sizeof buf, "b = %g (fixed)", b);
    head = buf;
  } else {
    const int d = decimals_for(b_err);
    std::snprintf(buf, sizeof buf, "b = %s (95%% CI %.*f–%.*f, %s)", format_value_error(b, b_err).c_str(), d, ci95[0],
                  d, ci95[1], method_phrase(*this).c_str());
    head = buf;
  }
  std::snprintf(buf, sizeof buf, ", chi2/dof %.2g, %d points in %d realisations of %d cases", chi2_dof, n_points,
                n_realisations, n_groups);
  return head + buf;
}

std::string CollapseFitSummary::FullReport() const {
  std::string out;
  char buf[400];
  std::snprintf(buf, sizeof buf, "collapse fit (paper Eq. 2), S definition %s, residual %s, loss %s%s\n",
                to_string(order_parameter).c_str(), to_string(residual), to_string(loss),
                weighted ? ", weighted" : ", unweighted");
  out += buf;
  out += "  " + BriefReport() + "\n";
  if (ok && !fixed) {
    std::snprintf(buf, sizeof buf,
                  "  b = %.6g; %s: se %.3g, t %.4g on %d dof, interval [%.6g, %.6g], printed error %.3g "
                  "(half-width / 1.96)\n",
                  b, method_phrase(*this).c_str(), b_se, t_quantile, ci_dof, ci95[0], ci95[1], b_err);
    out += buf;
    std::snprintf(buf, sizeof buf,
                  "  diagnostic: Ceres covariance error %.3g (x max(1, sqrt(chi2/dof)) = %.3g), slices taken as "
                  "independent\n",
                  b_err_covariance, b_err_covariance_scaled);
    out += buf;
    if (bootstrap_requested > 0) {
      std::snprintf(buf, sizeof buf, "  bootstrap: %d of %d samples, mean %.6g, sd %.3g\n", bootstrap_used,
                    bootstrap_requested, bootstrap_mean, bootstrap_sd);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "  reweighting iterations %d; Ceres: %s\n", reweighting_iterations, message.c_str());
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "  chi2 %.6g over %d dof; %d slices used (+ %d sphere slices), %d left out (%d drifting)\n",
                chi2, dof, n_points, n_sphere_points, n_excluded, n_drifting);
  out += buf;
  out += "  realisation              points  residual_rms  residual_mean  omega_rms  b_without\n";
  for (const CaseResidual& c : cases) {
    std::snprintf(buf, sizeof buf, "  %-24s %6d  %12.4g  %13.4g  %9.3g  %9.5g\n", c.name.c_str(), c.n_points,
                  c.residual_rms, c.residual_mean, c.omega_rms, c.b_without);
    out += buf;
  }
  out += "  " + spheres.BriefReport() + "\n";
  for (const SphereRealisation& r : spheres.realisations) {
    std::snprintf(buf, sizeof buf, "    %-22s k = %s (%d slices)\n", r.name.c_str(),
                  r.ok ? format_value_error(r.k, r.k_err).c_str() : "n/a", r.points);
    out += buf;
  }
  if (!forms.forms.empty()) {
    std::snprintf(buf, sizeof buf, "  functional forms (same slices, residuals and weights; dAIC to the runner-up %.3g%s):\n",
                  forms.delta_aic_next, forms.decisive() ? "" : ", not decisive");
    out += buf;
    for (const FormFit& f : forms.forms) {
      std::snprintf(buf, sizeof buf, "    alpha = %-10s %s = %-18s chi2 %9.4g  dof %4d  AIC %9.4g  weight %.3g%s\n",
                    form_formula(f.form), form_parameter(f.form),
                    f.ok ? format_value_error(f.q, f.q_err).c_str() : "n/a", f.chi2, f.dof, f.aic, f.aic_weight,
                    forms.preferred == f.form ? "  (preferred)" : "");
      out += buf;
    }
  }
  for (const std::string& n : notes) out += "  note: " + n + "\n";
  return out;
}

}  // namespace rodflow::fit
