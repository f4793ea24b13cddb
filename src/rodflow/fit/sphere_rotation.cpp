// Sphere rotation against -gdot/2 (sphere_rotation.h).
#include "rodflow/fit/sphere_rotation.h"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <cstdio>

#include "rodflow/fit/case_fit.h"
#include "rodflow/fit/collapse_fit.h"
#include "rodflow/stats/bootstrap.h"

namespace rodflow::fit {

double student_t_quantile95(int dof) {
  if (dof < 1) return CaseProfile::kUnknown;
  return gsl_cdf_tdist_Pinv(0.975, static_cast<double>(dof));
}

SphereRotation sphere_rotation(const std::vector<CaseProfile>& cases) {
  SphereRotation s;
  std::vector<double> ks;
  for (const CaseProfile& c : cases) {
    if (c.aspect_ratio != 1.0) continue;
    const CaseFitSummary f = fit_case_slope(c);
    SphereRealisation r{c.name, c.group_name(), c.replica, f.ok, f.n_points, f.ok ? f.k : CaseProfile::kUnknown,
                        f.ok ? f.k_err_scaled : CaseProfile::kUnknown};
    if (r.ok) ks.push_back(r.k);
    s.realisations.push_back(std::move(r));
  }
  s.n_used = static_cast<int>(ks.size());
  if (ks.empty()) return s;
  if (ks.size() == 1) {
    for (const auto& r : s.realisations)
      if (r.ok) {
        s.k = r.k;
        s.k_err = r.k_err;
      }
    s.ci95 = stats::normal_interval95(s.k, s.k_err);
    s.method = "slope";
  } else {
    const double n = static_cast<double>(ks.size());
    double sum = 0, ss = 0;
    for (double k : ks) sum += k;
    s.k = sum / n;
    for (double k : ks) ss += (k - s.k) * (k - s.k);
    s.k_err = std::sqrt(ss / (n - 1) / n);
    const double t = student_t_quantile95(s.n_used - 1);
    s.ci95 = {s.k - t * s.k_err, s.k + t * s.k_err};
    s.method = "mean-t";
  }
  s.pull = s.k_err > 0 ? (s.k - 0.5) / s.k_err : CaseProfile::kUnknown;
  return s;
}

std::string SphereRotation::BriefReport() const {
  if (!available()) return "spheres: none";
  char buf[200];
  const int d = decimals_for(k_err);
  std::snprintf(buf, sizeof buf, "spheres k = %s (95%% CI %.*f–%.*f, %d realisation%s; 1/2 expected)",
                format_value_error(k, k_err).c_str(), d, ci95[0], d, ci95[1], n_used, n_used == 1 ? "" : "s");
  return buf;
}

}  // namespace rodflow::fit
