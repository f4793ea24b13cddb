// The engine (minimal_dem/system.h) against analytic answers: torque-free precession of a
// symmetric clump, a sphere rolling or sliding down a rough incline, an elastic frictionless
// clump gas in a periodic box (energy and momentum), a settled column (wall load = weight),
// results that do not depend on the thread count, and a non-finite position reported at its step.
#include "minimal_dem/system.h"

#include <omp.h>

#include <cmath>
#include <random>

#include "minimal_dem/setup.h"
#include "rodflow/common/error.h"
#include "rodflow/scene/scene.h"
#include "test_util.h"

namespace rodflow::dem {
namespace {

constexpr double kRoundOff = 1e-12;      // a few thousand steps of O(1) rotations or sums
constexpr double kAngleRoundOff = 1e-9;  // a rotation angle accumulated over many steps
constexpr double kPathRoundOff = 1e-9;   // a displacement of order 1 summed over ~1e3 steps

constexpr double kPi = 3.14159265358979323846;

scene::Scene custom(const std::string& toml) { return scene::resolve(scene::from_toml(toml, "test scene")); }

TEST(System, TorqueFreeSymmetricClumpPrecession) {
  // R = 2 clump, no contacts, no gravity: L is constant; in the body frame the transverse
  // angular velocity turns at ((I_x - I_p)/I_p) omega_x (docs/reference-values.md, tau = 0), and the
  // rotational energy is constant. 1e5 steps of dt = 1e-3.
  const scene::Scene s = custom(R"(
[scene]
kind = "custom"
aspect_ratio = 2.0
gravity = false
[run]
dt = 1e-5
[box]
lo = [-10.0, -10.0, -10.0]
hi = [10.0, 10.0, 10.0]
periodic = [false, false, false]
[[body]]
position = [0.0, 0.0, 0.0]
axis = [1.0, 0.0, 0.0]
angular_velocity = [3.0, 1.0, 0.0]
)");
  dem::Setup setup = custom_setup(s);
  setup.dt = 1e-3;  // no contacts: only the rotation is integrated
  System sys(setup);
  const Vec3 L0 = sys.angular_momentum()[0];
  const double E0 = sys.rotational_energy();
  const Vec3 I = sys.inertia(0);
  const int steps = 100000;
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    sys.step();
    if (k % 1000 == 0) worst = std::max(worst, std::abs(sys.rotational_energy() / E0 - 1));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(std::abs(sys.rotational_energy() / E0 - 1), 1e-6);
  EXPECT_LT(norm(sys.angular_momentum()[0] - L0), 1e-14 * norm(L0));
  // Body-frame angular velocity: omega_b = q^-1 omega q.
  const Quat q = sys.orientation()[0];
  const Quat qi{q.w, -q.x, -q.y, -q.z};
  const Vec3 wb = rotate(qi, sys.angular_velocity(0));
  const double t = steps * setup.dt;
  const double phi = (I.x - I.y) / I.y * 3.0 * t;
  EXPECT_NEAR(wb.x, 3.0, kRoundOff);
  // (omega_y + i omega_z) = (1 + 0 i) exp(i phi) (docs/reference-values.md; Euler's equations
  // d omega_y/dt = -Omega omega_z, d omega_z/dt = Omega omega_y, Omega = (I_x - I_p)/I_p omega_x).
  EXPECT_NEAR(std::hypot(wb.y, wb.z), 1.0, kRoundOff);
  const double got = std::atan2(wb.z, wb.y);
  const double want = std::remainder(phi, 2 * kPi);
  EXPECT_NEAR(std::remainder(got - want, 2 * kPi), 0.0, kAngleRoundOff) << "phi = " << phi;
}

// A sphere resting on a plane z = 0 under gravity tilted by psi (x down the slope).
double incline_acceleration(double psi_deg, double mu) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
psi_deg = %g
[box]
lo = [-10.0, -5.0, -1.0]
hi = [10.0, 5.0, 5.0]
periodic = [true, false, false]
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
mu = %g
[[body]]
position = [0.0, 0.0, %.17g]
)",
                psi_deg, mu, 0.5 - std::cos(psi_deg * kPi / 180) / 5e6);
  System sys(custom_setup(custom(buf)));
  const double T = 0.5;
  const auto steps = static_cast<std::int64_t>(std::llround(T / sys.dt()));
  sys.run(steps);
  return 2 * sys.unwrapped_position(0).x / (sys.time() * sys.time());
}

TEST(System, SphereRollsDownRoughIncline) {
  // tan(30 deg) = 0.577 <= 3.5 mu = 1.75: rolling without slip, a = (5/7) g sin(theta).
  // The tangential spring only adds a tiny oscillation (amplitude F_t/k_t ~ 1e-7 d): 1e-3.
  EXPECT_TRUE(test::near_relative(incline_acceleration(30, 0.5), 5.0 / 7.0 * 0.5, 1e-3));
  // tan(60 deg) = 1.73 > 3.5 mu = 0.35: sliding, a = g (sin - mu cos).
  EXPECT_TRUE(test::near_relative(incline_acceleration(60, 0.1), std::sin(kPi / 3) - 0.1 * 0.5, 1e-3));
}

// n R = 2 clumps at random non-overlapping places in a periodic box, random velocities.
// The insertion region is box x box x height (height = box when 0); refuses a packing that
// random sequential insertion cannot reach.
dem::Setup clump_gas(int n, double box, double restitution, double mu, std::uint32_t seed, double speed = 1.0,
                     double height = 0.0) {
  if (height == 0) height = box;
  if (n * 4.52 > 0.3 * box * box * height) throw std::logic_error("clump_gas: too dense for random insertion");
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"(
[scene]
kind = "custom"
aspect_ratio = 2.0
gravity = false
mu_p = %g
[contact]
restitution = %g
[box]
lo = [0.0, 0.0, 0.0]
hi = [%g, %g, %g]
periodic = [true, true, true]
)",
                mu, restitution, box, box, box);
  scene::Scene s = scene::from_toml(buf, "gas");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  std::vector<Vec3> centres;
  Vec3 p_total;
  while (static_cast<int>(s.bodies.size()) < n) {
    const Vec3 c{u(rng) * box, u(rng) * box, u(rng) * height};
    bool ok = true;
    for (const Vec3& o : centres) {
      Vec3 d = c - o;
      for (int a = 0; a < 2; ++a) d[a] -= box * std::nearbyint(d[a] / box);
      if (height == box) d[2] -= box * std::nearbyint(d[2] / box);
      ok = ok && norm(d) > 2.05;  // circumscribed spheres of the R = 2 rods do not touch
    }
    if (!ok) continue;
    centres.push_back(c);
    scene::Body b;
    b.position = {c.x, c.y, c.z};
    b.velocity = {speed * g(rng), speed * g(rng), speed * g(rng)};
    b.angular_velocity = {speed * g(rng), speed * g(rng), speed * g(rng)};
    const Vec3 a = {g(rng), g(rng), g(rng)};
    const double an = norm(a);
    b.axis = {a.x / an, a.y / an, a.z / an};
    p_total += Vec3{b.velocity[0], b.velocity[1], b.velocity[2]};
    s.bodies.push_back(b);
  }
  for (auto& b : s.bodies)  // zero total momentum (equal masses)
    for (int a = 0; a < 3; ++a) b.velocity[a] -= p_total[a] / n;
  return custom_setup(scene::resolve(s));
}

TEST(System, ElasticFrictionlessClumpGasConservesEnergyAndMomentum) {
  // e = 1, mu = 0: total energy (translational + rotational + springs) is conserved by the
  // symplectic scheme up to O(dt^2) fluctuations during contacts; drift < 1e-3 over 20000 steps
  // at dt = t_c/50. Momentum: pair forces are equal and opposite, so only round-off.
  // Speeds ~10 sqrt(gd): about one collision per body in the run; overlaps stay below
  // v / sqrt(kn/m_eff) = 0.005 d.
  System sys(clump_gas(60, 12.0, 1.0, 0.0, 7, 10.0));
  auto energy = [&] { return sys.kinetic_energy() + sys.rotational_energy() + sys.elastic_energy(); };
  const double E0 = energy();
  const double p_scale = 60 * 10 * sys.mass(0);  // n bodies at speed 10
  double worst = 0;
  std::int64_t collisions = 0;
  for (int k = 0; k < 20000; ++k) {
    sys.step();
    if (k % 20 == 0) {
      worst = std::max(worst, std::abs(energy() / E0 - 1));
      collisions += sys.contacts();
    }
  }
  EXPECT_GT(collisions, 100);  // the gas did collide (contact-samples, 20 steps apart)
  EXPECT_LT(worst, 1e-3) << worst;
  EXPECT_LT(norm(sys.total_momentum()), 1e-12 * p_scale) << norm(sys.total_momentum());
}

// R = 2 clumps dropped on a plane in a box periodic in x and y, with damping and friction.
// Soft contacts (kn = 1e5, dt = t_c/50 = 2.2e-4) make it 7 times cheaper than kn = 5e6; the
// wall load does not depend on kn.
dem::Setup column(int n) {
  dem::Setup setup = clump_gas(n, 6.0, 0.7, 0.3, 3, 1.0, 14.0);
  setup.law.normal.kn = 1e5;
  setup.law.tangential.kt = 1e5 * 2 / 7;
  setup.dt = kPi * 1.006424 * std::sqrt(setup.templates[0].mass / 2 / 1e5) / 50;
  setup.domain.periodic[2] = false;
  setup.domain.lo.z = -1;
  setup.domain.hi.z = 40;
  setup.gravity = {0, 0, -1};
  for (std::size_t b = 0; b < setup.bodies.size(); ++b) {
    setup.bodies[b].position.z += 1.0;  // above the floor
    setup.bodies[b].velocity = 0.1 * setup.bodies[b].velocity;
  }
  setup.planes.push_back({"floor", {0, 0, 0}, {0, 0, 1}, 0.3});
  return setup;
}

TEST(System, SettledColumnWallLoadEqualsWeight) {
  // 25 clumps settle for t = 16; then the floor carries the weight: the mean wall force over
  // t = 16..20 is M g up to the change of the bodies' momentum over that window divided by
  // its length (momentum balance), which for the residual rattling (|v| < 0.05) is below
  // 1% of M g. A window of only 0.1 time units (500 steps) ended in a late rearrangement on
  // some round-off paths (2.3% off), hence the longer settle and window.
  System sys(column(25));
  double weight = 0;
  for (std::size_t b = 0; b < sys.bodies(); ++b) weight += sys.mass(b);
  sys.run(static_cast<std::int64_t>(16.0 / sys.dt()));
  const auto window = static_cast<std::int64_t>(4.0 / sys.dt());
  double load = 0;
  for (std::int64_t k = 0; k < window; ++k) {
    sys.step();
    load += sys.plane_report(0).force.z;
  }
  load /= static_cast<double>(window);
  EXPECT_LT(sys.kinetic_energy() / weight, 1e-3);
  EXPECT_TRUE(test::near_relative(-load / weight, 1.0, 0.01)) << -load << " vs " << weight;
}

TEST(System, ResultsDoNotDependOnThreadCount) {
  // Forces are summed per sphere and per body in a fixed order: bit-identical trajectories.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    // 300 frictional, damped clumps (900 spheres: above the engine's parallel threshold).
    System sys(clump_gas(300, 18.0, 0.7, 0.3, 11, 10.0));
    sys.run(3000);
    return sys;
  };
  const System a = run(1), b = run(2);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(a.bodies(), b.bodies());
  std::int64_t same = 0;
  for (std::size_t i = 0; i < a.bodies(); ++i) {
    same += a.position()[i].x == b.position()[i].x && a.position()[i].z == b.position()[i].z &&
            a.angular_momentum()[i].y == b.angular_momentum()[i].y;
  }
  EXPECT_EQ(same, static_cast<std::int64_t>(a.bodies()));
  EXPECT_GT(a.contacts(), 0);
  EXPECT_GT(b.parallel_steps(), 0);  // the team of two ran (the first runs of steps use all threads)
}

// Two spheres crossing an open box at 10 sqrt(gd), no gravity, no contacts: 5e-4 d per step.
const char* kFastSpheres = R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
gravity = false
[run]
dt = 5e-5
run_time = 0.25
[box]
lo = [-50.0, -50.0, -50.0]
hi = [50.0, 50.0, 50.0]
periodic = [false, false, false]
[[body]]
position = [0.0, 0.0, 0.0]
velocity = [10.0, 0.0, 0.0]
[[body]]
position = [0.0, 3.0, 0.0]
velocity = [-10.0, 0.0, 0.0]
)";

TEST(System, SkinGuardFlagsAStaleVerletList) {
  const scene::Scene s = custom(kFastSpheres);
  const std::int64_t steps = std::llround(s.run_time / s.dt);
  const double step_move = 10.0 * s.dt;
  {  // checked every step (the default): the list is rebuilt before it goes stale
    System sys(custom_setup(s));
    sys.run(steps);
    EXPECT_GT(sys.neighbor_builds(), 3u);  // 0.5 d per 1000 steps, skin/2 = 0.15 d
    EXPECT_EQ(sys.skin_guard().events, 0);
  }
  // Checked every k steps: at each check the spheres moved k * 5e-4 = 0.5 d > skin/2 + one
  // step, so every check is an event.
  const int k = 1000;
  System sys(custom_setup(s));
  sys.set_neighbor_check_every(k);
  sys.run(steps);
  const auto& g = sys.skin_guard();
  EXPECT_EQ(g.events, steps / k);
  EXPECT_NEAR(g.first_time, k * s.dt, kRoundOff);
  EXPECT_NEAR(g.first_displacement, k * step_move, kPathRoundOff);  // straight lines
  EXPECT_NEAR(g.first_step_bound, step_move, kRoundOff);
  EXPECT_NEAR(g.worst_displacement, k * step_move, kPathRoundOff);
  EXPECT_THROW(sys.set_neighbor_check_every(0), rodflow::UsageError);
}

TEST(System, ANonFinitePositionStopsTheRunAtItsStep) {
  // A NaN velocity (what a blown-up contact leaves) makes the body's position NaN at the first
  // drift: the displacement check of that step reports it, instead of a maximum that skips NaN.
  dem::Setup setup = custom_setup(custom(kFastSpheres));
  setup.bodies[1].velocity.x = std::nan("");
  System sys(setup);
  try {
    sys.run(3);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_STREQ(e.what(), "minimal_dem: non-finite sphere position at step 1");
  }
}

TEST(System, GravityChangeIsBookedInTheLedger) {
  // One resting sphere, gravity turned from -z to 30 deg: the potential energy -M g . x jumps
  // by -M dg . x, booked in gravity_work, so E + gravity_work is continuous across the change.
  const scene::Scene s = custom(R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
[box]
lo = [-5.0, -5.0, -5.0]
hi = [5.0, 5.0, 5.0]
periodic = [false, false, false]
[[body]]
position = [1.5, 0.5, 2.0]
)");
  System sys(custom_setup(s));
  const double e_before = sys.potential_energy(), m = sys.mass(0);
  const double psi = 30 * kPi / 180;
  sys.set_gravity({std::sin(psi), 0, -std::cos(psi)});
  const double want = -m * (std::sin(psi) * 1.5 + (1 - std::cos(psi)) * 2.0);  // -M (g_new - g_old) . x
  EXPECT_NEAR(sys.gravity_work(), want, kRoundOff);
  EXPECT_NEAR(sys.potential_energy() - e_before, sys.gravity_work(), kRoundOff);
}

}  // namespace
}  // namespace rodflow::dem
