// Orientation statistics with exact answers (docs/reference-values.md, "Order parameters"): theta
// from a quaternion and its fold, the axial mean at +-30 and +-89 deg, the three S definitions,
// random 2D and 3D axes, and the mirror convention (docs/conventions.md).
#include "rodflow/analysis/orientation.h"

#include <cmath>
#include <numbers>
#include <random>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::analysis {
namespace {

constexpr double kAngleRoundOff = 1e-10;  // degrees from atan2 of a rotated unit vector: ~1e-15 rad x 57 deg/rad, with margin
constexpr double kFoldRoundOff = 1e-9;  // theta_bar next to the +-90 deg fold: atan2 near pi, in degrees
constexpr double kFiveDigits = 1e-5;  // the value printed (to 5 digits) in the comment

// Sampling tolerance for N = 200000 random axes: the standard deviation of a mean of bounded
// terms of O(1) spread is ~1/sqrt(N) = 0.0022; 0.01 is more than 4 sigma.
constexpr double kSampling = 0.01;

// Unit quaternion (w, x, y, z) of a rotation by angle (radians) about a unit axis.
std::array<double, 4> quat(double angle, std::array<double, 3> a) {
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), a[0] * s, a[1] * s, a[2] * s};
}

std::array<double, 3> axis_at(double theta_deg) {
  const double t = theta_deg / kRadToDeg;
  return {std::cos(t), 0.0, std::sin(t)};
}

TEST(Orientation, ThetaFromQuaternion) {
  // Identity: the body x axis is +x.
  const std::array<double, 4> id{1, 0, 0, 0};
  EXPECT_NEAR(theta_deg(long_axis(id)), 0.0, test::kRoundOff);
  // A rotation by phi about +y takes x to (cos phi, 0, -sin phi): clockwise seen with x right,
  // z up, so theta = -phi.
  for (double phi_deg : {10.0, 30.0, 60.0, 89.0}) {
    const auto q = quat(phi_deg / kRadToDeg, {0, 1, 0});
    EXPECT_NEAR(theta_deg(long_axis(q)), -phi_deg, 1e-10) << phi_deg;
  }
  // About -y: counter-clockwise, positive; 120 deg folds to -60 (axial data), 90 stays 90.
  EXPECT_NEAR(theta_deg(long_axis(quat(120.0 / kRadToDeg, {0, -1, 0}))), -60.0, kAngleRoundOff);
  EXPECT_NEAR(theta_deg(long_axis(quat(std::numbers::pi / 2, {0, -1, 0}))), 90.0, kAngleRoundOff);
  // About z the axis leaves the xz plane but its projection stays on x: theta = 0.
  EXPECT_NEAR(theta_deg(long_axis(quat(0.7, {0, 0, 1}))), 0.0, kAngleRoundOff);
  // A non-normalised quaternion gives the same axis.
  auto q = quat(0.4, {0, 1, 0});
  for (double& c : q) c *= 3.0;
  EXPECT_NEAR(theta_deg(long_axis(q)), -0.4 * kRadToDeg, kAngleRoundOff);
}

TEST(Orientation, FoldIntoHalfOpenRange) {
  EXPECT_EQ(fold_axial_deg(90.0), 90.0);
  EXPECT_EQ(fold_axial_deg(-90.0), 90.0);
  EXPECT_NEAR(fold_axial_deg(180.0), 0.0, test::kRoundOff);
  EXPECT_NEAR(fold_axial_deg(-135.0), 45.0, test::kRoundOff);
  EXPECT_NEAR(fold_axial_deg(271.0), -89.0, test::kRoundOff);
}

TEST(Orientation, PlusMinusThirtyDegrees) {
  OrientationMoments m;
  m.add(axis_at(30));
  m.add(axis_at(-30));
  EXPECT_NEAR(m.theta_bar_deg(), 0.0, test::kRoundOff);
  EXPECT_NEAR(m.s2d(), 0.5, test::kRoundOff);  // cos 60
  // planar: (1 + 3 S2D)/4 = (1 + 3 * 0.5)/4; director3d: (3 cos^2 30 - 1)/2; qtensor: Q =
  // diag(3/4, 0, 1/4) * 3/2 - 1/2, largest 0.625. All 0.625.
  EXPECT_NEAR(m.S_planar(), (1 + 3 * 0.5) / 4, test::kRoundOff);
  EXPECT_NEAR(m.S_director3d(), 0.625, test::kRoundOff);
  EXPECT_NEAR(m.S_qtensor(), 0.625, test::kRoundOff);
}

TEST(Orientation, PlusMinusEightyNineIsNinetyNotZero) {
  OrientationMoments m;
  m.add(axis_at(89));
  m.add(axis_at(-89));
  EXPECT_NEAR(m.theta_bar_deg(), 90.0, kFoldRoundOff);
  const double c1 = std::cos(1.0 / kRadToDeg);
  EXPECT_NEAR(m.S_planar(), 0.5 * (3 * c1 * c1 - 1), test::kRoundOff);  // 0.99954
  EXPECT_NEAR(m.S_director3d(), 0.5 * (3 * c1 * c1 - 1), test::kRoundOff);
  EXPECT_NEAR(m.S(OrderParameter::kPlanar), 0.99954, kFiveDigits);
  // An arithmetic mean would say 0: the axial mean must not.
  EXPECT_GT(std::abs(m.theta_bar_deg()), 89.0);
}

TEST(Orientation, RandomAxes) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  OrientationMoments m3, m2;
  for (int i = 0; i < 200000; ++i) {
    std::array<double, 3> a{g(rng), g(rng), g(rng)};
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (double& c : a) c /= n;
    m3.add(a);
    const double t = u(rng);
    m2.add({std::cos(t), 0.0, std::sin(t)});
  }
  EXPECT_NEAR(m3.S_director3d(), 0.0, kSampling);
  EXPECT_NEAR(m3.S_qtensor(), 0.0, kSampling);
  EXPECT_GE(m3.S_qtensor(), 0.0);  // the largest eigenvalue of a traceless tensor
  EXPECT_NEAR(m3.S_planar(), 0.25, kSampling);
  EXPECT_NEAR(m2.S_planar(), 0.25, kSampling);
  EXPECT_NEAR(m2.S_director3d(), 0.25, kSampling);
}

TEST(Orientation, MirrorFlipsThetaKeepsS) {
  OrientationMoments m;
  const double thetas[] = {-20, -10, -15, 5, -30, 40};
  for (double t : thetas) m.add(axis_at(t));
  m.add({0.6, 0.64, -0.48});  // one axis out of the plane
  const OrientationMoments r = m.mirrored();
  EXPECT_NEAR(r.theta_bar_deg(), -m.theta_bar_deg(), kAngleRoundOff);
  EXPECT_LT(m.theta_bar_deg(), 0.0);
  for (auto d : {OrderParameter::kPlanar, OrderParameter::kDirector3d, OrderParameter::kQtensor})
    EXPECT_NEAR(r.S(d), m.S(d), 1e-12) << to_string(d);
  // Mirroring the moments equals mirroring every axis.
  OrientationMoments byaxis;
  for (double t : thetas) byaxis.add(axis_at(-t));
  byaxis.add({0.6, 0.64, 0.48});
  EXPECT_NEAR(byaxis.theta_bar_deg(), r.theta_bar_deg(), kAngleRoundOff);
  EXPECT_NEAR(byaxis.S_qtensor(), r.S_qtensor(), test::kRoundOff);
}

TEST(Orientation, DefinitionNames) {
  for (auto d : {OrderParameter::kPlanar, OrderParameter::kDirector3d, OrderParameter::kQtensor})
  {
    OrderParameter parsed = OrderParameter::kQtensor;
    ASSERT_TRUE(from_string(to_string(d), &parsed));
    EXPECT_EQ(parsed, d);
  }
  OrderParameter untouched = OrderParameter::kDirector3d;
  EXPECT_FALSE(from_string("nematic", &untouched));
  EXPECT_EQ(untouched, OrderParameter::kDirector3d);
}

TEST(Orientation, EmptyIsNaN) {
  OrientationMoments m;
  EXPECT_TRUE(std::isnan(m.S_planar()));
  EXPECT_TRUE(std::isnan(m.theta_bar_deg()));
}

}  // namespace
}  // namespace rodflow::analysis
