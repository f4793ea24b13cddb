// Percentile bootstrap of one estimate over resampling units (Efron & Tibshirani, An Introduction
// to the Bootstrap, 1993, Ch. 13): each sample draws as many units as there are, with
// replacement (std::mt19937_64 from the seed; unit = rng() % units), concatenates their indices
// and re-estimates; the 95% interval is the type-7 2.5% and 97.5% quantiles of the converged
// samples, optionally widened about the estimate by sqrt(n/(n-1)) for n units (the bootstrap
// variance of a mean over n units is (n-1)/n of the unbiased one). Used by the collapse fit
// (fit/collapse_fit.h), which resamples whole cases.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace rodflow::stats {

// The two-sided 95% quantile of the standard normal, Phi^-1(0.975): value +- this many standard
// errors is a 95% interval.
inline constexpr double kNormalQuantile95TwoSided = 1.959963984540054;

// value -+ kNormalQuantile95TwoSided * error.
std::array<double, 2> normal_interval95(double value, double error);

// Type-7 (linear interpolation) quantile of sorted values; NaN when empty.
double quantile_sorted(const std::vector<double>& sorted, double q);

struct BootstrapOptions {
  int samples = 1000;
  std::uint64_t seed = 1;
  bool small_sample_correction = true;  // widen by sqrt(n/(n-1))
  std::size_t min_converged = 20;       // fewer converged samples: no interval
};

struct BootstrapResult {
  int requested = 0;
  int used = 0;                   // samples whose re-estimate converged
  bool enough = false;            // used >= min_converged: interval, mean and sd are set
  std::array<double, 2> interval{};
  double mean = 0.0, sd = 0.0;    // of the converged samples
};

// The re-estimate from the concatenated indices of the drawn units, or nullopt when it failed.
using Reestimate = std::function<std::optional<double>(const std::vector<int>& indices)>;

BootstrapResult percentile_bootstrap(const std::vector<std::vector<int>>& units, double estimate,
                                     const BootstrapOptions& options, const Reestimate& reestimate);

}  // namespace rodflow::stats
