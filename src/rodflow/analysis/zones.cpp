#include "rodflow/analysis/zones.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rodflow/analysis/derivatives.h"

namespace rodflow::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// rms of (v - (a + b x))/v for an unweighted straight-line fit.
double linear_relative_rms(const std::vector<double>& x, const std::vector<double>& v) {
  LinearSums s;
  for (std::size_t i = 0; i < x.size(); ++i) s.add(x[i], v[i]);
  const double b = s.slope(), a = s.intercept();
  if (!std::isfinite(b)) return kNaN;
  double r = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = (v[i] - a - b * x[i]) / v[i];
    r += e * e;
  }
  return std::sqrt(r / static_cast<double>(x.size()));
}
}  // namespace

ZoneResult find_zones(std::span<const double> z, double h, std::span<const double> v, std::span<const double> v_err,
                      std::span<const int> usable, double V, bool bottom_drive, const ZoneOptions& opt) {
  const std::size_t n = z.size();
  ZoneResult r;
  r.zone.assign(n, -1);
  r.dvdz_creep.assign(n, kNaN);
  r.v_rescaled.assign(n, kNaN);
  r.creep_lambda = r.creep_lambda_err = r.creep_vc = r.creep_zc = r.creep_rms_log = kNaN;
  r.drive_velocity = V;
  // Usable slices ordered from the driving wall.
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < n; ++k)
    if (usable[k] && std::isfinite(v[k])) order.push_back(k);
  if (!bottom_drive) std::reverse(order.begin(), order.end());
  r.slip_velocity = kNaN;
  if (order.empty()) {
    r.shear_lo = r.shear_hi = r.creep_lo = r.creep_hi = 0.0;
    return r;
  }
  const double sgn = std::isfinite(V) && V < 0 ? -1.0 : 1.0;  // velocities in the drive's sense
  const std::size_t m = order.size();
  auto zeta = [&](std::size_t k) { return bottom_drive ? z[k] : -z[k]; };
  // Candidate creep zones [j, m): fit the significantly positive slices.
  std::size_t best = m;
  ExponentialFit best_fit;
  for (std::size_t j = 1; j + opt.min_points <= m; ++j) {
    std::vector<double> x, vv, ee;
    for (std::size_t i = j; i < m; ++i) {
      const std::size_t k = order[i];
      const double vk = sgn * v[k];
      const double ek = std::isfinite(v_err[k]) ? v_err[k] : 0.0;
      if (!(vk > 2.0 * ek) || !(vk > 0.0)) continue;
      x.push_back(zeta(k));
      vv.push_back(vk);
      ee.push_back(ek > 0 ? ek : kNaN);
    }
    if (x.size() < opt.min_points) continue;
    const bool weighted = std::all_of(ee.begin(), ee.end(), [](double e) { return e > 0.0; });
    const ExponentialFit f = fit_exponential(x, vv, weighted ? std::span<const double>(ee) : std::span<const double>(),
                                             zeta(order[j]));
    if (!f.ok || !(f.lambda > 0.0) || f.rms_log > opt.tol_log) continue;
    const double lin = linear_relative_rms(x, vv);
    if (!(lin >= opt.linear_ratio * f.rms_log) || !(lin > 0.0)) continue;
    best = j;
    best_fit = f;
    break;  // the smallest j is the longest zone
  }
  const std::size_t first = order.front();
  const double v_first = sgn * v[first];
  if (std::isfinite(V)) {
    r.slip_velocity = std::abs(V) - v_first;
    const double scale = std::abs(V) - r.slip_velocity;  // = v(first slice)
    for (std::size_t k = 0; k < n; ++k)
      if (usable[k]) r.v_rescaled[k] = sgn * v[k] / scale;
  }
  for (std::size_t i = 0; i < m; ++i) r.zone[order[i]] = i < best ? 0 : 1;
  auto lo_edge = [&](std::size_t k) { return z[k] - h / 2; };
  auto hi_edge = [&](std::size_t k) { return z[k] + h / 2; };
  const std::size_t lo_k = *std::min_element(order.begin(), order.end());
  const std::size_t hi_k = *std::max_element(order.begin(), order.end());
  r.localized = best < m;
  if (!r.localized) {
    r.shear_lo = lo_edge(lo_k);
    r.shear_hi = hi_edge(hi_k);
    r.creep_lo = r.creep_hi = bottom_drive ? r.shear_hi : r.shear_lo;
    return r;
  }
  const std::size_t boundary = order[best];  // first creep slice
  if (bottom_drive) {
    r.shear_lo = lo_edge(lo_k);
    r.shear_hi = r.creep_lo = lo_edge(boundary);
    r.creep_hi = hi_edge(hi_k);
  } else {
    r.creep_lo = lo_edge(lo_k);
    r.creep_hi = r.shear_lo = hi_edge(boundary);
    r.shear_hi = hi_edge(hi_k);
  }
  r.creep_lambda = best_fit.lambda;
  r.creep_lambda_err = best_fit.lambda_err;
  r.creep_vc = sgn * best_fit.v_c;
  r.creep_zc = z[boundary];
  r.creep_rms_log = best_fit.rms_log;
  for (std::size_t i = best; i < m; ++i) {
    const std::size_t k = order[i];
    const double vfit = best_fit.v_c * std::exp(-(zeta(k) - zeta(boundary)) / best_fit.lambda);
    // d/dz of sgn * vfit(zeta(z)): zeta = +-z.
    r.dvdz_creep[k] = sgn * (bottom_drive ? -1.0 : 1.0) * vfit / best_fit.lambda;
  }
  return r;
}

}  // namespace rodflow::analysis
