// Percentile bootstrap over resampling units (bootstrap.h).
#include "rodflow/stats/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace rodflow::stats {

std::array<double, 2> normal_interval95(double value, double error) {
  return {value - kNormalQuantile95TwoSided * error, value + kNormalQuantile95TwoSided * error};
}

double quantile_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = (static_cast<double>(sorted.size()) - 1) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

BootstrapResult percentile_bootstrap(const std::vector<std::vector<int>>& units, double estimate,
                                     const BootstrapOptions& options, const Reestimate& reestimate) {
  BootstrapResult r;
  r.requested = options.samples;
  std::mt19937_64 rng(options.seed);
  std::vector<double> samples;
  samples.reserve(static_cast<std::size_t>(std::max(options.samples, 0)));
  std::vector<int> use;
  for (int sample = 0; sample < options.samples; ++sample) {
    use.clear();
    for (std::size_t u = 0; u < units.size(); ++u) {
      const auto& unit = units[rng() % units.size()];
      use.insert(use.end(), unit.begin(), unit.end());
    }
    if (const std::optional<double> b = reestimate(use)) samples.push_back(*b);
  }
  r.used = static_cast<int>(samples.size());
  if (samples.size() < options.min_converged) return r;
  r.enough = true;
  std::sort(samples.begin(), samples.end());
  r.interval = {quantile_sorted(samples, 0.025), quantile_sorted(samples, 0.975)};
  if (options.small_sample_correction) {
    const double n = static_cast<double>(units.size()), widen = std::sqrt(n / (n - 1));
    r.interval = {estimate + widen * (r.interval[0] - estimate), estimate + widen * (r.interval[1] - estimate)};
  }
  const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
  double var = 0;
  for (double v : samples) var += (v - mean) * (v - mean);
  r.mean = mean;
  r.sd = std::sqrt(var / static_cast<double>(samples.size() - 1));
  return r;
}

}  // namespace rodflow::stats
