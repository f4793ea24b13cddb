// Jeffery orbits and the Talbot et al. (2024) mean rate against exact values
// (docs/reference-values.md, "Jeffery orbits"): the rate at 0 and 90 deg, the orbit average, a
// time-sampled orbit at R = 2 (S2D = (R-1)/(R+1) = 1/3, planar S = (1 + 3/3)/4 = 1/2), the
// closed-form orbit against an RK4 integration of d theta/dt, and the Talbot identity.
#include "rodflow/analysis/theory.h"

#include <cmath>
#include <numbers>

#include "rodflow/analysis/orientation.h"
#include "test_util.h"

namespace rodflow::analysis {
namespace {

constexpr double kOrbitSampling = 1e-6;  // midpoint sampling of 5 Jeffery periods: quadrature error << 1e-6


TEST(Theory, JefferyRateTable) {
  // R: beta, rate at 0 deg, rate at 90 deg, orbit average, gdot T (docs/reference-values.md table).
  struct Row { double R, beta, r0, r90, avg, period; };
  const Row rows[] = {{1.2, .1803, -.4098, -.5902, -.4918, 12.776}, {2, .6, -.2, -.8, -.4, 15.708},
                      {4, .8824, -.0588, -.9412, -.2353, 26.704}};
  for (const Row& r : rows) {
    EXPECT_NEAR(jeffery_beta(r.R), r.beta, 1e-4) << r.R;
    EXPECT_NEAR(jeffery_rate(r.R, 0), r.r0, 1e-4) << r.R;
    EXPECT_NEAR(jeffery_rate(r.R, 90), r.r90, 1e-4) << r.R;
    EXPECT_NEAR(jeffery_orbit_average(r.R), r.avg, 1e-4) << r.R;
    EXPECT_NEAR(jeffery_period(r.R), r.period, 1e-3) << r.R;
  }
  EXPECT_NEAR(jeffery_rate(1.0, 37.0), -0.5, test::kRoundOff);  // spheres: half the shear rate
  // -(1/2)(1 - beta cos 2 theta) is the same function.
  EXPECT_NEAR(jeffery_rate(2.0, 25.0), -0.5 * (1 - 0.6 * std::cos(50.0 / kRadToDeg)), test::kRoundOff);
}

TEST(Theory, TimeSampledOrbitAtRTwo) {
  const double R = 2.0;
  const double T = jeffery_period(R);
  const int n = 200000;  // samples over 5 whole periods, uniform in time
  OrientationMoments m;
  double rate = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = jeffery_orbit_theta_deg(R, 5 * T * (i + 0.5) / n);
    m.add({std::cos(th / kRadToDeg), 0.0, std::sin(th / kRadToDeg)});
    rate += jeffery_rate(R, th) / n;
  }
  EXPECT_NEAR(m.s2d(), 1.0 / 3.0, kOrbitSampling);          // (R-1)/(R+1): the planar order on the orbit
  EXPECT_NEAR(m.S_planar(), 0.5, kOrbitSampling);           // (1 + 3 * 1/3)/4
  EXPECT_NEAR(m.theta_bar_deg(), 0.0, kOrbitSampling);
  EXPECT_NEAR(rate, jeffery_orbit_average(R), kOrbitSampling);  // -R/(R^2+1) = -0.4
}

TEST(Theory, ClosedFormOrbitSolvesTheOde) {
  // d theta/dt = -gdot * rate(theta) (theta in radians, gdot = 1), RK4 with a small step.
  const double R = 3.0;
  double th = 0.0;  // unfolded radians
  const double h = 1e-3;
  auto f = [&](double t) { return -jeffery_rate(R, t * kRadToDeg); };
  for (int i = 1; i <= 30000; ++i) {
    const double k1 = f(th), k2 = f(th + h / 2 * k1), k3 = f(th + h / 2 * k2), k4 = f(th + h * k3);
    th += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (i % 1000 == 0) {
      const double diff = fold_axial_deg(th * kRadToDeg - jeffery_orbit_theta_deg(R, i * h));
      EXPECT_NEAR(diff, 0.0, 1e-8) << "strain " << i * h;
    }
  }
}

TEST(Theory, TimeDensityIsNormalised) {
  for (double R : {1.2, 2.0, 4.0}) {
    const int n = 100000;
    double s = 0, c2 = 0;
    for (int i = 0; i < n; ++i) {
      const double t = -std::numbers::pi / 2 + std::numbers::pi * (i + 0.5) / n;
      s += jeffery_time_density(R, t) * std::numbers::pi / n;
      c2 += jeffery_time_density(R, t) * std::cos(2 * t) * std::numbers::pi / n;
    }
    EXPECT_NEAR(s, 1.0, 1e-8) << R;
    EXPECT_NEAR(c2, (R - 1) / (R + 1), 1e-8) << R;
  }
}

TEST(Theory, TalbotIdentity) {
  // On the noiseless orbit (S2D = (R-1)/(R+1), theta_bar = 0) it gives the Jeffery average.
  for (double R : {1.5, 2.0, 3.0})
    EXPECT_NEAR(talbot_mean_rate(R, (R - 1) / (R + 1), 0.0), jeffery_orbit_average(R), test::kRoundOff) << R;
  // Stationary Fokker-Planck values of Talbot et al. (docs/reference-values.md): R, S2D, theta_bar, rate.
  struct Row { double R, s2d, tb, rate; };
  const Row rows[] = {{2, .0726, -38.0, .4947}, {2, .2865, -12.61, .4222}, {2, .332, -1.60, .4005},
                      {4, .4306, -14.76, .3347}, {4, .582, -3.22, .2448}};
  for (const Row& r : rows) EXPECT_NEAR(talbot_mean_rate(r.R, r.s2d, r.tb), -r.rate, 2e-4) << r.R << " " << r.s2d;
}

}  // namespace
}  // namespace rodflow::analysis
