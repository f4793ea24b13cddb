// Clump templates against exact values: a single sphere, the paper's Table 1, the lens formula
// for two spheres, and an independent numerical integration of the union's radius profile.
#include "rodflow/geometry/clump_template.h"

#include <cmath>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::geometry {
namespace {

constexpr double kRoundOff = 1e-14;        // one sphere's closed forms, a few operations
constexpr double kSumRoundOff = 1e-13;     // the union's piecewise sums, tens of operations
constexpr double kLengthRoundOff = 1e-12;  // offsets and centres of several spheres, relative to d

// Volume and inertia by a fine midpoint rule on the radius profile max_i sqrt(r^2 - (x-c_i)^2).
// 2e6 cells over a few d: the error of the midpoint rule on the sqrt end-singularities is
// well below 1e-8, so 1e-8 relative is a meaningful tolerance for exact formulas.
UnionProperties numeric_union(const std::vector<double>& c, double r) {
  const double lo = *std::min_element(c.begin(), c.end()) - r, hi = *std::max_element(c.begin(), c.end()) + r;
  const int n = 2000000;
  const double h = (hi - lo) / n;
  double v = 0, m1 = 0, ia = 0, it = 0;
  for (int k = 0; k < n; ++k) {
    const double x = lo + (k + 0.5) * h;
    double rho2 = 0;
    for (double ci : c) rho2 = std::max(rho2, r * r - (x - ci) * (x - ci));
    v += kPi * rho2 * h;
    m1 += kPi * rho2 * x * h;
    ia += 0.5 * kPi * rho2 * rho2 * h;
    it += kPi * rho2 * (0.25 * rho2 + x * x) * h;
  }
  UnionProperties u;
  u.volume = v;
  u.centre = m1 / v;
  u.inertia_axial = kDensity * ia;
  u.inertia_transverse = kDensity * (it - v * u.centre * u.centre);
  return u;
}

TEST(ClumpTemplate, SingleSphereIsTwoFifthsMR2) {
  const auto t = make_clump_template(1.0);
  EXPECT_EQ(t.spheres, 1);
  EXPECT_NEAR(t.mass, 1.0, kRoundOff);  // rho = 6/pi makes a d = 1 sphere weigh m = 1
  for (double i : t.inertia) EXPECT_NEAR(i, 0.4 * 1.0 * 0.25, kRoundOff);  // 0.4 m r^2, r = 1/2
}

TEST(ClumpTemplate, TableOneMassRatios) {
  // Paper Table 1, m_p/m printed to two decimals: the exact union must round to them (+-0.005).
  const double R[] = {1.2, 1.5, 1.8, 2.0, 3.0, 4.0};
  const double mp[] = {1.30, 1.74, 2.14, 2.38, 3.75, 5.13};
  const int n[] = {3, 4, 3, 3, 5, 7};
  for (int i = 0; i < 6; ++i) {
    const auto t = make_clump_template(R[i]);
    EXPECT_EQ(t.spheres, n[i]) << "R = " << R[i];
    EXPECT_LE(std::abs(t.mass_ratio - mp[i]), 0.005 + 1e-12) << "R = " << R[i] << ": " << t.mass_ratio;
  }
  // docs/reference-values.md: R = 2 with 3 spheres is exactly 2.375 (19/8).
  EXPECT_NEAR(make_clump_template(2.0).mass_ratio, 2.375, kSumRoundOff);
}

TEST(ClumpTemplate, TwoSphereLensFormula) {
  // Two spheres of radius r at distance s: V = 2 (4/3 pi r^3) - pi (4r + s)(2r - s)^2 / 12.
  for (double s : {0.1, 0.5, 0.9}) {
    const auto t = make_clump_template(1.0 + s, 2);
    const double r = 0.5;
    const double exact = 2 * 4.0 / 3.0 * kPi * r * r * r - kPi * (4 * r + s) * (2 * r - s) * (2 * r - s) / 12;
    EXPECT_NEAR(t.volume, exact, kSumRoundOff) << "s = " << s;
  }
}

TEST(ClumpTemplate, AgreesWithNumericalIntegration) {
  for (double R : {1.2, 1.5, 2.0, 3.0, 4.0, 5.5}) {
    const auto t = make_clump_template(R);
    std::vector<double> c = t.offsets;
    for (double& x : c) x += 0.3;  // off-centre, to exercise the centre of mass
    const auto exact = union_of_collinear_spheres(c, 0.5);
    const auto num = numeric_union(c, 0.5);
    EXPECT_TRUE(test::near_relative(exact.volume, num.volume, 1e-8)) << R;
    EXPECT_NEAR(exact.centre, 0.3, kLengthRoundOff) << R;
    EXPECT_TRUE(test::near_relative(exact.centre, num.centre, 1e-8)) << R;
    EXPECT_TRUE(test::near_relative(exact.inertia_axial, num.inertia_axial, 1e-8)) << R;
    EXPECT_TRUE(test::near_relative(exact.inertia_transverse, num.inertia_transverse, 1e-8)) << R;
    EXPECT_NEAR(t.volume, exact.volume, kSumRoundOff);
  }
}

TEST(ClumpTemplate, DefaultCountKeepsSpacingAtMostHalfD) {
  for (double R = 1.05; R <= 6.0; R += 0.05) {
    const auto t = make_clump_template(R);
    ASSERT_GE(t.spheres, 2) << R;
    const double spacing = (R - 1.0) / (t.spheres - 1);
    EXPECT_LE(spacing, 0.5 + 1e-12) << R;
    EXPECT_NEAR(t.offsets.back() - t.offsets.front() + 1.0, R, kLengthRoundOff);  // tip to tip = a
    EXPECT_GT(t.inertia[1], t.inertia[0]);  // a rod is easier to spin about its axis
  }
}

TEST(ClumpTemplate, RejectsImpossibleTemplates) {
  EXPECT_THROW(make_clump_template(0.9), UsageError);
  EXPECT_THROW(make_clump_template(2.0, 1), UsageError);
  EXPECT_THROW(make_clump_template(1.0, 3), UsageError);
  EXPECT_THROW(make_clump_template(4.0, 2), UsageError);  // spacing 3 d: spheres do not touch
  EXPECT_THROW(make_clump_template(std::nan("")), UsageError);
}

// Issue 17: R = 1e10 converted a double out of int range (undefined behaviour) and reported
// "sphere count must be >= 1"; the count is now checked as a double first.
TEST(ClumpTemplate, HugeAspectRatioIsRefusedByName) {
  for (double R : {1e10, 1e308}) {
    try {
      (void)default_sphere_count(R);
      FAIL() << "no error for R = " << R;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("aspect ratio"), std::string::npos) << e.what();
    }
    try {
      (void)make_clump_template(R);
      FAIL() << "no error for R = " << R;
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()).find("sphere count must be"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(make_clump_template(2.0, kMaxTemplateSpheres + 1), UsageError);
  EXPECT_EQ(default_sphere_count(20.0), 39);  // within the guard: (20 - 1) / 0.5 + 1
}

TEST(ClumpTemplate, CommandLineJson) {
  // rodflow clump --json reproduces Table 1 for every R (Done-when of the foundation issue).
  for (auto [R, mp] : std::vector<std::pair<double, double>>{{1.2, 1.30}, {1.5, 1.74}, {1.8, 2.14}, {2, 2.38}, {3, 3.75}, {4, 5.13}}) {
    std::string out;
    std::string args = "clump --json --aspect-ratio ";
    args += std::to_string(R);
    ASSERT_EQ(test::run_rodflow(args, &out), 0) << out;
    const auto pos = out.find("\"mass_ratio\": ");
    ASSERT_NE(pos, std::string::npos) << out;
    const double value = std::stod(out.substr(pos + 14));
    EXPECT_LE(std::abs(value - mp), 0.005 + 1e-12) << R;
  }
  std::string out;
  EXPECT_EQ(test::run_rodflow("clump --aspect-ratio 0.5", &out), 2) << out;
}

}  // namespace
}  // namespace rodflow::geometry
