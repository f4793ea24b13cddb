// Scenes to engine (minimal_dem/setup.h): the bump lattice, and the shipped LIGGGHTS
// validation runs (datasets/liggghts/README.md, LIGGGHTS-PUBLIC 3.8.0) reproduced by
// custom scenes with LIGGGHTS's conventions: damping meff * gamman (hooke/stiffness,
// absolute_damping off), meff = the particle's mass for a wall, damping on the half-step
// velocity, dt = 1e-5.
#include "minimal_dem/setup.h"

#include <cmath>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::dem {
namespace {

constexpr double kDeckDigits = 1e-6;   // the LIGGGHTS decks print 7 digits
constexpr double kRoundOff = 1e-15;    // a lattice position of order 1
constexpr double kReboundDigits = 1e-5;  // the rebound ratio from whole steps of a t_c/50 run

TEST(Setup, BumpLatticeMatchesTheLiggghtsDecks) {
  // CS deck: Lx = 21, Ly = 10: 14 per row, 7 rows at y = 1.102886 + j 1.299038, centred.
  const auto cs = bump_lattice(21.0, 10.0, 0.0, false);
  ASSERT_EQ(cs.size(), 98u);
  EXPECT_NEAR(cs[0].y, 1.102886, kDeckDigits);
  EXPECT_NEAR(cs[14].y - cs[0].y, 1.299038, kDeckDigits);
  EXPECT_NEAR(cs[14].x, 0.75, kRoundOff);  // odd rows shifted by half a spacing
  // SS deck: Ly = 8 rows, periodic: 112 spheres, rows at 0.649519 + j 1.299038.
  const double ly = 8 * 1.5 * std::sqrt(3.0) / 2;
  const auto ss = bump_lattice(21.0, ly, 0.0, true);
  ASSERT_EQ(ss.size(), 112u);
  EXPECT_NEAR(ss[0].y, 0.649519, kDeckDigits);
  // Every sphere has 6 neighbours at 1.5 in the periodic lattice.
  for (std::size_t i = 0; i < ss.size(); i += 17) {
    int near = 0;
    for (const auto& o : ss) {
      double dx = ss[i].x - o.x, dy = ss[i].y - o.y;
      dx -= 21.0 * std::nearbyint(dx / 21.0);
      dy -= ly * std::nearbyint(dy / ly);
      near += std::abs(std::hypot(dx, dy) - 1.5) < 1e-9;
    }
    EXPECT_EQ(near, 6) << i;
  }
  EXPECT_THROW(bump_lattice(20.0, 10.0, 0.0, false), UsageError);  // not whole periods
  EXPECT_THROW(bump_lattice(21.0, 10.0, 0.0, true), UsageError);   // not whole rows
}

struct Rebound {
  double ratio = 0;
};

// Runs until body b has left the wall (its lowest point above z = 0.5 + margin again).
double rebound_ratio(System& sys, std::size_t b, double t_max) {
  const double v_in = sys.velocity()[b].z;
  bool touched = false;
  while (sys.time() < t_max) {
    sys.step();
    if (sys.max_overlap() > 0) touched = true;
    if (touched && sys.max_overlap() == 0) break;
  }
  return -sys.velocity()[b].z / v_in;
}

const char* kLiggghtsContact = R"(
[contact]
kn = 5e6
kt_over_kn = 0.2857142857142857
gamman_rate = 504.49472837456227
effective_mass = "translational"
damping_velocity = "half_step"
[run]
dt = 1e-5
)";

TEST(Setup, LiggghtsSphereOnWall) {
  // val_a: sphere d = 1, m = 1 at z = 0.6 with v = -1 onto a frictionless zplane 0; no
  // gravity. LIGGGHTS: v_out/v_in = 0.700493 (0.7004931574). Same scheme, same start: the
  // difference is round-off and the order of operations inside a step (1e-5).
  const std::string text = std::string(R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
gravity = false
[box]
lo = [-2.0, -2.0, -0.5]
hi = [2.0, 2.0, 3.0]
periodic = [false, false, false]
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
mu = 0.0
[[body]]
position = [0.0, 0.0, 0.6]
velocity = [0.0, 0.0, -1.0]
)") + kLiggghtsContact;
  System sys(custom_setup(scene::resolve(scene::from_toml(text, "val_a"))));
  EXPECT_NEAR(rebound_ratio(sys, 0, 0.4), 0.7004931574, kReboundDigits);
}

TEST(Setup, LiggghtsClumpAxisVerticalOnWall) {
  // val_b clump 1: R = 2 (3 spheres) with its axis along z, centre at z = 1.2 +- 5e-4 (the
  // insertion region), v = -1; one tip contact with meff = M. LIGGGHTS: 0.575621 (Monte Carlo
  // M = 2.374845; theory for its damping 0.574307). With the half-step dashpot the rebound
  // depends on where the contact starts between steps (test_contact_law: phase), and the
  // LIGGGHTS start is only known to 1e-3: we scan 20 start offsets over one step and require
  // LIGGGHTS's value inside our range, within 1e-4 of its nearest end. Our M = 2.375 exactly
  // changes e by ~1e-6.
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 20; ++k) {
    char pos[64];
    std::snprintf(pos, sizeof pos, "%.17g", 1.0 + 3e-5 + (k + 0.5) / 20 * 1e-5);  // free flight shortened
    const std::string text = std::string(R"(
[scene]
kind = "custom"
aspect_ratio = 2.0
gravity = false
[box]
lo = [-4.0, -2.0, -0.5]
hi = [4.0, 2.0, 4.0]
periodic = [false, false, false]
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
mu = 0.0
[[body]]
position = [-2.0, 0.0, )") + pos + R"(]
velocity = [0.0, 0.0, -1.0]
axis = [0.0, 0.0, 1.0]
)" + kLiggghtsContact;
    System sys(custom_setup(scene::resolve(scene::from_toml(text, "val_b"))));
    const double e = rebound_ratio(sys, 0, 0.6);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  std::printf("val_b clump 1: e over start phases %.6f .. %.6f (LIGGGHTS 0.575621)\n", lo, hi);
  EXPECT_LE(lo, 0.575621 + 1e-4) << lo << " .. " << hi;
  EXPECT_GE(hi, 0.575621 - 1e-4) << lo << " .. " << hi;
  // and the range brackets the continuous-time theory for this damping
  EXPECT_LT(lo, 0.574307);
  EXPECT_GT(hi, 0.574307);
}

TEST(Setup, LiggghtsClumpAxisHorizontalOnWall) {
  // val_b clump 2: axis along x at z = 0.7: three parallel contacts, M z'' = -3 kn z - 3 M
  // gamman z': theory 0.370772 (the README); LIGGGHTS 0.367319 (its Monte Carlo inertia is
  // not exactly symmetric: -0.9%). Ours is exactly symmetric: theory within the half-step
  // discretisation at dt = t_c/127 (0.5%).
  const std::string text = std::string(R"(
[scene]
kind = "custom"
aspect_ratio = 2.0
gravity = false
[box]
lo = [-4.0, -2.0, -0.5]
hi = [4.0, 2.0, 4.0]
periodic = [false, false, false]
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
mu = 0.0
[[body]]
position = [2.0, 0.0, 0.7]
velocity = [0.0, 0.0, -1.0]
axis = [1.0, 0.0, 0.0]
)") + kLiggghtsContact;
  System sys(custom_setup(scene::resolve(scene::from_toml(text, "val_b2"))));
  const double e = rebound_ratio(sys, 0, 0.6);
  EXPECT_TRUE(test::near_relative(e, 0.370772, 0.005)) << e;
  EXPECT_LT(norm(sys.angular_velocity(0)), 1e-9);  // symmetric: no spin
}

}  // namespace
}  // namespace rodflow::dem
