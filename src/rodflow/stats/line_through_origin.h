// Weighted least-squares line through the origin, y = c x, in closed form:
//     c = sum w x y / sum w x^2,   chi2 = sum w y^2 - (sum w x y)^2 / sum w x^2  (clamped at 0).
// Error of c: with known errors (w = 1/sigma^2) sqrt(1/sum w x^2), scaled by max(1, sqrt(chi2/dof))
// (Birge ratio) when there are two or more points; with unit weights (unknown errors) from the
// scatter, sqrt(chi2/dof / sum x^2). dof = points - 1.
// Used for the per-case slope k of the paper's Fig. 2 (omega_paper = -k gdot, analysis) so that
// analysis and fit share one line fit without analysis depending on fit.
#pragma once
#include <cstddef>
#include <span>

namespace rodflow::stats {

struct LineThroughOriginFit {
  bool ok = false;          // at least one point and sum w x^2 > 0
  double slope = 0.0;       // c (NaN when !ok)
  double slope_err = 0.0;   // NaN when !ok or (unknown errors and a single point)
  double chi2_dof = 0.0;    // NaN when !ok or a single point
  std::size_t points = 0;
};

// x, y, w of equal length; w all ones and known_errors = false for an unweighted fit.
LineThroughOriginFit fit_line_through_origin(std::span<const double> x, std::span<const double> y,
                                             std::span<const double> w, bool known_errors);

}  // namespace rodflow::stats
