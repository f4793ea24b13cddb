// Synthetic campaigns with a known b and the measured coverage of the fit's interval (coverage.h).
#include "rodflow/bench/coverage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "rodflow/common/error.h"
#include "rodflow/stats/bootstrap.h"

namespace rodflow::bench {
namespace {

// AR(1) noise along the slices with unit variance and the given neighbour correlation.
std::vector<double> correlated_noise(int n, double rho, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<double> e(static_cast<std::size_t>(n));
  const double innovation = std::sqrt(1 - rho * rho);
  for (int i = 0; i < n; ++i) e[static_cast<std::size_t>(i)] = i == 0 ? unit(rng) : rho * e[static_cast<std::size_t>(i - 1)] + innovation * unit(rng);
  return e;
}

fit::CaseProfile realisation(const CoverageSpec& spec, double R, double S_case, int replica, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> slices_of(spec.min_slices, spec.max_slices);
  std::normal_distribution<double> unit(0.0, 1.0);
  const bool sphere = R == 1.0;
  char name[32];
  std::snprintf(name, sizeof name, "R%g", R);
  fit::CaseProfile c;
  c.group = name;
  c.replica = replica;
  c.name = c.group + ".r" + std::to_string(replica);
  c.source = c.name + ".synthetic";
  c.aspect_ratio = R;
  c.s_definition = "planar";
  const int n = slices_of(rng);
  const double offset = sphere ? 0.0 : spec.realisation_offset_S * unit(rng);
  const std::vector<double> eo = correlated_noise(n, spec.slice_correlation, rng);
  const std::vector<double> es = correlated_noise(n, spec.slice_correlation, rng);
  const std::vector<double> eg = correlated_noise(n, spec.slice_correlation, rng);
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double gdot = 0.4 * std::exp(-i / 2.5);
    const double S_true = sphere ? 0.0 : std::clamp(S_case - 0.05 * gdot, 0.0, 0.999);
    const double omega = -(1 - (S_true > 0 ? std::pow(S_true, spec.b) : 0.0)) * gdot / 2;
    const double gdot_err = spec.gdot_relative_err * gdot;
    c.z.push_back(2.0 * i + 1);
    c.gdot.push_back(std::max(gdot + gdot_err * eg[k], 1e-6));
    c.gdot_err.push_back(gdot_err);
    c.omega_paper.push_back(omega + spec.omega_err * eo[k]);
    c.omega_err.push_back(spec.omega_err);
    c.S.push_back(sphere ? 0.0 : std::clamp(S_true + offset + spec.S_err * es[k], 0.0, 1.0));
    c.S_err.push_back(sphere ? 0.0 : spec.S_err);
  }
  c.validate();
  return c;
}

}  // namespace

bool CoverageSpec::IsValid(std::string* why) const {
  auto fail = [&](const std::string& w) {
    *why = "coverage: " + w;
    return false;
  };
  if (!(b > 0)) return fail("b must be positive");
  if (aspect_ratios.empty() || aspect_ratios.size() != case_order.size())
    return fail("aspect_ratios and case_order must be non-empty and of the same length");
  for (double S : case_order)
    if (!(S > 0 && S < 1)) return fail("case_order values must lie in (0, 1)");
  if (replicas < 1 || sphere_replicas < 0) return fail("replicas must be >= 1 and sphere_replicas >= 0");
  if (min_slices < 2 || max_slices < min_slices) return fail("min_slices must be >= 2 and <= max_slices");
  if (!(realisation_offset_S >= 0) || !(S_err > 0) || !(omega_err > 0) || !(gdot_relative_err >= 0))
    return fail("realisation_offset_S, gdot_relative_err must be >= 0 and S_err, omega_err > 0");
  if (!(slice_correlation >= 0 && slice_correlation < 1)) return fail("slice_correlation must lie in [0, 1)");
  return true;
}

std::vector<fit::CaseProfile> synthetic_campaign(const CoverageSpec& spec, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<fit::CaseProfile> cases;
  for (int r = 1; r <= spec.sphere_replicas; ++r) cases.push_back(realisation(spec, 1.0, 0.0, r, rng));
  for (std::size_t g = 0; g < spec.aspect_ratios.size(); ++g)
    for (int r = 1; r <= spec.replicas; ++r) cases.push_back(realisation(spec, spec.aspect_ratios[g], spec.case_order[g], r, rng));
  return cases;
}

CoverageResult measure_coverage(const CoverageSpec& spec, const fit::CollapseFitOptions& options, int campaigns,
                                std::uint64_t seed) {
  std::string why;
  if (!spec.IsValid(&why)) throw UsageError(why);
  if (campaigns < 1) throw UsageError("coverage: campaigns must be at least 1");
  const fit::CollapseFit fitter(options);
  const auto start = std::chrono::steady_clock::now();
  CoverageResult r;
  r.campaigns = campaigns;
  double pull2 = 0;
  for (int k = 0; k < campaigns; ++k) {
    const fit::CollapseFitSummary s = fitter.compute(synthetic_campaign(spec, seed + static_cast<std::uint64_t>(k)));
    if (!s.ok) continue;
    ++r.converged;
    if (s.ci_method) r.method = fit::to_string(*s.ci_method);
    r.covered += s.ci95[0] <= spec.b && spec.b <= s.ci95[1];
    r.covered_covariance += std::abs(s.b - spec.b) <= stats::kNormalQuantile95TwoSided * s.b_err_covariance_scaled;
    r.mean_b += s.b;
    r.mean_half_width += (s.ci95[1] - s.ci95[0]) / 2;
    pull2 += (s.b - spec.b) * (s.b - spec.b) / (s.b_err * s.b_err);
  }
  if (r.converged > 0) {
    const double n = r.converged;
    r.coverage = r.covered / n;
    r.coverage_sd = std::sqrt(r.coverage * (1 - r.coverage) / n);
    r.mean_b /= n;
    r.mean_half_width /= n;
    r.rms_pull = std::sqrt(pull2 / n);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string CoverageResult::BriefReport() const {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "coverage %.1f%% ± %.1f%% (%d/%d campaigns, %s), covariance ± alone %.1f%%, mean b %.3f, mean "
                "half-width %.3f, rms pull %.2f, %.1f s",
                100 * coverage, 100 * coverage_sd, covered, converged, method.c_str(),
                converged ? 100.0 * covered_covariance / converged : 0.0, mean_b, mean_half_width, rms_pull, seconds);
  return buf;
}

}  // namespace rodflow::bench
