// The drift test of the averaging window per slice (drift_test.h).
#include "rodflow/analysis/drift_test.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rodflow/analysis/velocity_gradient.h"

namespace rodflow::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The base blocks block_estimate uses: complete ones only (a partial last block weighs differently).
std::size_t complete_blocks(const BlockSeries& s) {
  const std::size_t nb = s.blocks();
  return nb > 1 && s.frames() % s.frames_per_block() != 0 ? nb - 1 : nb;
}

double max_finite(double a, double b) {
  if (!std::isfinite(b)) return a;
  return std::isfinite(a) ? std::max(a, b) : b;
}
}  // namespace

double drift_z_score(const BlockResult& first, const BlockResult& second) {
  const double var = first.error * first.error + second.error * second.error;
  if (!std::isfinite(first.value) || !std::isfinite(second.value) || !std::isfinite(var) || !(var > 0.0)) return kNaN;
  return (second.value - first.value) / std::sqrt(var);
}

std::vector<HalfWindowComparison> compare_window_halves(const BlockSeries& series, const Estimator& f,
                                                        std::size_t min_blocks) {
  const std::size_t half = complete_blocks(series) / 2;
  const std::vector<BlockResult> a = block_estimate(series, f, min_blocks, {0, half});
  const std::vector<BlockResult> b = block_estimate(series, f, min_blocks, {half, half});
  const bool enough = half >= std::max<std::size_t>(min_blocks, 2);
  std::vector<HalfWindowComparison> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    out[i].first = a[i];
    out[i].second = b[i];
    out[i].z = enough ? drift_z_score(a[i], b[i]) : kNaN;
  }
  return out;
}

DriftVerdict drift_verdict(double S_z, double k_z, double threshold) {
  DriftVerdict v;
  v.tested = std::isfinite(S_z) || std::isfinite(k_z);
  const auto within = [&](double z) { return !std::isfinite(z) || std::abs(z) <= threshold; };
  v.steady = v.tested && within(S_z) && within(k_z);
  return v;
}

void test_slice_drift(const SliceSeries& ss, const AnalysisOptions& options, Profiles* profiles, GlobalResult* global) {
  Profiles& P = *profiles;
  const std::size_t n = ss.layout.slices();
  // Per slice: S of the chosen definition, then k = omega_y / (dv_x/dz).
  const Estimator dvdz = dvdz_estimator(ss, P, options.derivative);
  const Estimator drift = [&, layout = ss.layout](std::span<const double> sums) {
    std::vector<double> out(2 * n, kNaN);
    const std::vector<double> g = dvdz(sums);
    for (std::size_t k = 0; k < n; ++k) {
      const auto s = layout.slice(sums, k);
      if (!ss.usable[k] || !(s[kN] > 0)) continue;
      out[2 * k] = slice_moments(s).S(options.order);
      out[2 * k + 1] = s[kW] / s[kN] / g[k];
    }
    return out;
  };
  const std::vector<HalfWindowComparison> c = compare_window_halves(ss.series, drift, options.min_blocks);
  P.S_drift_z.assign(n, kNaN);
  P.k_drift_z.assign(n, kNaN);
  P.drift_tested.assign(n, 0);
  P.steady_ok.assign(n, 0);
  DriftSummary& D = global->drift;
  D = DriftSummary{};
  for (std::size_t k = 0; k < n; ++k) {
    if (!ss.usable[k]) continue;
    P.S_drift_z[k] = c[2 * k].z;
    const bool resolved = std::abs(P.dvdz[k]) >= kResolvedShear * P.dvdz_err[k];  // false for NaN
    P.k_drift_z[k] = resolved ? c[2 * k + 1].z : kNaN;
    const DriftVerdict v = drift_verdict(P.S_drift_z[k], P.k_drift_z[k], options.drift_threshold);
    P.drift_tested[k] = v.tested ? 1 : 0;
    P.steady_ok[k] = v.steady ? 1 : 0;
    const double abs_z = max_finite(std::abs(P.S_drift_z[k]), std::abs(P.k_drift_z[k]));
    const bool admitted = P.kinematic_ok[k] || P.orientation_ok[k];
    if (!v.tested) continue;
    D.tested += 1;
    D.flagged += v.steady ? 0 : 1;
    D.max_abs_z = max_finite(D.max_abs_z, abs_z);
    if (!admitted) continue;
    D.admitted_tested += 1;
    D.admitted_flagged += v.steady ? 0 : 1;
    D.admitted_max_abs_z = max_finite(D.admitted_max_abs_z, abs_z);
  }
}

}  // namespace rodflow::analysis
