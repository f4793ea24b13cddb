// The slope k of omega_paper = -k gdot (rotation_slope.h).
#include "rodflow/analysis/rotation_slope.h"

#include <cmath>
#include <limits>

#include "rodflow/stats/line_through_origin.h"

namespace rodflow::analysis {

void fit_rotation_slope(const Profiles& P, GlobalResult* global, CaseSetup* setup) {
  const std::size_t n = P.kinematic_ok.size();
  bool weighted = true;
  for (std::size_t k = 0; k < n; ++k)
    if (P.kinematic_ok[k] && !(P.omega_err[k] > 0.0 && std::isfinite(P.omega_err[k]))) weighted = false;
  std::vector<double> gdot, omega, w;
  for (std::size_t k = 0; k < n; ++k) {
    if (!P.kinematic_ok[k] || !std::isfinite(P.omega_paper[k])) continue;
    gdot.push_back(P.gdot[k]);
    omega.push_back(P.omega_paper[k]);
    w.push_back(weighted ? 1.0 / (P.omega_err[k] * P.omega_err[k]) : 1.0);
  }
  const stats::LineThroughOriginFit fit = stats::fit_line_through_origin(gdot, omega, w, weighted);
  GlobalResult& G = *global;
  if (fit.ok) {
    G.k = -fit.slope;
    G.k_err = fit.slope_err;
    G.k_chi2_dof = fit.chi2_dof;
  } else {
    G.k = G.k_err = G.k_chi2_dof = std::numeric_limits<double>::quiet_NaN();
    setup->notices.push_back("no kinematic_ok slice: k is undefined");
  }
}

}  // namespace rodflow::analysis
