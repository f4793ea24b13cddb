// The comparison relations (relations.h) against the reference values of Jeffery orbits and the
// noisy 2D Jeffery model (docs/reference-values.md, recomputed in the comments), and on synthetic
// data that obey Eq. 2 (where eq2 collapses the cases and Jeffery does not).
#include "rodflow/fit/relations.h"

#include <cmath>

#include "fit/synthetic_cases.h"
#include "test_util.h"

namespace rodflow::fit {
namespace {

constexpr double kTableDigits = 2e-4;  // the Fokker-Planck table is printed to 4 digits
constexpr double kChi2Dof = 0.45;  // chi2/dof of ~95 dof: 1 +- 0.15 (1 sd); 3 sd

TEST(Relations, JefferyOrbitAverage) {
  // -R/(R^2 + 1): R = 2 -> -0.4, R = 4 -> -4/17 = -0.235294..., R = 1 -> -1/2 (spheres).
  EXPECT_DOUBLE_EQ(jeffery_orbit_ratio(2.0), -0.4);
  EXPECT_DOUBLE_EQ(jeffery_orbit_ratio(4.0), -4.0 / 17.0);
  EXPECT_DOUBLE_EQ(jeffery_orbit_ratio(1.0), -0.5);
}

TEST(Relations, TalbotIdentityMatchesFokkerPlanckTable) {
  // Stationary noisy-Jeffery values (docs/reference-values.md, printed to 3-4 digits):
  //   R = 2, Pe = 10: <rate>/gdot = .4222, S2D = .2865, theta_bar = -12.61 deg
  //     -> (1/2)(1 - 0.6 * 0.2865 * cos(-25.22 deg)) = (1/2)(1 - 0.15552) = 0.42224
  //   R = 4, Pe = 100: .2448, S2D = .582, theta_bar = -3.22 deg
  //     -> (1/2)(1 - 0.88235 * 0.582 * cos(6.44 deg)) = 0.24481
  // The table's rounding (4 digits) bounds the agreement: 2e-4.
  EXPECT_NEAR(-talbot_ratio(2.0, 0.2865, -12.61), 0.4222, kTableDigits);
  EXPECT_NEAR(-talbot_ratio(4.0, 0.582, -3.22), 0.2448, kTableDigits);
  EXPECT_NEAR(-talbot_ratio(2.0, 0.0726, -38.0), 0.4947, kTableDigits);  // Pe = 1
  // Planar S <-> S2D: axes at +-30 deg give S2D = 0.5 and planar S = 0.625.
  EXPECT_DOUBLE_EQ(s2d_from_planar(0.625), 0.5);
  EXPECT_DOUBLE_EQ(s2d_from_planar(0.25), 0.0);  // random in-plane axes
}

TEST(Relations, Eq2CollapsesSyntheticDataAndJefferyDoesNot) {
  test::SyntheticSpec spec;
  const auto cases = test::make_synthetic_cases(spec, 17);
  CollapseFitOptions o;
  const auto rel = compare_relations(cases, o, spec.b);
  ASSERT_EQ(rel.size(), 4u);
  const auto find = [&](const std::string& n) {
    for (const auto& r : rel)
      if (r.name == n) return r;
    return RelationSummary{};
  };
  const RelationSummary eq2 = find("eq2"), jeffery = find("jeffery"), spheres = find("spheres"),
                        talbot = find("talbot");
  ASSERT_TRUE(eq2.available && jeffery.available && spheres.available && talbot.available);
  EXPECT_EQ(eq2.n_points, 8 * 12);
  EXPECT_NEAR(eq2.chi2_dof, 1.0, kChi2Dof);  // the true model with the true errors
  EXPECT_GT(jeffery.chi2_dof, 10 * eq2.chi2_dof);
  EXPECT_GT(spheres.chi2_dof, 10 * eq2.chi2_dof);
  EXPECT_LT(eq2.case_spread, 0.5 * jeffery.case_spread);
  EXPECT_EQ(static_cast<int>(eq2.case_mean.size()), 8);
}

TEST(Relations, MissingInputsMakeARelationUnavailable) {
  test::SyntheticSpec spec;
  auto cases = test::make_synthetic_cases(spec, 2);
  for (auto& c : cases) {
    c.aspect_ratio = CaseProfile::kUnknown;
    c.theta_bar.clear();
  }
  const auto rel = compare_relations(cases, CollapseFitOptions{}, 2.6);
  for (const auto& r : rel) {
    if (r.name == "jeffery" || r.name == "talbot") {
      EXPECT_FALSE(r.available) << r.name;
      EXPECT_FALSE(r.note.empty());
    } else {
      EXPECT_TRUE(r.available) << r.name;
    }
  }
}

}  // namespace
}  // namespace rodflow::fit
