// ClumpBuilder and the layout: membership from mol or consecutive ids, walls, the quaternion,
// centres / velocities / axes / omegas against a synthetic scene with known truth (including
// clumps across the periodic x and y boundaries, with and without image flags), and the
// errors for a wrong sphere count, non-consecutive ids and a clump that is not rigid.
#include "rodflow/io/clump_builder.h"

#include "io/dump_fixtures.h"
#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

// Values are printed with %.12g in the fixtures: 1e-9 is far above that rounding.
constexpr double kPrinted = 1e-9;
constexpr double kUnitNorm = 1e-14;  // |q|^2 of a normalised quaternion: four squares of O(1) numbers, a few ulps
constexpr double kNoTwist = 1e-15;   // the minimal rotation's x component is 0 by construction
constexpr double kAxis = 1e-8;  // two %.12g sphere positions (~10) differenced over 1.0, then the quaternion
constexpr double kExactWall = 1e-12;  // the fixture's bumps sit at short decimals (1 + 2.5 i, z 10.5), printed exactly
constexpr double kExact = 0.0;        // a count of spheres, an exact integer

DumpFrame parse(const std::string& text) {
  test::TempDir dir;
  test::write_file(dir / "d.txt", text);
  DumpReader r(dir / "d.txt", nullptr);
  DumpFrame f;
  EXPECT_TRUE(r.next(f));
  f.file = "d.txt";
  return f;
}

schema::TrajectoryHeader header_for(const ClumpLayout& layout, const DumpFrame& f) {
  schema::TrajectoryHeader h;
  h.boundary = {schema::Boundary::kPeriodic, f.periodic(1) ? schema::Boundary::kPeriodic : schema::Boundary::kNone,
                schema::Boundary::kNone};
  h.id = layout.body_id;
  h.species.assign(layout.bodies(), 0);
  h.mass.assign(layout.bodies(), 2.375);
  h.inertia.assign(3 * layout.bodies(), 1.0);
  h.templates = {geometry::make_clump_template(2.0)};
  h.walls = describe_walls(layout, f);
  h.observables = {"kinetic_energy", "rotational_energy"};
  return h;
}

std::array<double, 3> rotate(const std::array<double, 4>& q, const std::array<double, 3>& v) {
  // v' = v + 2 w (q x v) + 2 q x (q x v), q = (w, qv)
  const double w = q[0];
  const std::array<double, 3> u{q[1], q[2], q[3]};
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const auto t = cross(u, v);
  const auto t2 = cross(u, t);
  return {v[0] + 2 * w * t[0] + 2 * t2[0], v[1] + 2 * w * t[1] + 2 * t2[1], v[2] + 2 * w * t[2] + 2 * t2[2]};
}

TEST(Quaternion, MapsBodyXToTheAxis) {
  for (std::array<double, 3> u : std::vector<std::array<double, 3>>{
           {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.6, 0.0, -0.8}, {-0.999999, 0.001, 0.0}, {0.48, 0.6, 0.64}}) {
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& x : u) x /= n;
    const auto q = quaternion_from_axis(u);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, kUnitNorm);
    const auto x = rotate(q, {1, 0, 0});
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(x[a], u[a], test::kRoundOff);
    EXPECT_NEAR(q[1], 0.0, kNoTwist);  // minimal rotation: no twist about body x
  }
}

// Builds and checks one frame against the scene's truth.
void check_against_truth(const test::SyntheticScene& s, const test::DumpStyle& style, int spheres_per_clump = 0) {
  const DumpFrame f = parse(test::dump_frame(s, 0, style));
  ClumpOptions o;
  o.spheres_per_clump = spheres_per_clump;
  const ClumpLayout layout = make_layout(f, o);
  ASSERT_EQ(layout.bodies(), s.clumps.size());
  ASSERT_EQ(layout.spheres_per_body, 3);
  ASSERT_EQ(layout.walls.size(), 2u);
  EXPECT_EQ(layout.walls[0].name, "bottom");
  EXPECT_EQ(layout.walls[1].name, "top");
  EXPECT_NEAR(mean_sphere_spacing(layout, f), 0.5, kPrinted);
  const auto h = header_for(layout, f);
  ClumpBuilder builder(layout, geometry::make_clump_template(2.0), o);
  schema::Frame out;
  out.resize(h);
  builder.compute(f, out);
  EXPECT_LT(builder.worst_rigidity_deviation(), kPrinted);
  EXPECT_EQ(builder.worst_omega_disagreement(), 0.0);
  for (std::size_t k = 0; k < s.clumps.size(); ++k) {
    const auto& c = s.clumps[k];
    for (int a = 0; a < 3; ++a) {
      const double L = s.hi[a] - s.lo[a];
      // The stored centre is wrapped into the box; centre + image L is the true centre.
      const double unwrapped = out.position[3 * k + a] + (a < 2 && !out.image.empty() ? out.image[3 * k + a] * L : 0.0);
      EXPECT_NEAR(unwrapped, c.centre[a], kPrinted) << "clump " << k << " axis " << a;
      EXPECT_NEAR(out.velocity[3 * k + a], c.velocity[a], kPrinted) << k;  // rotational parts cancel
      EXPECT_NEAR(out.angular_velocity[3 * k + a], c.omega[a], kPrinted) << k;
    }
    const auto q = std::array<double, 4>{out.orientation[4 * k], out.orientation[4 * k + 1], out.orientation[4 * k + 2],
                                         out.orientation[4 * k + 3]};
    const auto u = rotate(q, {1, 0, 0});
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(u[a], c.axis[a], kAxis) << k;
  }
  EXPECT_NEAR(out.walls[0].position[2], 0.0, kPrinted);
  EXPECT_NEAR(out.walls[1].position[2], 10.5, kPrinted);
  EXPECT_NEAR(out.walls[1].velocity[0], 0.5, kPrinted);
  double ke = 0;
  for (const auto& c : s.clumps) ke += 0.5 * 2.375 * (c.velocity[0] * c.velocity[0] + c.velocity[1] * c.velocity[1] + c.velocity[2] * c.velocity[2]);
  EXPECT_TRUE(test::near_relative(out.observables[0], ke, kPrinted));
}

TEST(ClumpBuilder, CentresVelocitiesAxesFromMol) {
  const auto s = test::make_scene(7, 60);
  check_against_truth(s, {});
  test::DumpStyle shuffled;
  shuffled.shuffle = true;
  shuffled.reorder_columns = true;
  check_against_truth(s, shuffled);
}

TEST(ClumpBuilder, ConsecutiveIdsScaledAndUnwrapped) {
  const auto s = test::make_scene(8, 60);
  test::DumpStyle st;
  st.mol = false;
  st.shuffle = true;
  check_against_truth(s, st, 3);
  st.scaled = true;
  check_against_truth(s, st, 3);
  st.unwrapped = true;
  check_against_truth(s, st, 3);
  st.scaled = false;
  check_against_truth(s, st, 3);
}

TEST(ClumpBuilder, PeriodicYWithoutImageFlagsUsesMinimumImage) {
  auto s = test::make_scene(9, 80, true);
  // Put a few clumps right on the y boundary, so that their spheres are wrapped apart.
  for (int k = 0; k < 5; ++k) s.clumps[k].centre[1] = 5.95 + 0.02 * k, s.clumps[k].axis = {0, 1, 0};
  test::DumpStyle st;
  st.image_y = false;
  const DumpFrame f = parse(test::dump_frame(s, 0, st));
  ClumpOptions o;
  const ClumpLayout layout = make_layout(f, o);
  ClumpBuilder builder(layout, geometry::make_clump_template(2.0), o);
  schema::Frame out;
  out.resize(header_for(layout, f));
  builder.compute(f, out);  // throws when a clump is split across the boundary
  EXPECT_LT(builder.worst_rigidity_deviation(), kPrinted);
  for (int k = 0; k < 5; ++k) {
    double y = out.position[3 * k + 1];
    EXPECT_NEAR(y - 6.0 * std::nearbyint((y - s.clumps[k].centre[1]) / 6.0), s.clumps[k].centre[1], kPrinted);
    EXPECT_GE(y, 0.0);
    EXPECT_LT(y, 6.0);
  }
}

TEST(ClumpBuilder, OneSpherePerBodyWithoutMembership) {
  const auto s = test::make_scene(10, 5);
  test::DumpStyle st;
  st.mol = false;
  const DumpFrame f = parse(test::dump_frame(s, 0, st));
  const ClumpLayout layout = make_layout(f, ClumpOptions{});
  EXPECT_EQ(layout.bodies(), 15u);
  EXPECT_EQ(layout.spheres_per_body, 1);
  EXPECT_EQ(layout.membership, "one sphere per body");
}

TEST(ClumpBuilder, WallTypesAndIgnoredAtoms) {
  const auto s = test::make_scene(11, 5);
  const DumpFrame f = parse(test::dump_frame(s, 0, {}));
  ClumpOptions o;
  o.wall_types = {3};
  const ClumpLayout layout = make_layout(f, o);
  ASSERT_EQ(layout.walls.size(), 1u);
  EXPECT_EQ(layout.walls[0].name, "type3");
  EXPECT_EQ(layout.walls[0].atom_ids.size(), 4u);
  EXPECT_EQ(layout.ignored_atoms, 4u);
  const auto info = describe_walls(layout, f);
  EXPECT_EQ(info[0].kind, "bumpy");
  EXPECT_NEAR(info[0].geometry[0], 2.5, kExactWall);  // lattice spacing
  EXPECT_NEAR(info[0].geometry[2], 4.0, kExact);      // sphere count
  EXPECT_NEAR(info[0].geometry[3], 10.5, kExactWall);  // z
  o.grain_types = {};
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
}

std::string layout_error(const std::string& text, ClumpOptions o) {
  try {
    const DumpFrame f = parse(text);
    const ClumpLayout layout = make_layout(f, o);
    ClumpBuilder builder(layout, geometry::make_clump_template(2.0), o);
    schema::Frame out;
    out.resize(header_for(layout, f));
    builder.compute(f, out);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(ClumpBuilder, WrongMembershipIsAnError) {
  const auto s = test::make_scene(12, 6);
  std::string text = test::dump_frame(s, 0, {});
  // Atom 5 (line 14) moved to clump 2: clump 1 has 2 spheres, the first of them on line 15.
  const auto pos = text.find("\n5 1 1 ");
  text.replace(pos, 7, "\n5 1 2 ");
  EXPECT_EQ(layout_error(text, {}), "d.txt:15: clump mol 1 has 2 spheres, expected 3 (as most clumps)");
  test::DumpStyle st;
  st.mol = false;
  ClumpOptions four;
  four.spheres_per_clump = 4;
  EXPECT_EQ(layout_error(test::dump_frame(s, 0, st), four),
            "d.txt:9: clump with the wrong sphere count: 18 grain atoms are not a multiple of 4 spheres per clump");
  ClumpOptions six;
  six.spheres_per_clump = 6;  // 18 = 3 x 6, but the template has 3
  EXPECT_EQ(layout_error(test::dump_frame(s, 0, st), six), "clump template has 3 spheres but the dump's clumps have 6");
  // Non-consecutive ids: without atoms 7, 8, 9 the first clump would be atoms 5, 6, 10.
  std::string text2 = test::dump_frame(s, 0, st);
  for (int id : {7, 8, 9}) {
    const auto p = text2.find("\n" + std::to_string(id) + " 1 ");
    text2.erase(p, text2.find('\n', p + 1) - p);
  }
  text2.replace(text2.find("ATOMS\n26"), 8, "ATOMS\n23");
  ClumpOptions three;
  three.spheres_per_clump = 3;
  EXPECT_EQ(layout_error(text2, three),
            "d.txt:16: clump 1 would hold atoms 6 and 10, which are not consecutive ids (membership by 3 consecutive "
            "ids per clump)");
}

TEST(ClumpBuilder, NonRigidClumpIsAnError) {
  auto s = test::make_scene(13, 6);
  std::string text = test::dump_frame(s, 0, {});
  // Move atom 6 (clump 1's middle sphere) by 1e-3 in z: beyond the 2e-4 tolerance.
  const auto pos = text.find("\n6 1 1 ");
  const auto end = text.find('\n', pos + 1);
  std::istringstream row(text.substr(pos + 1, end - pos - 1));
  std::vector<std::string> fields{std::istream_iterator<std::string>(row), {}};
  fields[5] = std::to_string(std::stod(fields[5]) + 1e-3);
  std::string line;
  for (auto& f : fields) line += f + " ";
  text.replace(pos + 1, end - pos - 1, line);
  const std::string e = layout_error(text, {});
  EXPECT_NE(e.find("d.txt:15: clump 1 is not rigid: atoms 5 and 6 are"), std::string::npos) << e;
  ClumpOptions loose;
  loose.rigidity_tolerance = 1e-2;
  EXPECT_EQ(layout_error(text, loose), "");
}

}  // namespace
}  // namespace rodflow::io
