// A bed repeated along x (minimal_dem/tiling.h) and System::restart_contacts: the copies sit
// one box length apart, feel the same forces, the long run keeps the stage and the walls'
// motion, and a bed that is not `copies` times as long is refused.
#include "minimal_dem/tiling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rodflow/common/error.h"

namespace rodflow::dem {
namespace {

constexpr double kShiftRoundOff = 1e-12;  // x + k Lx for x, Lx of order 10-100
// Forces on a body and on its copy: the same neighbourhood, positions that differ by the
// round-off of x + Lx (1e-14 d) times stiffnesses of 5e6 and sums of a few contacts.
constexpr double kCopyForce = 1e-4;
constexpr double kSumRoundOff = 1e-10;  // relative: a sum of 1000 positive terms in another order

scene::Scene bed(int copies) {
  scene::Scene s = scene::preset(scene::Kind::kCs);
  s.lx = 21.0 * copies;
  s.n_particles = 200 * copies;
  s.settle_time = 0.02;
  s.run_time = 0.01;
  s.dt = 2e-5;
  return scene::resolve(s);
}

dem::Run settled_small() {
  dem::Run small(bed(1));
  small.advance(small.total_steps() * 2 / 3 + 20);  // settled and driven for some steps
  return small;
}

TEST(Tiling, CopiesSitOneBoxApartAndFeelTheSameForces) {
  const dem::Run small = settled_small();
  ASSERT_EQ(small.stage(), "drive");
  dem::Run large(bed(3));
  tile_along_x(small, large, 3);
  const System& a = small.system();
  const System& b = large.system();
  const std::size_t nb = a.bodies();
  EXPECT_EQ(large.stage(), "drive");
  EXPECT_EQ(b.steps_done(), a.steps_done());
  for (std::size_t i = 0; i < nb; ++i)
    for (int k = 1; k < 3; ++k) {
      const std::size_t j = k * nb + i;
      EXPECT_NEAR(b.position()[j].x, b.position()[i].x + k * 21.0, kShiftRoundOff);
      EXPECT_EQ(b.position()[j].z, b.position()[i].z);
      EXPECT_NEAR(b.force()[j].z, b.force()[i].z, kCopyForce);
      EXPECT_NEAR(b.torque()[j].y, b.torque()[i].y, kCopyForce);
    }
  EXPECT_NEAR(b.kinetic_energy(), 3 * a.kinetic_energy(), kSumRoundOff * b.kinetic_energy());
  EXPECT_EQ(b.max_overlap(), a.max_overlap());  // the same pairs at the same distances
  // The walls: the bottom driven as in the small bed, the top free in z with three times the mass.
  EXPECT_EQ(b.bumpy_report(0).velocity.x, a.bumpy_report(0).velocity.x);
  EXPECT_NEAR(b.bumpy_report(1).position.z, a.bumpy_report(1).position.z, kShiftRoundOff);  // a mean over more spheres
  EXPECT_NEAR(b.setup().bumpy[1].mass, 3 * a.setup().bumpy[1].mass, kSumRoundOff * b.setup().bumpy[1].mass);
  large.advance(200);
  EXPECT_LT(b.max_overlap(), 0.05);  // runs on as a dense bed
}

TEST(Tiling, RestartContactsKeepsTheOverlapsAndForgetsTheSprings) {
  dem::Run run = settled_small();
  System& sys = run.system();
  const double overlap = sys.max_overlap();
  const std::int64_t contacts = sys.contacts();
  sys.restart_contacts();
  EXPECT_EQ(sys.max_overlap(), overlap);
  EXPECT_EQ(sys.contacts(), contacts);
  run.advance(100);
  EXPECT_LT(sys.max_overlap(), 0.05);
}

TEST(Tiling, RefusesABedOfAnotherLength) {
  const dem::Run small = settled_small();
  dem::Run large(bed(2));
  EXPECT_THROW(tile_along_x(small, large, 3), DataError);
}

}  // namespace
}  // namespace rodflow::dem
