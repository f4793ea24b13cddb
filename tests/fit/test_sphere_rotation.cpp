// Spheres against omega_paper = -gdot/2 (fit/sphere_rotation.h): per-realisation slopes, the
// pooled mean with the standard error from their scatter and a Student-t interval, one
// realisation's own slope error, and the t quantiles.
#include "rodflow/fit/sphere_rotation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rodflow::fit {
namespace {

constexpr double kRoundOff = 1e-12;  // a few-point line fit of exact data
constexpr double kTableDigits = 1e-3;  // t quantiles as printed in tables (3 decimals)

CaseProfile sphere(const std::string& name, double k, int replica) {
  CaseProfile c;
  c.name = name;
  c.group = "R1";
  c.replica = replica;
  c.source = name + ".synthetic";
  c.aspect_ratio = 1.0;
  for (int i = 0; i < 5; ++i) {
    const double gdot = 0.05 + 0.1 * i;
    c.z.push_back(i);
    c.gdot.push_back(gdot);
    c.omega_paper.push_back(-k * gdot);
    c.omega_err.push_back(0.01);
    c.S.push_back(0.1);
  }
  return c;
}

TEST(SphereRotation, PooledOverRealisationsWithTheirScatter) {
  std::vector<CaseProfile> cases = {sphere("R1.r1", 0.48, 1), sphere("R1.r2", 0.50, 2), sphere("R1.r3", 0.52, 3)};
  cases.push_back(cases[0]);
  cases.back().aspect_ratio = 2.0;  // not a sphere: ignored
  const SphereRotation s = sphere_rotation(cases);
  ASSERT_EQ(s.realisations.size(), 3u);
  EXPECT_EQ(s.n_used, 3);
  EXPECT_EQ(s.method, "mean-t");
  EXPECT_NEAR(s.realisations[0].k, 0.48, kRoundOff);
  EXPECT_EQ(s.realisations[2].replica, 3);
  EXPECT_NEAR(s.k, 0.50, kRoundOff);
  // sd of 0.48, 0.50, 0.52 is 0.02; the error of the mean 0.02/sqrt(3).
  EXPECT_NEAR(s.k_err, 0.02 / std::sqrt(3.0), kRoundOff);
  EXPECT_NEAR(s.ci95[1] - s.k, student_t_quantile95(2) * s.k_err, kRoundOff);
  EXPECT_NEAR(s.pull, 0.0, 1e-9);  // k = 1/2 up to round-off
  EXPECT_NE(s.BriefReport().find("3 realisations; 1/2 expected"), std::string::npos) << s.BriefReport();
}

TEST(SphereRotation, OneRealisationUsesItsSlopeError) {
  const SphereRotation s = sphere_rotation({sphere("R1", 0.45, 0)});
  EXPECT_EQ(s.method, "slope");
  EXPECT_NEAR(s.k, 0.45, kRoundOff);
  EXPECT_EQ(s.k_err, s.realisations[0].k_err);
  EXPECT_FALSE(sphere_rotation({}).available());
  EXPECT_EQ(sphere_rotation({}).BriefReport(), "spheres: none");
}

TEST(SphereRotation, StudentQuantiles) {
  EXPECT_NEAR(student_t_quantile95(1), 12.706, kTableDigits);
  EXPECT_NEAR(student_t_quantile95(11), 2.201, kTableDigits);
  EXPECT_NEAR(student_t_quantile95(100000), 1.960, kTableDigits);
  EXPECT_TRUE(std::isnan(student_t_quantile95(0)));
}

}  // namespace
}  // namespace rodflow::fit
