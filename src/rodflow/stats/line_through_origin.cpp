// Closed-form weighted line through the origin (line_through_origin.h).
#include "rodflow/stats/line_through_origin.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rodflow::stats {

LineThroughOriginFit fit_line_through_origin(std::span<const double> x, std::span<const double> y,
                                             std::span<const double> w, bool known_errors) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double sxy = 0, sxx = 0, syy = 0, m = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += w[i] * y[i] * x[i];
    sxx += w[i] * x[i] * x[i];
    syy += w[i] * y[i] * y[i];
    m += 1;
  }
  LineThroughOriginFit f;
  f.points = x.size();
  if (!(m >= 1 && sxx > 0)) {
    f.slope = f.slope_err = f.chi2_dof = kNaN;
    return f;
  }
  f.ok = true;
  f.slope = sxy / sxx;
  const double chi2 = std::max(0.0, syy - sxy * sxy / sxx);
  f.chi2_dof = m > 1 ? chi2 / (m - 1) : kNaN;
  const double base = known_errors ? std::sqrt(1.0 / sxx) : (m > 1 ? std::sqrt(chi2 / (m - 1) / sxx) : kNaN);
  f.slope_err = known_errors && m > 1 ? base * std::max(1.0, std::sqrt(f.chi2_dof)) : base;
  return f;
}

}  // namespace rodflow::stats
