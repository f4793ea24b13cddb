// Coverage of the collapse fit's 95% interval of b (fit/collapse_fit.h, jackknife-t over
// realisations) on 400 synthetic campaigns shaped like the real ones (bench/coverage.h: spheres
// plus R = 1.5, 2, 3, 4 with three replicas each, 3-8 slices per realisation, correlated slice
// noise of the stated errors, and a realisation offset of S of 0.02 the stated errors leave out),
// and the same without the realisation offset. The measured coverage is printed for the record.
#include <gtest/gtest.h>

#include <cstdio>

#include "rodflow/bench/coverage.h"

namespace rodflow::bench {
namespace {

// 400 campaigns: the binomial sd of a 95% coverage is sqrt(0.95 x 0.05 / 400) = 1.1%, so an
// honest interval lands in 92-98% (about 2.7 sd either side) with probability > 99%; an interval
// that is 15% too narrow (true coverage ~91%) fails about half the time, one from the covariance
// alone (issue 13: 80-89%) fails surely.
constexpr int kCampaigns = 400;
constexpr double kCoverageLow = 0.92, kCoverageHigh = 0.98;

fit::CollapseFitOptions fit_options() {
  fit::CollapseFitOptions o;
  o.compare_forms = false;  // not needed for the interval; saves time
  return o;
}

TEST(CollapseCoverage, RealisationScatterTheErrorsLeaveOut) {
  const CoverageSpec spec;  // offset 0.02 in S per realisation
  const CoverageResult r = measure_coverage(spec, fit_options(), kCampaigns, 1000);
  std::printf("with a realisation offset of %.2f in S: %s\n", spec.realisation_offset_S, r.BriefReport().c_str());
  EXPECT_EQ(r.converged, kCampaigns);
  EXPECT_EQ(r.method, "jackknife-t");
  EXPECT_GE(r.coverage, kCoverageLow);
  EXPECT_LE(r.coverage, kCoverageHigh);
  // The covariance ± alone misses the realisation scatter: it covers visibly less.
  EXPECT_LT(r.covered_covariance, r.covered);
}

TEST(CollapseCoverage, NoRealisationScatter) {
  CoverageSpec spec;
  spec.realisation_offset_S = 0;
  const CoverageResult r = measure_coverage(spec, fit_options(), kCampaigns, 5000);
  std::printf("without a realisation offset: %s\n", r.BriefReport().c_str());
  EXPECT_EQ(r.converged, kCampaigns);
  EXPECT_GE(r.coverage, kCoverageLow);
  EXPECT_LE(r.coverage, kCoverageHigh);
}

TEST(CollapseCoverage, CampaignShape) {
  const CoverageSpec spec;
  const auto cases = synthetic_campaign(spec, 3);
  ASSERT_EQ(cases.size(), 3u + 4u * 3u);
  EXPECT_EQ(cases[0].aspect_ratio, 1.0);
  EXPECT_EQ(cases[3].group, "R1.5");
  EXPECT_EQ(cases[3].replica, 1);
  EXPECT_EQ(cases[5].name, "R1.5.r3");
  for (const auto& c : cases) {
    EXPECT_GE(c.size(), 3u);
    EXPECT_LE(c.size(), 8u);
  }
  std::string why;
  CoverageSpec bad;
  bad.min_slices = 1;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("min_slices"), std::string::npos);
}

}  // namespace
}  // namespace rodflow::bench
