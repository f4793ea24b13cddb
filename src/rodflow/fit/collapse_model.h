// The collapse model and its Ceres solve, shared by the collapse fit of b (collapse_fit.h) and
// the comparison of functional forms (functional_forms.h). One hampering law alpha(S; q) with one
// parameter q, omega_paper = -(alpha/2) gdot (the paper's Eq. 2 when alpha = 1 - S^q, q = b):
//   power       alpha = 1 - S^q        (0^q = 0)
//   complement  alpha = (1 - S)^q
//   linear      alpha = 1 - q S
// Residuals (ResidualKind), m = -alpha gdot / 2:
//   absolute  r = (omega - m) / sigma
//   relative  r = (omega - m) / (gdot / 2)     (slice errors unused)
//   log       r = (ln(-omega) - ln(-m)) / sigma_ln
// with the effective variance of each slice propagated through the model (Orear, Am. J. Phys. 50
// (1982) 912):  sigma^2 = omega_err^2 + (dm/dS S_err)^2 + (dm/dgdot gdot_err)^2,
// dm/dS = -(dalpha/dS) gdot / 2, dm/dgdot = -alpha / 2, and sigma_ln^2 = (omega_err/omega)^2 +
// ((dm/dS S_err)^2 + (dm/dgdot gdot_err)^2) / m^2. sigma depends on q: it is held fixed during
// each Ceres solve and re-evaluated between solves until q changes by less than the tolerance
// (letting autodiff see sigma(q) would reward a q that inflates the errors). Unweighted fits
// (some slice without omega_err) use sigma = 1.
#pragma once
#include <limits>
#include <string>
#include <vector>

#include "rodflow/fit/least_squares.h"
#include "rodflow/fit/types.h"

namespace rodflow::fit {

struct CollapsePoint;

struct ModelSettings {
  CollapseForm form = CollapseForm::kPower;
  ResidualKind residual = ResidualKind::kAbsolute;
  LossKind loss = LossKind::kNone;
  double loss_scale = 1.0;
  double min_q = 1e-3, max_q = 100;  // bounds keep the model defined and finite
  int max_reweighting_iterations = 30;
  double reweighting_tolerance = 1e-10;  // relative change of q
  SolverSettings solver;
};

// alpha(S; q) and dalpha/dS for the form.
double hampering(CollapseForm form, double S, double q);
double hampering_slope(CollapseForm form, double S, double q);

// The slice's sigma at q (see above; 1 when unweighted or relative) and its residual r(q).
double slice_sigma(const CollapsePoint& p, double q, const ModelSettings& m, bool weighted);
double slice_residual(const CollapsePoint& p, double q, double sigma, const ModelSettings& m);

struct CollapseSolve {
  bool ok = false;  // converged, finite, not stuck at a bound
  double q = std::numeric_limits<double>::quiet_NaN();
  int reweighting_iterations = 0;
  LeastSquaresSummary last;   // the last Ceres solve (covariance of q, chi2 without the loss)
  std::vector<double> sigma;  // per used point, at the final q
};

// Fits q over points[use[k]], reweighting sigma between Ceres solves, from start_q.
CollapseSolve solve_collapse(const std::vector<CollapsePoint>& points, const std::vector<int>& use,
                             const ModelSettings& m, bool weighted, double start_q);

}  // namespace rodflow::fit
