// The spheres of rigid bodies (export/sphere_layout.h): positions r_cm + o_k u and velocities
// v + omega x (o_k u) for a rod turned 90 degrees about z, sphere order, radii and species.
#include "rodflow/export/sphere_layout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rodflow/geometry/clump_template.h"
#include "test_util.h"

namespace rodflow::exporting {
namespace {

schema::TrajectoryHeader two_bodies() {
  schema::TrajectoryHeader h;
  h.id = {7, 9};
  h.species = {0, 1};
  h.mass = {1.0, 1.0};
  h.inertia = std::vector<double>(6, 0.1);
  h.templates = {geometry::make_clump_template(2.0, 3), geometry::make_clump_template(1.0)};
  return h;
}

TEST(SphereLayout, TableListsEachBodysSpheresInTemplateOrder) {
  const auto table = sphere_table(two_bodies());
  ASSERT_EQ(table.spheres(), 4u);
  EXPECT_EQ(table.body, (std::vector<std::size_t>{0, 0, 0, 1}));
  EXPECT_EQ(table.index_in_body, (std::vector<int>{0, 1, 2, 0}));
  EXPECT_EQ(table.species, (std::vector<std::int32_t>{0, 0, 0, 1}));
  EXPECT_NEAR(table.offset[0], -0.5, test::kRoundOff);  // R = 2, 3 spheres: centres at -0.5, 0, 0.5
  EXPECT_NEAR(table.offset[2], 0.5, test::kRoundOff);
  for (double r : table.radius) EXPECT_NEAR(r, 0.5, test::kRoundOff);
}

TEST(SphereLayout, SpheresFollowTheBodysRotationAndSpin) {
  const auto header = two_bodies();
  schema::Frame frame;
  frame.position = {1, 2, 3, 5, 5, 5};
  frame.velocity = {0.1, 0, 0, 0, 0, 0};
  const double c = std::sqrt(0.5);
  frame.orientation = {c, 0, 0, c, 1, 0, 0, 0};  // body 0 turned +90 degrees about z: its rod lies along +y
  frame.angular_velocity = {0, 0, 2, 0, 0, 0};   // spinning about z at 2
  SphereState state;
  place_spheres(sphere_table(header), frame, state);
  // Sphere 2 (offset +0.5) sits at r_cm + 0.5 y and moves with v + omega z x (0.5 y) = v - 1 x.
  EXPECT_NEAR(state.position[6], 1.0, test::kRoundOff);
  EXPECT_NEAR(state.position[7], 2.5, test::kRoundOff);
  EXPECT_NEAR(state.position[8], 3.0, test::kRoundOff);
  EXPECT_NEAR(state.velocity[6], 0.1 - 1.0, test::kRoundOff);
  EXPECT_NEAR(state.velocity[7], 0.0, test::kRoundOff);
  // Sphere 0 mirrors it; the single sphere of body 1 is its centre.
  EXPECT_NEAR(state.position[1], 1.5, test::kRoundOff);
  EXPECT_NEAR(state.velocity[0], 0.1 + 1.0, test::kRoundOff);
  EXPECT_EQ(std::vector<double>(state.position.begin() + 9, state.position.end()), (std::vector<double>{5, 5, 5}));
  std::vector<double> u;
  body_directors(frame, u);
  EXPECT_NEAR(u[1], 1.0, test::kRoundOff);
  EXPECT_NEAR(u[3], 1.0, test::kRoundOff);
}

}  // namespace
}  // namespace rodflow::exporting
