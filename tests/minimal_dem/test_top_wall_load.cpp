// The top wall's prescribed load (scene [top_wall] load = "pressure"; minimal_dem/preparation.h,
// system.h): a free wall pushed by a constant force accelerates under that force in place of its
// weight; and the paper's SS cell without gravity (App. B; gravity_free_shear.h), confined at the
// gravity case's top stress, carries the set load on average (to 1%, and to round-off once the
// wall's momentum change is counted) and shears uniformly across the bulk.
#include <cmath>
#include <vector>

#include "minimal_dem/preparation.h"
#include "minimal_dem/setup.h"
#include "rodflow/scene/scene.h"
#include "gravity_free_shear.h"
#include "test_util.h"

namespace rodflow::dem {
namespace {

constexpr double kRoundOff = 1e-12;  // a velocity of order 1 summed over 1000 equal half-kicks

// A free wall alone (no grain to touch): v_z(t) = -(load / M_w) t whatever the gravity, and the
// weight case falls at g.
TEST(TopWallLoad, FreeWallAcceleratesUnderTheLoadInPlaceOfItsWeight) {
  auto fall = [](std::optional<double> load) {
    dem::Setup setup;
    setup.domain.lo = {0, 0, -10};
    setup.domain.hi = {6, 6, 10};
    setup.domain.periodic = {true, false, false};
    setup.gravity = {0, 0, -1};
    setup.dt = 1e-3;
    BumpyWallSpec wall;
    wall.name = "top";
    wall.spheres = bump_lattice(6, 6, 5.0, false);
    wall.motion = WallMotion::kFreeZ;
    wall.mass = 4.0;
    wall.load = load;
    setup.bumpy.push_back(wall);
    System sys(setup);
    sys.run(1000);
    return sys.bumpy_report(0).velocity.z;
  };
  EXPECT_NEAR(fall(10.0), -10.0 / 4.0 * 1.0, kRoundOff);  // t = 1000 dt = 1
  EXPECT_NEAR(fall(std::nullopt), -1.0, kRoundOff);
}

// The SS cell without gravity of gravity_free_shear.h, measured over its window: every step's
// force of the grains on the wall, and the bodies' (z, v_x) every 0.25. About 10 s on one core.
struct LoadedShear {
  double load = 0;        // P Lx Ly
  double mean_force = 0;  // time average of the grains' force on the wall
  double momentum_force = 0;  // what the wall's momentum change says it is: load + M_w dv_z / T
  double top_z = 0;       // mean height of the wall's sphere centres
  double gravity_after = -1;
  std::vector<double> z, vx;
};

LoadedShear loaded_shear() {
  const scene::Scene s = test::gravity_free_shear();
  Run run(s);
  System& sys = run.system();
  LoadedShear r;
  r.load = scene::top_wall_load_force(s);
  const auto steps = [&](double t) { return static_cast<std::int64_t>(std::llround(t / s.dt)); };
  run.advance(steps(test::kGravityFreeWindowStart));
  const std::int64_t window = run.total_steps() - sys.steps_done(), sample_every = steps(0.25);
  double force = 0, top = 0;
  const WallReport start = sys.bumpy_report(1);
  for (std::int64_t k = 1; k <= window; ++k) {
    run.advance(1);
    const WallReport w = sys.bumpy_report(1);
    force += w.force.z;
    top += w.position.z;
    if (k % sample_every == 0)
      for (std::size_t b = 0; b < sys.bodies(); ++b) {
        r.z.push_back(sys.position()[b].z);
        r.vx.push_back(sys.velocity()[b].x);
      }
  }
  const WallReport end = sys.bumpy_report(1);
  const double T = static_cast<double>(window) * s.dt, mass = sys.setup().bumpy[1].mass;
  r.mean_force = force / static_cast<double>(window);
  // Velocity Verlet sums the wall's accelerations (F - load)/M_w exactly (the trapezoid rule):
  // v_end - v_start = dt sum_k a_k + dt/2 (a_start - a_end).
  r.momentum_force = r.load + mass * (end.velocity.z - start.velocity.z) / T - 0.5 * s.dt * (start.force.z - end.force.z) / T;
  r.top_z = top / static_cast<double>(window);
  r.gravity_after = norm(sys.setup().gravity);
  return r;
}

// Least-squares slope of v_x against z over the samples with z in [lo, hi).
double shear_rate(const LoadedShear& r, double lo, double hi) {
  double n = 0, sz = 0, sv = 0, szz = 0, szv = 0;
  for (std::size_t i = 0; i < r.z.size(); ++i) {
    if (r.z[i] < lo || r.z[i] >= hi) continue;
    n += 1;
    sz += r.z[i];
    sv += r.vx[i];
    szz += r.z[i] * r.z[i];
    szv += r.z[i] * r.vx[i];
  }
  return (szv - sz * sv / n) / (szz - sz * sz / n);
}

// One test (one run of about 10 s): each TEST is a process of its own under ctest.
TEST(TopWallLoad, GravityFreeShearCarriesTheLoadAndShearsUniformly) {
  const LoadedShear r = loaded_shear();
  EXPECT_EQ(r.gravity_after, 0.0);  // switched off when the drive started
  // P = M_w g/(Lx Ly) with M_w = 1.2 x 400 nominal grain masses: the load is 480 m g.
  constexpr double kLoadRoundOff = 1e-9;  // 1.2 x 400 / (Lx Ly) x Lx Ly
  EXPECT_NEAR(r.load, 480.0, kLoadRoundOff);
  // The wall moves under the grains' force minus the load and nothing else: its momentum change
  // over the window accounts for the mean force to round-off (a weight or a missing load would
  // be off by 480).
  constexpr double kSumRoundOff = 1e-9;  // relative: 1.1e5 forces of order 500 summed
  EXPECT_TRUE(test::near_relative(r.mean_force, r.momentum_force, kSumRoundOff)) << r.mean_force << " vs " << r.momentum_force;
  // So the mean force is the load up to M_w dv_z / T: the wall's vertical velocity varies by
  // about 0.1 (rms), i.e. 480 x 0.1 x sqrt(2) / 40 = 0.35% of the load over T = 40; the bound is 1%.
  constexpr double kLoadBalance = 0.01;
  EXPECT_TRUE(test::near_relative(r.mean_force, r.load, kLoadBalance)) << r.mean_force << " vs " << r.load;

  // Bulk: 2 d clear of the bottom bumps (centres at z = 0) and of the wall's spheres, split in a
  // lower and an upper half.
  const double lo = 2.0, hi = r.top_z - 2.0, mid = 0.5 * (lo + hi);
  ASSERT_GT(hi - lo, 4.0) << "bed too thin: top wall at " << r.top_z;
  const double lower = shear_rate(r, lo, mid), upper = shear_rate(r, mid, hi), whole = shear_rate(r, lo, hi);
  // Without gravity the normal stress is the same at every height, so is the shear rate: the two
  // halves agreed within 2% when this test was written. With gravity the same cell localises the
  // shear under the driven wall (upper/lower slope 2.9, measured), so 10% tells the two apart
  // with room for the round-off paths of other machines.
  constexpr double kUniformShear = 0.10;
  EXPECT_TRUE(test::near_relative(upper / lower, 1.0, kUniformShear)) << "lower " << lower << ", upper " << upper;
  // The bulk carries the drive: most of V / h (the rest slips at the bumpy walls).
  const double nominal = 5.0 / r.top_z;
  EXPECT_GT(whole, 0.5 * nominal) << whole << " vs V/h = " << nominal;
  EXPECT_LT(whole, 1.2 * nominal) << whole << " vs V/h = " << nominal;
}

}  // namespace
}  // namespace rodflow::dem
