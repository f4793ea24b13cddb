#include "rodflow/analysis/theory.h"

#include <cmath>
#include <numbers>

#include "rodflow/analysis/orientation.h"

namespace rodflow::analysis {

double jeffery_beta(double r) { return (r * r - 1.0) / (r * r + 1.0); }

double jeffery_rate(double r, double theta_deg) {
  const double t = theta_deg / kRadToDeg;
  const double c = std::cos(t), s = std::sin(t);
  return -(c * c + r * r * s * s) / (r * r + 1.0);
}

double jeffery_orbit_average(double r) { return -r / (r * r + 1.0); }

double jeffery_period(double r) { return 2.0 * std::numbers::pi * (r + 1.0 / r); }

double jeffery_orbit_theta_deg(double r, double strain) {
  const double phase = strain * r / (r * r + 1.0);
  // atan2 keeps the branch continuous; fold to the axial range.
  return fold_axial_deg(std::atan2(std::sin(phase), r * std::cos(phase)) * kRadToDeg);
}

double jeffery_time_density(double r, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return r / (std::numbers::pi * (c * c + r * r * s * s));
}

double talbot_mean_rate(double r, double s2d, double theta_bar_deg) {
  return -0.5 * (1.0 - jeffery_beta(r) * s2d * std::cos(2.0 * theta_bar_deg / kRadToDeg));
}

}  // namespace rodflow::analysis
