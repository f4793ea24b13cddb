// The contact law (minimal_dem/contact_law.h) alone and in binary impacts through the engine:
// restitution and contact time against the damped linear oscillator, the two damping-velocity
// rules, the contact-point effective mass, and oblique impacts with friction (Chung & Ooi,
// Granular Matter 13 (2011) 643: sliding limits, and angular momentum about the contact point).
#include "minimal_dem/contact_law.h"

#include <cmath>

#include "minimal_dem/setup.h"
#include "minimal_dem/system.h"
#include "rodflow/scene/scene.h"
#include "test_util.h"

namespace rodflow::dem {
namespace {

constexpr double kFiveDigits = 5e-6;       // zeta(0.7) = 0.11281 is quoted to five digits
constexpr double kQuotedTc1 = 1e-6;        // t_c = 1.414e-3 quoted to four digits
constexpr double kQuotedTc05 = 1e-7;       // t_c = 9.998e-4 quoted to four digits
constexpr double kRoundOff = 1e-15;        // one spring update, a few operations on O(1) doubles
constexpr double kDtRoundOff = 1e-12;      // dt of order 1e-5 computed from t_c
constexpr double kMomentumRoundOff = 1e-13;  // sums over a few thousand steps of O(1) impulses
constexpr double kStepsInContact = 2;      // a contact measured in whole steps: within 2 dt
constexpr double kNormalReboundShare = 0.003;  // of v_n: the rebound's start and end fall between steps
constexpr double kSlidingShare = 1e-3;     // of the friction impulse: the time discretisation (e = 1)
constexpr double kLeverBound = 5e-4;       // see the comment at its use

constexpr double kPi = 3.14159265358979323846;

System make(const std::string& toml) {
  return System(custom_setup(scene::resolve(scene::from_toml(toml, "test scene"))));
}

struct Impact {
  double v_in = 0, v_out = 0;  // normal velocity of body 0 before and after
  double contact_time = 0;
  Vec3 v_after, w_after;
};

// Runs until body 0's contact has opened again; contact = any overlap.
Impact run_impact(System& sys, Vec3 normal, double t_max) {
  Impact r;
  r.v_in = dot(sys.velocity()[0], normal);
  bool touched = false;
  double start = 0;
  while (sys.time() < t_max) {
    sys.step();
    const bool in = sys.max_overlap() > 0;
    if (in && !touched) {
      touched = true;
      start = sys.time();
    }
    if (touched && !in) {
      r.contact_time = sys.time() - start;
      break;
    }
  }
  r.v_out = dot(sys.velocity()[0], normal);
  r.v_after = sys.velocity()[0];
  r.w_after = sys.angular_velocity(0);
  return r;
}

// Damped oscillator: t_c = pi / sqrt(kn/m - (gamma/2m)^2); e = exp(-gamma t_c / 2m).
double oscillator_tc(double kn, double m, double e) {
  const double zeta = scene::damping_ratio(e);
  const double gamma = 2 * zeta * std::sqrt(m * kn);
  return kPi / std::sqrt(kn / m - std::pow(gamma / (2 * m), 2));
}

const char* kSphereWall = R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
gravity = false
[contact]
damping_velocity = "%s"
[run]
dt = %g
[box]
lo = [-2.0, -2.0, -0.5]
hi = [2.0, 2.0, 3.0]
periodic = [false, false, false]
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
mu = 0.0
[[body]]
position = [0.0, 0.0, 0.52]
velocity = [0.0, 0.0, -1.0]
)";

std::string format(const char* fmt, const char* a, double b) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

TEST(ContactLaw, DampingRatioAndContactTime) {
  // zeta(0.7) = 0.11281; t_c = 1.006424 pi sqrt(m/kn).
  EXPECT_NEAR(scene::damping_ratio(0.7), 0.11281, kFiveDigits);
  EXPECT_NEAR(oscillator_tc(5e6, 1.0, 0.7), 1.414e-3, kQuotedTc1);
  EXPECT_NEAR(oscillator_tc(5e6, 0.5, 0.7), 9.998e-4, kQuotedTc05);
  EXPECT_DOUBLE_EQ(scene::damping_ratio(1.0), 0.0);
}

TEST(ContactLaw, TangentialSpringCapsAndRotates) {
  TangentialHistorySpring t{2.0};
  Vec3 xi{0.1, 0, 0};
  // Elastic: F = -kt (xi + vt dt).
  Vec3 f = t.update(xi, {0, 0, 1}, {0.1, 0, 0}, 1.0, 10.0, 1.0);
  EXPECT_NEAR(f.x, -0.4, kRoundOff);
  // Sliding: |F| = mu |F_n| and the spring is truncated to F/kt.
  f = t.update(xi, {0, 0, 1}, {1.0, 0, 0}, 1.0, 0.5, 1.0);
  EXPECT_NEAR(norm(f), 0.5, kRoundOff);
  EXPECT_NEAR(xi.x, 0.25, kRoundOff);
  // A tilted normal: xi is projected into the new tangent plane with its length kept.
  Vec3 xi2{1, 0, 0};
  const Vec3 n = {std::sin(0.3), 0, std::cos(0.3)};
  t.update(xi2, n, {0, 0, 0}, 1.0, 100.0, 100.0);
  EXPECT_NEAR(dot(xi2, n), 0, kRoundOff);
  EXPECT_NEAR(norm(xi2), 1.0, kRoundOff);
}

TEST(ContactLaw, SphereWallRestitutionAndContactTime) {
  // m_eff = 1 (sphere on a wall): t_c = 1.414e-3; dt = t_c/50 (the default rule).
  const double tc = oscillator_tc(5e6, 1.0, 0.7);
  System sys = make(format(kSphereWall, "predicted", tc / 50));
  const Impact r = run_impact(sys, {0, 0, 1}, 0.2);
  // Predicted damping velocity: -0.08% at t_c/50; 0.2% leaves room for
  // the contact start and end falling between steps.
  EXPECT_TRUE(test::near_relative(-r.v_out / r.v_in, 0.7, 0.002)) << -r.v_out / r.v_in;
  // Contact time measured in whole steps: within 2 dt.
  EXPECT_NEAR(r.contact_time, tc, kStepsInContact * tc / 50);
}

// A sphere that starts far from the walls (many skins away): the engine visits a flat wall only
// for the spheres within reach of it at the last list build, so the wall must be found at a
// rebuild on the way down, and the sidewall the sphere never nears must stay silent.
TEST(ContactLaw, SphereFarFromAWallFindsItAtARebuild) {
  const double tc = oscillator_tc(5e6, 1.0, 0.7);
  System sys = make(R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
gravity = false
[run]
skin = 0.1
[box]
lo = [-2.0, -2.0, -0.5]
hi = [2.0, 2.0, 6.0]
periodic = [false, false, false]
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
mu = 0.0
[[wall]]
point = [0.0, -2.0, 0.0]
normal = [0.0, 1.0, 0.0]
mu = 0.5
[[body]]
position = [0.0, 0.0, 5.0]
velocity = [0.0, 0.0, -2.0]
)");
  const std::size_t builds0 = sys.neighbor_builds();
  const Impact r = run_impact(sys, {0, 0, 1}, 4.0);
  // 4.5 d of travel with skin 0.1: a rebuild every 0.05 d, about 90 of them before the contact.
  EXPECT_GT(sys.neighbor_builds() - builds0, 80u);
  EXPECT_TRUE(test::near_relative(-r.v_out / r.v_in, 0.7, 0.002)) << -r.v_out / r.v_in;  // as above: 0.2%
  EXPECT_NEAR(r.contact_time, tc, kStepsInContact * tc / 50);
  EXPECT_EQ(sys.velocity()[0].x, 0.0);  // no sidewall force
  EXPECT_EQ(sys.velocity()[0].y, 0.0);
  EXPECT_EQ(sys.plane_report(1).force.y, 0.0);
}

// Where the contact starts between two steps (the phase) changes e: the last step of the
// contact, at a tiny overlap, carries a full dt of dashpot pull. With the half-step velocity
// (LIGGGHTS) e moves between -0.4% and +1.1% at t_c/50 (derived: a scalar Verlet model of the
// same impact); with the predicted velocity it stays at -0.08%. Ten phases in [0.05, 0.95].
TEST(ContactLaw, PredictedDampingIsRobustToContactPhase) {
  const double tc = oscillator_tc(5e6, 1.0, 0.7), dt = tc / 50;
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (int mode = 0; mode < 2; ++mode) {
    for (int k = 0; k < 10; ++k) {
      const double phase = 0.05 + 0.1 * k;
      std::string text = format(kSphereWall, mode == 0 ? "predicted" : "half_step", dt);
      text.replace(text.find("0.52]"), 5, std::to_string(0.5 + 10.5 * dt + phase * dt) + "]");
      System sys = make(text);
      const double e = run_impact(sys, {0, 0, 1}, 0.2).v_out;
      lo[mode] = std::min(lo[mode], e / 0.7 - 1);
      hi[mode] = std::max(hi[mode], e / 0.7 - 1);
    }
  }
  // predicted: every phase within 0.15% of e (-0.08% expected)
  EXPECT_GT(lo[0], -0.0015);
  EXPECT_LT(hi[0], 0.0015);
  // half-step: a spread of more than 1% between phases
  EXPECT_GT(hi[1] - lo[1], 0.01) << lo[1] << " .. " << hi[1];
}

TEST(ContactLaw, SphereSphereRestitutionAndContactTime) {
  // Two spheres head on, m_eff = 1/2: t_c = 9.998e-4. Body 0 moves at -1 onto body 1 at rest.
  const double tc = oscillator_tc(5e6, 0.5, 0.7);
  System sys = make(R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
gravity = false
[box]
lo = [-5.0, -5.0, -5.0]
hi = [5.0, 5.0, 5.0]
periodic = [false, false, false]
[[body]]
position = [0.0, 0.0, 1.02]
velocity = [0.0, 0.0, -1.0]
[[body]]
position = [0.0, 0.0, 0.0]
)");
  EXPECT_NEAR(sys.dt(), tc / 50, kDtRoundOff);  // the default dt rule at m_eff = 1/2
  const Impact r = run_impact(sys, {0, 0, 1}, 0.2);
  const double vrel = sys.velocity()[0].z - sys.velocity()[1].z;
  EXPECT_TRUE(test::near_relative(vrel, 0.7, 0.002)) << vrel;  // as above: 0.2%
  EXPECT_NEAR(r.contact_time, tc, kStepsInContact * sys.dt());
  // Momentum is conserved exactly by the pair force (round-off only).
  EXPECT_NEAR(sys.total_momentum().z, -1.0, kMomentumRoundOff);
}

// A clump falling axis-vertical onto a wall: one tip contact. With the contact-point mass the
// dashpot is set for m_eff = 1/(1/M + 0) (the lever is along the normal), so both rules agree
// here; axis tilted 45 deg they differ, and only the contact-point rule gives e = 0.7 for the
// normal velocity of the contact point.
TEST(ContactLaw, ContactPointMassGivesRequestedRestitution) {
  const char* fmt = R"(
[scene]
kind = "custom"
aspect_ratio = 2.0
gravity = false
[contact]
effective_mass = "%s"
[run]
dt = %g
[box]
lo = [-5.0, -5.0, -0.5]
hi = [5.0, 5.0, 5.0]
periodic = [false, false, false]
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
mu = 0.0
[[body]]
position = [0.0, 0.0, 1.0]
velocity = [0.0, 0.0, -1.0]
axis = [1.0, 0.0, 1.0]
)";
  // Lowest sphere centre at 1 - 0.5 sin45 = 0.646 > 0.5: free flight first.
  auto contact_point_e = [&](const char* rule) {
    System sys = make(format(fmt, rule, 1e-5));
    const auto t = sys.setup().templates[0];
    double vin = 0;
    bool touched = false;
    while (sys.time() < 0.5) {
      // normal velocity of the lowest sphere's contact point: v_z + (omega x r)_z
      const Vec3 a = body_x(sys.orientation()[0]);
      const Vec3 r = (t.offsets[0]) * a - Vec3{0, 0, 0.5};
      const double vc = sys.velocity()[0].z + cross(sys.angular_velocity(0), r).z;
      if (!touched) vin = vc;
      sys.step();
      if (sys.max_overlap() > 0) touched = true;
      if (touched && sys.max_overlap() == 0) return -vc / vin;
    }
    return 0.0;
  };
  const double e_point = contact_point_e("contact_point");
  const double e_trans = contact_point_e("translational");
  // Contact-point mass: the contact point's normal motion is the oscillator with that mass:
  // e within 0.3% (dt = t_c/140; rotation changes the lever slightly during the contact).
  EXPECT_TRUE(test::near_relative(e_point, 0.7, 0.003)) << e_point;
  // Translational mass overdamps the lighter contact-point motion (Berry et al. 2023): lower e.
  EXPECT_LT(e_trans, e_point - 0.02) << e_trans;
}

const char* kOblique = R"(
[scene]
kind = "custom"
aspect_ratio = 1.0
gravity = false
[contact]
restitution = %g
[box]
lo = [-50.0, -5.0, -0.5]
hi = [50.0, 5.0, 5.0]
periodic = [false, false, false]
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
mu = 0.3
[[body]]
position = [0.0, 0.0, 0.51]
velocity = [%.17g, 0.0, %.17g]
angular_velocity = [0.0, %.17g, 0.0]
)";

Impact oblique(double e, double vt, double vn, double wy) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, kOblique, e, vt, -vn, wy);
  System sys = make(buf);
  return run_impact(sys, {0, 0, 1}, 0.5);
}

TEST(ContactLaw, ObliqueImpactSlidingLimit) {
  // Chung & Ooi: full sliding when tan(theta) >= 3.5 mu (1 + e); then
  // v_t' = v_t - mu (1+e) v_n and R omega' = 2.5 mu (1+e) v_n. theta = 70 deg.
  // e = 1 (no dashpot): the normal force stays repulsive, so the friction impulse is exactly
  // mu (1+e) m v_n: only the time discretisation remains (1e-3).
  // With e = 0.7 the dashpot pulls at the end of the contact (F_n < 0 for a moment) and the
  // cap mu |F_n| adds a little friction impulse: 2% of the change is allowed there.
  const double mu = 0.3, R = 0.5, th = 70 * kPi / 180;
  for (double e : {1.0, 0.7}) {
    const double vn = std::cos(th), vt = std::sin(th);
    ASSERT_GE(std::tan(th), 3.5 * mu * (1 + e));
    const Impact r = oblique(e, vt, vn, 0.0);
    const double dv = mu * (1 + e) * vn;
    const double tol = e == 1.0 ? 1e-3 : 0.02;
    EXPECT_NEAR(r.v_after.x, vt - dv, tol * dv) << "e = " << e;
    // omega_y > 0 rolls a sphere towards +x on a floor below it: R omega_y -> 2.5 mu (1+e) v_n.
    EXPECT_NEAR(R * r.w_after.y, 2.5 * dv, 2.5 * tol * dv) << "e = " << e;
    EXPECT_NEAR(r.v_after.z, e * vn, kNormalReboundShare * vn);
  }
}

TEST(ContactLaw, SpinningSphereSlidingLimitAndContactAngularMomentum) {
  // Spin omega0 with R omega0 >= 3.5 mu (1+e) v_n: slides throughout, v_t' = mu (1+e) v_n
  // (towards the spin's rolling direction). e = 1 for the exact impulse, as above.
  const double mu = 0.3, R = 0.5, e = 1.0, vn = 1.0;
  const double w0 = 3.0 * 3.5 * mu * (1 + e) * vn / R;
  const Impact slide = oblique(e, 0.0, vn, -w0);  // omega_y < 0: contact point moves +x, friction pushes -x
  EXPECT_NEAR(std::abs(slide.v_after.x), mu * (1 + e) * vn, kSlidingShare * mu * (1 + e) * vn);
  // In every regime, the angular momentum about the contact point is conserved (both forces
  // act at that point): m v_x h + I omega_y is constant (I = m R^2 2/5, h = R - delta the
  // lever; floor below the sphere). Sticking impact: small spin, angle 20 deg.
  for (double w : {-w0, -0.2, 0.0}) {
    const double vt = std::tan(20 * kPi / 180);
    const Impact r = oblique(0.7, vt, vn, w);
    const double before = vt * R + 0.4 * R * R * w;
    const double after = r.v_after.x * R + 0.4 * R * R * r.w_after.y;
    // The lever is h = R - delta, not R: it varies by delta_max / R ~ 1e-3 during the contact,
    // times a tangential impulse <= mu (1+e) v_n = 0.5: 5e-4 bounds the error.
    EXPECT_NEAR(after, before, kLeverBound) << "omega0 = " << w;
  }
}

}  // namespace
}  // namespace rodflow::dem
