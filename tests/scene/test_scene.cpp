// Scene file: Table 1's particle counts from the paper's rule, derived Lx and dt, TOML round
// trip, --set by key and section.key, errors for unknown keys and bad values, and the top wall's
// load ([top_wall]: weight by default, or a pressure that defaults to the gravity case's).
#include "rodflow/scene/scene.h"

#include <cmath>
#include <fstream>

#include "rodflow/common/error.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/scene/limits.h"
#include "test_util.h"

namespace rodflow::scene {
namespace {

constexpr double kRoundOff = 1e-12;         // a few operations on doubles of order 1 to 10
constexpr double kQuotedTcDigits = 2e-9;    // t_c quoted to 4 digits: 1e-4 of dt = 2e-5
constexpr double kQuotedRatioDigits = 5e-4;  // the ratio 1.810 is quoted to 3 decimals

TEST(Scene, TableOneParticleCounts) {
  // Paper Table 1 (N_p rounded to tens by the authors): the exact rule must land within +-15.
  const double R[] = {1.2, 1.5, 1.8, 2.0, 3.0, 4.0};
  const std::int64_t np[] = {4620, 4300, 4210, 4200, 4000, 3900};
  for (int i = 0; i < 6; ++i) {
    Scene s = preset(Kind::kCs);
    s.aspect_ratio = R[i];
    const Scene r = resolve(s);
    EXPECT_LE(std::llabs(r.n_particles - np[i]), 15) << "R = " << R[i] << ": " << r.n_particles;
  }
  // 25 * 40 * 10 / 2.375 = 4210.53 -> 4211 (the unrounded 20a = 40, not the rounded 40.5).
  EXPECT_EQ(resolve(preset(Kind::kCs)).n_particles, 4211);
}

TEST(Scene, DerivedLxAndDt) {
  const Scene cs = resolve(preset(Kind::kCs));
  // 20a = 40 -> 26.67 periods of 1.5 -> 27 -> 40.5.
  EXPECT_DOUBLE_EQ(cs.lx, 40.5);
  // dt = t_c/50 at m_eff = m_p/2 = 1.1875 (translational, R = 2):
  // t_c = 1.006424 pi sqrt(1.1875/5e6) = 1.5409e-3 -> 3.0818e-5.
  EXPECT_TRUE(test::near_relative(cs.dt / 1e-5, 1.006424 * geometry::kPi * std::sqrt(1.1875 / 5e6) / 50 / 1e-5, 1e-6));
  Scene sph = preset(Kind::kCs);
  sph.aspect_ratio = 1.0;
  // spheres: t_c = 9.998e-4 -> dt = 2.0e-5 to 4 digits.
  EXPECT_NEAR(resolve(sph).dt, 9.998e-4 / 50, kQuotedTcDigits);
  // SS: Ly rounded to an even number of lattice rows: 8 x 1.299038 = 10.392305 (as the LIGGGHTS deck).
  const Scene ss = resolve(preset(Kind::kSs));
  EXPECT_NEAR(ss.ly, 8 * 1.5 * std::sqrt(3.0) / 2, kRoundOff);
  EXPECT_DOUBLE_EQ(ss.lx, 40.5);
  EXPECT_EQ(resolve(preset(Kind::kSsh)).n_particles, 6000);
  // resolve is idempotent: a written scene is a fixed point.
  const Scene again = resolve(cs);
  EXPECT_EQ(again.n_particles, cs.n_particles);
  EXPECT_EQ(again.lx, cs.lx);
  EXPECT_EQ(again.dt, cs.dt);
}

TEST(Scene, ContactPointMassGivesSmallerDt) {
  Scene s = preset(Kind::kCs);
  s.effective_mass = EffectiveMass::kContactPoint;
  // Tip sphere (offset o = 0.5) with the normal across the axis: |r x n| = o, so per body
  // m = 1/(1/M + o^2/I_perp) = 1/(1/2.375 + 0.25/0.733203) = M/1.810 (I_perp from `rodflow clump -R 2`;
  // An earlier estimate quoted M/2.30, which needs |r x n| = 0.63 > o: not reachable on a sphere
  // of this clump). Two such bodies: half of it.
  const auto t = geometry::make_clump_template(2.0);
  EXPECT_NEAR(smallest_effective_mass(s), 0.5 / (1 / t.mass + 0.25 / t.inertia[1]), kRoundOff);
  EXPECT_NEAR(t.mass / (2 * smallest_effective_mass(s)), 1.810, kQuotedRatioDigits);
  EXPECT_LT(resolve(s).dt, resolve(preset(Kind::kCs)).dt);
}

TEST(Scene, RoundTrip) {
  Scene s = preset(Kind::kCustom);
  s.aspect_ratio = 1.5;
  s.mu_p = 0.123456789012345;
  s.box.lo = {-1, -2, -3};
  s.box.hi = {4, 5, 6.5};
  s.box.periodic = {true, false, true};
  s.walls.push_back({{0, 0, 0.25}, {0, 0, 1}, 0.4});
  s.bodies.push_back({{1, 2, 3}, {0.1, 0, -1}, {0, 0.5, 0}, {0, 0, 1}, 2.0});
  s.bodies.push_back({{0, 0, 1}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}, 0.0});
  s = resolve(s);
  const std::string text = to_toml(s);
  const Scene r = from_toml(text, "roundtrip.toml");
  EXPECT_EQ(to_toml(r), text);  // every key survives with full precision
  EXPECT_EQ(r.mu_p, s.mu_p);
  EXPECT_EQ(r.dt, s.dt);
  ASSERT_EQ(r.bodies.size(), 2u);
  EXPECT_EQ(r.bodies[0].velocity[0], 0.1);
  EXPECT_EQ(r.box.periodic[2], true);
  const Scene cs = resolve(preset(Kind::kCs));
  EXPECT_EQ(to_toml(from_toml(to_toml(cs), "cs.toml")), to_toml(cs));
}

TEST(Scene, SetByKeyAndSection) {
  Scene s = preset(Kind::kCs);
  set(s, "lx", "21");
  set(s, "run.dt", "2e-5");
  set(s, "kind", "ss");
  set(s, "contact.effective_mass", "\"contact_point\"");
  EXPECT_EQ(s.lx, 21.0);
  EXPECT_EQ(s.dt, 2e-5);
  EXPECT_EQ(s.kind, Kind::kSs);
  EXPECT_EQ(s.effective_mass, EffectiveMass::kContactPoint);
  EXPECT_THROW(set(s, "no_such_key", "1"), UsageError);
  EXPECT_THROW(set(s, "contact.dt", "1"), UsageError);  // dt lives in [run]
  EXPECT_THROW(set(s, "n_particles", "1.5"), UsageError);
}

TEST(Scene, UnknownKeyIsAnError) {
  try {
    from_toml("[scene]\nkind = \"cs\"\nlz = 3.0\n", "bad.toml");
    FAIL() << "no error";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("lz"), std::string::npos) << m;
  }
  EXPECT_THROW(from_toml("[physics]\nkn = 1.0\n", "bad.toml"), DataError);
  EXPECT_THROW(from_toml("[[body]]\nposition = [0.0, 0.0, 1.0]\n", "bad.toml"), DataError);  // body needs custom
}

TEST(Scene, BadValuesNameFileAndKey) {
  try {
    from_toml("[contact]\nrestitution = 1.5\n", "e.toml");
    FAIL() << "no error";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("e.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("restitution"), std::string::npos) << m;
  }
  EXPECT_THROW(from_toml("[run]\ndt = 1e-3\n", "dt.toml"), DataError);  // above t_c/10
  EXPECT_THROW(from_toml("[scene]\nmu_p = \"high\"\n", "t.toml"), DataError);
  EXPECT_THROW(from_toml("[scene\n", "syntax.toml"), DataError);
}

TEST(SceneCommand, WritesPresetAndRejectsUnknownKey) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_rodflow("scene --preset cs --set lx=21 --set run.dt=2e-5 -o " + (dir / "cs.toml").string(), &out), 0) << out;
  const Scene s = read(dir / "cs.toml");
  EXPECT_EQ(s.lx, 21.0);
  EXPECT_EQ(s.dt, 2e-5);
  EXPECT_EQ(s.n_particles, std::llround(25 * 21 * 10 / 2.375));
  EXPECT_EQ(test::run_rodflow("scene --preset cs --set bogus=1 -o " + (dir / "x.toml").string(), &out), 2) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.toml"));
  ASSERT_EQ(test::run_rodflow("scene --preset ssh --json -o " + (dir / "ssh.toml").string(), &out), 0) << out;
  EXPECT_NE(out.find("\"n_particles\": 6000"), std::string::npos) << out;
}

// Issue 17: an empty file, or one without [scene], ran the default 4211-body scene.
TEST(Scene, EmptyTextOrNoSceneTableIsRefused) {
  for (const char* text : {"", "\n# a comment only\n", "[run]\nseed = 3\n"}) {
    try {
      from_toml(text, "empty.toml");
      FAIL() << "no error for '" << text << "'";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("empty.toml"), std::string::npos) << m;
      EXPECT_NE(m.find("[scene]"), std::string::npos) << m;
    }
  }
}

TEST(Scene, ReadRefusesDirectoryAndMissingFile) {
  test::TempDir dir;
  for (const auto& path : {dir.path(), dir / "missing.toml"}) {
    try {
      (void)read(path);
      FAIL() << "no error for " << path;
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find(path.string()), 0u) << m;  // the message starts with the user's path
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  try {
    (void)load_file(dir.path());
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}

TEST(Scene, LoadFileValidatesAndResolvesAsSimulateDoes) {
  test::TempDir dir;
  const Scene cs = resolve(preset(Kind::kCs));
  {
    std::ofstream(dir / "cs.toml") << to_toml(cs);
    std::ofstream(dir / "typo.toml") << "[scene]\naspect_ratoi = 2.0\n";
    std::ofstream(dir / "type.toml") << "[scene]\nly = \"wide\"\n";
    std::ofstream(dir / "dt.toml") << "[scene]\n[run]\ndt = -1e-5\n";
    std::ofstream(dir / "nan.toml") << "[scene]\nly = nan\n";
    std::ofstream(dir / "preset.toml") << "[scene]\nkind = \"cs2\"\n";
  }
  EXPECT_EQ(to_toml(load_file(dir / "cs.toml")), to_toml(cs));
  const std::pair<const char*, const char*> bad[] = {{"typo.toml", "[scene] aspect_ratoi"}, {"type.toml", "[scene] ly"},
                                                     {"dt.toml", "[run] dt"},                {"nan.toml", "[scene] ly"},
                                                     {"preset.toml", "[scene] kind"}};
  for (const auto& [file, key] : bad) {
    try {
      (void)load_file(dir / file);
      FAIL() << file << ": no error";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(file), std::string::npos) << m;
      EXPECT_NE(m.find(key), std::string::npos) << m;
    }
  }
}

// Issue 17: limits that follow from physics (limits.h, docs/limits.md), checked with the key
// named, before anything is built from the value.
TEST(Scene, LimitsAreCheckedWithTheKeyNamed) {
  struct Case {
    const char* key;
    const char* value;
    const char* named;
  };
  const Case cases[] = {
      {"aspect_ratio", "25", "[scene] aspect_ratio"},    {"aspect_ratio", "1e10", "[scene] aspect_ratio"},
      {"spheres_per_clump", "100", "[scene] spheres_per_clump"}, {"n_particles", "2000000", "[scene] n_particles"},
      {"lx", "5000", "[scene] lx"},                       {"ly", "5000", "[scene] ly"},
      {"skin", "5", "[run] skin"},
  };
  for (const Case& c : cases) {
    Scene s = preset(Kind::kCs);
    set(s, c.key, c.value);
    try {
      validate(s, "limits.toml");
      FAIL() << c.key << " = " << c.value << ": no error";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(c.named), std::string::npos) << m;
      EXPECT_NE(m.find("docs/limits.md"), std::string::npos) << m;
    }
  }
  // n_particles within its own limit but too many spheres in all (64 per clump).
  Scene many = preset(Kind::kCs);
  many.aspect_ratio = 20;
  many.spheres_per_clump = 64;
  many.n_particles = 500000;
  EXPECT_THROW(validate(many, "spheres.toml"), DataError);
  // The largest values within the limits still validate.
  Scene edge = preset(Kind::kCs);
  edge.aspect_ratio = limits::kMaxAspectRatio;
  edge.spheres_per_clump = limits::kMaxSpheresPerClump;
  EXPECT_NO_THROW(validate(edge, "edge.toml"));
}

TEST(Scene, CustomBodyAndWallLimits) {
  // Issue 17: a custom body's aspect ratio of 1e308 converted a double out of int range.
  try {
    from_toml("[scene]\nkind = \"custom\"\n[[body]]\nposition = [5.0, 5.0, 5.0]\naspect_ratio = 1e308\n", "body.toml");
    FAIL() << "no error";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("[[body]] aspect_ratio"), std::string::npos) << m;
    EXPECT_EQ(m.find("sphere count"), std::string::npos) << m;
  }
  std::string walls = "[scene]\nkind = \"custom\"\n";
  for (int i = 0; i < 33; ++i) walls += "[[wall]]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";
  EXPECT_THROW(from_toml(walls, "walls.toml"), DataError);
  EXPECT_THROW(from_toml("[scene]\nkind = \"custom\"\n[box]\nhi = [2500.0, 10.0, 10.0]\n", "box.toml"), DataError);
}

// [top_wall]: the default weight load leaves every scene's text as it was (no section written),
// so scene files and their SHA-256 from before the section existed are unchanged.
TEST(Scene, WeightLoadIsTheDefaultAndWritesNoSection) {
  for (Kind k : {Kind::kCs, Kind::kSs, Kind::kSsh}) {
    const Scene s = resolve(preset(k));
    EXPECT_EQ(s.top_wall_load, TopWallLoad::kWeight);
    EXPECT_FALSE(s.top_wall_pressure.has_value());
    EXPECT_EQ(to_toml(s).find("[top_wall]"), std::string::npos) << to_string(k);
  }
  const Scene cs = resolve(preset(Kind::kCs));
  EXPECT_NEAR(top_wall_load_force(cs), nominal_top_wall_mass(cs), kRoundOff * nominal_top_wall_mass(cs));  // M_w g
  EXPECT_EQ(top_wall_load_force(resolve(preset(Kind::kSsh))), 0.0);  // no top wall
}

// The default pressure is the gravity case's stress on the top of the bed, M_w g/(Lx Ly) =
// m_tilde N_p m_p/(Lx Ly), about 25 m_tilde (the area load, off by the rounding of N_p and Lx).
TEST(Scene, PressureLoadDefaultsToTheGravityCasesTopStress) {
  Scene s = preset(Kind::kSs);
  set(s, "gravity", "false");
  set(s, "top_wall.load", "pressure");
  s = resolve(s);
  ASSERT_TRUE(s.top_wall_pressure.has_value());
  const double mp = geometry::make_clump_template(s.aspect_ratio).mass;
  const double expected = s.m_tilde * static_cast<double>(s.n_particles) * mp / (s.lx * s.ly);
  EXPECT_NEAR(*s.top_wall_pressure, expected, kRoundOff * expected);
  // N_p is set by the unrounded 40 d x 10 d; the cell is 40.5 d x 10.39 d (bump periods, an even
  // number of bump rows): 5% more area.
  constexpr double kRoundingOfNpAndLx = 0.06;
  EXPECT_NEAR(*s.top_wall_pressure / (25.0 * s.m_tilde), 1.0, kRoundingOfNpAndLx);
  EXPECT_NEAR(top_wall_load_force(s), expected * s.lx * s.ly, kRoundOff * expected * s.lx * s.ly);
  // Written out, read back exactly; resolving again keeps it.
  const std::string text = to_toml(s);
  EXPECT_NE(text.find("[top_wall]\nload = 'pressure'"), std::string::npos) << text;
  const Scene r = from_toml(text, "p.toml");
  EXPECT_EQ(r.top_wall_pressure, s.top_wall_pressure);
  EXPECT_EQ(to_toml(resolve(r)), text);
  // A given pressure is kept.
  Scene given = preset(Kind::kCs);
  set(given, "load", "pressure");
  set(given, "pressure", "30");
  EXPECT_EQ(resolve(given).top_wall_pressure, 30.0);
  // A pressure load with gravity: the wall is pushed by P Lx Ly in place of its weight.
  EXPECT_NEAR(top_wall_load_force(resolve(given)), 30.0 * resolve(given).lx * resolve(given).ly, kRoundOff * 1e4);
}

TEST(Scene, TopWallLoadErrorsNameTheKey) {
  struct Case {
    const char* text;
    const char* named;
    const char* why;
  };
  const Case cases[] = {
      {"[scene]\nkind = \"ssh\"\n[top_wall]\nload = \"pressure\"\n", "[top_wall] load", "needs a top wall"},
      {"[scene]\nkind = \"custom\"\n[top_wall]\nload = \"pressure\"\n", "[top_wall] load", "needs a top wall"},
      {"[scene]\nkind = \"ss\"\n[top_wall]\nload = \"pressure\"\npressure = 0.0\n", "[top_wall] pressure", "> 0"},
      {"[scene]\nkind = \"ss\"\n[top_wall]\nload = \"pressure\"\npressure = -3.0\n", "[top_wall] pressure", "> 0"},
      {"[scene]\nkind = \"ss\"\n[top_wall]\nload = \"pressure\"\npressure = nan\n", "[top_wall] pressure", "finite"},
      {"[scene]\nkind = \"ss\"\n[top_wall]\nload = \"pressure\"\npressure = inf\n", "[top_wall] pressure", "finite"},
      {"[scene]\nkind = \"ss\"\n[top_wall]\nload = \"pressure\"\npressure = 1e5\n", "[top_wall] pressure", "rigid grains"},
      {"[scene]\nkind = \"ss\"\n[top_wall]\npressure = 30.0\n", "[top_wall] pressure", "only used with load"},
      {"[scene]\nkind = \"ss\"\ngravity = false\n", "[top_wall] load", "loads the top wall with nothing"},
      {"[scene]\nkind = \"cs\"\ngravity = false\n[top_wall]\nload = \"weight\"\n", "[top_wall] load", "set load = \"pressure\""},
      {"[scene]\nkind = \"ss\"\n[top_wall]\nload = \"spring\"\n", "[top_wall] load", "weight | pressure"},
      {"[scene]\nkind = \"ss\"\n[top_wall]\nload = 3.0\n", "[top_wall] load", "expected a string"},
      {"[scene]\nkind = \"ss\"\n[top_wall]\nforce = 3.0\n", "[top_wall] force", "unknown key"},
  };
  for (const Case& c : cases) {
    try {
      from_toml(c.text, "wall.toml");
      ADD_FAILURE() << c.text << ": no error";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("wall.toml: ", 0), 0u) << m;
      EXPECT_NE(m.find(c.named), std::string::npos) << m;
      EXPECT_NE(m.find(c.why), std::string::npos) << m;
    }
  }
  // Gravity off with a pressure load, and a weight load in a scene without top wall, are fine.
  EXPECT_NO_THROW(from_toml("[scene]\nkind = \"ss\"\ngravity = false\n[top_wall]\nload = \"pressure\"\n", "ok.toml"));
  EXPECT_NO_THROW(from_toml("[scene]\nkind = \"ssh\"\ngravity = false\n", "ok.toml"));
  Scene s = preset(Kind::kSs);
  EXPECT_THROW(set(s, "top_wall.load", "springs"), UsageError);  // --set: a usage error
}

}  // namespace
}  // namespace rodflow::scene
