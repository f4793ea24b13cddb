// Preset scenes (minimal_dem/preparation.h): walls and insertion of cs, ss, ssh, the stage
// changes (top wall placed at z_max + 1.2 and released, bottom driven), and `rodflow
// simulate` end to end: the trajectory reads back, and the overlap guard stops a run with a
// clear error while keeping the frames written.
#include "minimal_dem/preparation.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "rodflow/schema/h5md_file.h"
#include "test_util.h"

namespace rodflow::dem {
namespace {

constexpr double kRoundOff = 1e-12;      // a few operations on O(1) doubles
constexpr double kMassRoundOff = 1e-9;   // a wall mass of order 1e3 from sums
constexpr double kOneStepMove = 1e-3;    // the wall moved by at most one step since its placement
constexpr double kCsvDigits = 1e-7;      // relative: the energy printed as CSV text and read back

scene::Scene small(scene::Kind kind, int n) {
  scene::Scene s = scene::preset(kind);
  s.lx = 21;
  s.n_particles = n;
  s.settle_time = 0.004;
  s.prep_time = kind == scene::Kind::kSsh ? 0.002 : 0.0;
  s.run_time = 0.004;
  s.output_interval = 0.002;
  s.dt = 2e-5;
  return scene::resolve(s);
}

TEST(Preparation, ConfinedShearCell) {
  const scene::Scene s = small(scene::Kind::kCs, 300);
  dem::Run run(s);
  const System& sys = run.system();
  EXPECT_EQ(sys.bodies(), 300u);
  ASSERT_EQ(sys.bumpy_walls(), 2u);
  EXPECT_EQ(sys.setup().bumpy[0].spheres.size(), 98u);  // 14 x 7, as the LIGGGHTS deck
  EXPECT_EQ(sys.planes(), 2u);                          // sidewalls
  EXPECT_NEAR(sys.setup().bumpy[1].mass, 1.2 * 300 * 2.375, kMassRoundOff);
  EXPECT_EQ(sys.max_overlap(), 0.0);  // insertion without overlaps (walls included)
  EXPECT_EQ(run.walls().size(), 4u);
  EXPECT_EQ(run.stage(), "settle");
  run.advance(run.total_steps() / 2);  // to the end of settling: top wall placed, drive on
  EXPECT_EQ(run.stage(), "drive");
  double zmax = -1e9;
  for (std::size_t b = 0; b < sys.bodies(); ++b)
    zmax = std::max(zmax, sys.position()[b].z + 0.5 * std::abs(body_x(sys.orientation()[b]).z));
  EXPECT_NEAR(sys.bumpy_report(1).position.z, zmax + 1.2, kOneStepMove);  // moved by at most one step since
  EXPECT_EQ(sys.bumpy_report(0).velocity.x, 1.0);
  EXPECT_GT(run.settle_kinetic_energy(), 0);
  run.advance(10);
  EXPECT_LT(sys.bumpy_report(1).velocity.z, 0);  // free in z, falling under its weight
  EXPECT_EQ(sys.bumpy_report(1).velocity.x, 0.0);
  EXPECT_NEAR(run.shear_start(), 0.004, kRoundOff);
}

TEST(Preparation, SimpleShearAndHeap) {
  const scene::Scene ss = small(scene::Kind::kSs, 200);
  dem::Run a(ss);
  EXPECT_EQ(a.system().planes(), 0u);  // no sidewalls
  EXPECT_TRUE(a.system().domain().periodic[1]);
  EXPECT_EQ(a.system().setup().bumpy[0].spheres.size(), 112u);  // 14 x 8 rows, periodic in y
  a.advance(a.total_steps() / 2 + 1);
  EXPECT_EQ(a.system().bumpy_report(1).velocity.x, 1.0);  // the top wall drives
  EXPECT_EQ(a.system().bumpy_report(0).velocity.x, 0.0);

  scene::Scene h = small(scene::Kind::kSsh, 200);
  dem::Run b(h);
  EXPECT_EQ(b.system().bumpy_walls(), 1u);  // no top wall
  for (std::size_t i = 0; i < b.system().bodies(); ++i) EXPECT_NEAR(body_x(b.system().orientation()[i]).x, 1.0, kRoundOff);
  b.advance(200);  // end of settling: the preparation slope
  EXPECT_EQ(b.stage(), "prep");
  EXPECT_NEAR(b.system().setup().gravity.x, std::sin(60 * geometry::kPi / 180), kRoundOff);
  b.advance(100);
  EXPECT_EQ(b.stage(), "drive");
  EXPECT_NEAR(b.system().setup().gravity.x, std::sin(42 * geometry::kPi / 180), kRoundOff);
}

TEST(Preparation, EnergyLedgerClosesAcrossSlopeChanges) {
  // ssh with elastic (e = 1: no dashpot), frictionless (mu = 0) grains on fixed walls: nothing
  // dissipates, so E0 + wall_work + gravity_work - E must stay at the integrator's error while
  // gravity turns from (0, 0, -1) to psi = 60 deg and then to 42 deg. Each change makes the
  // potential energy -M g . x jump by -M dg . x (~ M g Lx/2 sin psi ~ 1e3 here), which
  // gravity_work books; without it the ledger would be off by that jump.
  scene::Scene s = scene::preset(scene::Kind::kSsh);
  s.lx = 21;
  s.n_particles = 60;
  s.kn = 2e5;  // soft: dt = t_c/50 ~ 1.6e-4
  s.restitution = 1.0;
  s.mu_p = 0;
  s.mu_w = 0;
  s.settle_time = 0.6;
  s.prep_time = 0.2;
  s.run_time = 0.2;
  s = scene::resolve(s);
  dem::Run run(s);
  const System& sys = run.system();
  auto energy = [&] { return sys.kinetic_energy() + sys.rotational_energy() + sys.potential_energy() + sys.elastic_energy(); };
  const double e0 = energy();
  double worst = 0, scale = 0;
  std::vector<std::string> stages;
  const std::int64_t chunk = 50;
  for (std::int64_t done = 0; done < run.total_steps(); done += chunk) {
    run.advance(std::min(chunk, run.total_steps() - done));
    const double ledger = e0 + sys.wall_work() + sys.gravity_work() - energy();
    worst = std::max(worst, std::abs(ledger));
    scale = std::max(scale, sys.kinetic_energy() + sys.rotational_energy());
    if (stages.empty() || stages.back() != run.stage()) stages.push_back(run.stage());
  }
  ASSERT_EQ(stages, (std::vector<std::string>{"settle", "prep", "drive"}));
  EXPECT_GT(sys.contacts(), 0);  // the grains do collide (the integrator's error is tested)
  const double jumps = std::abs(sys.gravity_work());
  EXPECT_GT(jumps, 100.0);
  // Velocity Verlet at dt = t_c/50 is off by O((pi/50)^2) ~ 4e-3 of the energy stored in the
  // contacts in progress and returns it when they end; 1e-3 of the kinetic energy bounds it.
  EXPECT_LT(worst, 1e-3 * scale) << "jumps " << jumps << " kinetic scale " << scale;
}

TEST(Simulate, WritesATrajectoryThatReadsBack) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_rodflow("scene --preset cs --set lx=21 --set n_particles=100 --set settle_time=0.004 "
                              "--set run_time=0.004 --set output_interval=0.002 --set dt=2e-5 -o " +
                                  (dir / "s.toml").string(),
                              &out),
            0)
      << out;
  ASSERT_EQ(test::run_rodflow("simulate " + (dir / "s.toml").string() + " -o " + (dir / "t.h5").string() + " --threads 1",
                              &out),
            0)
      << out;
  schema::TrajectoryReader r(dir / "t.h5");
  EXPECT_EQ(r.frames(), 5u);  // t = 0, 0.002, ..., 0.008
  EXPECT_EQ(r.header().bodies(), 100u);
  EXPECT_EQ(r.header().scene.string("drive", ""), "bottom");
  EXPECT_EQ(r.header().scene.number("sidewalls", -1), 1.0);
  EXPECT_NEAR(r.header().scene.number("shear_start", -1), 0.004, kRoundOff);
  ASSERT_EQ(r.header().walls.size(), 4u);
  EXPECT_EQ(r.header().walls[1].name, "top");
  const auto last = r.read(r.frames() - 1);
  EXPECT_EQ(last.walls[0].velocity[0], 1.0);  // bottom driven at V
  EXPECT_EQ(test::run_rodflow("inspect " + (dir / "t.h5").string(), &out), 0) << out;
  // --observables: a header line and one CSV row per frame, the last with the reader's values.
  ASSERT_EQ(test::run_rodflow("inspect --observables " + (dir / "t.h5").string(), &out), 0) << out;
  const std::size_t head = out.find("time,kinetic_energy,");
  ASSERT_NE(head, std::string::npos) << out;
  std::istringstream table(out.substr(head));
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(table, line))
    if (!line.empty()) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1 + r.frames()) << out;
  const double ke = std::stod(lines.back().substr(lines.back().find(',') + 1));
  EXPECT_TRUE(test::near_relative(ke, last.observables[0], kCsvDigits));
  EXPECT_EQ(r.header().observables[0], "kinetic_energy");
}

TEST(Simulate, OverlapGuardStopsAndKeepsFrames) {
  // Two spheres meet head on at 1 sqrt(gd); the overlap reaches ~2e-4 d > overlap_limit = 1e-5.
  test::TempDir dir;
  std::ofstream(dir / "c.toml") << R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
gravity = false
[run]
run_time = 0.1
output_interval = 0.01
overlap_limit = 1e-5
[box]
lo = [-5.0, -5.0, -5.0]
hi = [5.0, 5.0, 5.0]
periodic = [false, false, false]
[[body]]
position = [0.0, 0.0, 1.03]
velocity = [0.0, 0.0, -1.0]
[[body]]
position = [0.0, 0.0, 0.0]
)";
  std::string out;
  EXPECT_EQ(test::run_rodflow("simulate " + (dir / "c.toml").string() + " -o " + (dir / "c.h5").string(), &out), 1) << out;
  EXPECT_NE(out.find("overlap_limit"), std::string::npos) << out;
  schema::TrajectoryReader r(dir / "c.h5");
  EXPECT_GE(r.frames(), 3u);  // t = 0, 0.01, 0.02 were written before the contact at t = 0.03
}

TEST(Simulate, SkinGuardWarnsOnceAndCounts) {
  // Two spheres at 10 sqrt(gd) (5e-4 d per step), the list checked every 1000 steps: each
  // check finds a sphere 0.5 d from where the list was built, more than skin/2 + one step.
  test::TempDir dir;
  std::ofstream(dir / "f.toml") << R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
gravity = false
[run]
dt = 5e-5
run_time = 0.25
output_interval = 0.05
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
  std::string out;
  const std::string base = "simulate " + (dir / "f.toml").string() + " -o " + (dir / "f.h5").string();
  ASSERT_EQ(test::run_rodflow(base, &out), 0) << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  EXPECT_NE(out.find("skin guard events 0"), std::string::npos) << out;
  std::filesystem::remove(dir / "f.h5");
  ASSERT_EQ(test::run_rodflow(base + " --neighbor-check-every 1000", &out), 0) << out;
  const auto first = out.find("warning");
  ASSERT_NE(first, std::string::npos) << out;
  EXPECT_EQ(out.find("warning", first + 1), std::string::npos) << "warned more than once: " << out;
  EXPECT_NE(out.find("at t = 0.05 a sphere had moved 0.5 d"), std::string::npos) << out;
  const std::int64_t checks = std::llround(0.25 / 5e-5) / 1000;
  EXPECT_NE(out.find("skin guard events " + std::to_string(checks)), std::string::npos) << out;
}

}  // namespace
}  // namespace rodflow::dem
