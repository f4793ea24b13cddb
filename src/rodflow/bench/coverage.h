// Coverage of the collapse fit's 95% interval of b (fit/collapse_fit.h) on synthetic campaigns
// with a known b, shaped like the real campaigns: spheres plus R = 1.5, 2, 3, 4, three replicas
// (realisations) each, 3-8 slices per realisation, profiles that obey the paper's Eq. 2,
// omega_paper = -(1 - S^b) gdot / 2, exactly, measured with
//   - slice noise on omega, S and gdot of the stated errors, correlated between neighbouring
//     slices (AR(1), coefficient slice_correlation: neighbouring slices share bodies and, through
//     the shear-rate derivative, velocity data);
//   - a realisation offset of S (one normal draw of sd realisation_offset_S per run, the same for
//     all its slices) that the stated errors leave out: runs of the same case differ by more than
//     their block errors (issue 13 measured ~3x).
// S of a realisation: its case's S minus 0.05 gdot (S falls slightly at high shear, paper Fig. 3b
// inset); gdot_i = 0.4 exp(-i/2.5) in slice i (a shear band near the moving wall).
// measure_coverage fits every campaign and counts the intervals that hold the true b; with n
// campaigns the coverage's binomial standard deviation is sqrt(c (1 - c) / n) (1.1% at c = 0.95,
// n = 400). `rodflow bench coverage` prints it; tests/fit/test_collapse_coverage.cpp asserts it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "rodflow/fit/case_profile.h"
#include "rodflow/fit/collapse_fit.h"

namespace rodflow::bench {

struct CoverageSpec {
  double b = 2.6;
  std::vector<double> aspect_ratios = {1.5, 2, 3, 4};
  std::vector<double> case_order = {0.45, 0.60, 0.70, 0.78};  // S of each R (planar, as measured)
  int replicas = 3;
  int sphere_replicas = 3;
  int min_slices = 3, max_slices = 8;
  double realisation_offset_S = 0.02;  // sd of the per-run offset of S, not in the stated errors
  double S_err = 0.01;                 // stated and drawn slice errors
  double omega_err = 0.004;
  double gdot_relative_err = 0.05;
  double slice_correlation = 0.5;  // AR(1) coefficient of the slice noise along z
  bool IsValid(std::string* why) const;
};

// One campaign: realisations named "R<R>.r<k>" with group "R<R>" and replica k (spheres "R1").
std::vector<fit::CaseProfile> synthetic_campaign(const CoverageSpec& spec, std::uint64_t seed);

struct CoverageResult {
  std::string method;       // the fit's ci_method
  int campaigns = 0;
  int converged = 0;        // fits that returned ok
  int covered = 0;          // intervals holding the true b
  int covered_covariance = 0;  // b ± 1.96 b_err_covariance_scaled holding it (the old ± alone)
  double coverage = 0, coverage_sd = 0;  // covered / converged and its binomial sd
  double mean_b = 0, mean_half_width = 0, rms_pull = 0;  // pull (b - b_true) / b_err
  double seconds = 0;
  // "coverage 95.3% ± 1.1% (381/400 campaigns, jackknife-t), covariance ± alone 71.0%, ..."
  std::string BriefReport() const;
};

// Fits `campaigns` campaigns (seeds seed, seed + 1, ...) with options (its interval method).
// Throws UsageError for an invalid spec or options.
CoverageResult measure_coverage(const CoverageSpec& spec, const fit::CollapseFitOptions& options, int campaigns,
                                std::uint64_t seed);

}  // namespace rodflow::bench
