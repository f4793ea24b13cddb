// `rodflow analyze` end to end: on a trajectory the test writes itself (exact answers through the
// file, CSV and JSON paths, exit codes 2 for usage errors and 1 for bad data), and on the shipped
// LIGGGHTS CS dump after `rodflow import liggghts` (runs through; physical sanity of the result).
#include <cmath>
#include <fstream>
#include <sstream>

#include "rodflow/analysis/hdf5_table.h"
#include "rodflow/schema/h5md_file.h"
#include "synthetic_trajectory.h"
#include "test_util.h"

namespace rodflow::analysis {
namespace {

using test::BodyState;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_synthetic(const std::filesystem::path& path) {
  test::SyntheticScene scene;
  scene.aspect_ratio = 2.0;
  const std::size_t n = 400;
  const auto h = test::make_header(scene, n);
  schema::TrajectoryWriter w(path, h);
  for (int f = 0; f < 12; ++f)
    w.append(test::make_frame(h, scene, f, [&](std::size_t i, BodyState& b) {
      b.position = {0.3 * (i % 40), 2.0 + 6.0 * ((i * 7) % 13) / 12.0, 0.05 * i + 0.025};  // z in (0, 20)
      b.velocity = {1.0 - b.position[2] / 20.0, 0.0, 0.0};
      b.omega = {0.0, -0.025, 0.0};
      b.axis = test::in_plane_axis(i % 2 ? 30.0 : -30.0);
    }));
}

TEST(AnalyzeCli, SyntheticTrajectory) {
  test::TempDir dir;
  write_synthetic(dir / "t.h5");
  std::string out;
  const int code = test::run_rodflow("analyze '" + (dir / "t.h5").string() + "' -o '" + (dir / "a.h5").string() +
                                         "' --csv '" + (dir / "csv").string() +
                                         "' --strain-kinematic 0 --strain-orientation 0 --window-start 0 --json",
                                     &out);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("\"S\": 0.625"), std::string::npos) << out;
  EXPECT_NE(out.find("\"kinematic_slices\": 10"), std::string::npos) << out;
  // 12 noise-free frames: halves shorter than 8 blocks, no errors: nothing is drift-tested.
  EXPECT_NE(out.find("\"tested_slices\": 0"), std::string::npos) << out;
  EXPECT_NE(out.find("\"max_abs_z\": null"), std::string::npos) << out;
  Hdf5Reader f(dir / "a.h5");
  const auto gdot = f.dataset("/profiles/gdot");
  ASSERT_EQ(gdot.size(), 10u);
  for (double g : gdot) EXPECT_NEAR(g, 0.05, test::kSumRoundOff);  // sums over 400 bodies x 12 frames
  EXPECT_NEAR(f.attribute("/global", "k"), 0.5, test::kSumRoundOff);  // omega_y = dv_x/dz / 2
  EXPECT_NEAR(f.attribute("/global", "theta_bar"), 0.0, test::kSumRoundOff);
  const std::string csv = read_text(dir / "csv" / "profiles.csv");
  EXPECT_EQ(csv.rfind("z,z_mean,n,v,v_err,dvdz", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 11);  // header + 10 slices
  // The plain summary line.
  ASSERT_EQ(test::run_rodflow("analyze '" + (dir / "t.h5").string() + "' -o '" + (dir / "b.h5").string() +
                                  "' --order-parameter qtensor --derivative central",
                              &out),
            0)
      << out;
  EXPECT_NE(out.find("(qtensor)"), std::string::npos) << out;
  EXPECT_NE(out.find("drift test (|z| > 2 between the window halves): 0 of 0 tested slices flagged"), std::string::npos)
      << out;
}

TEST(AnalyzeCli, GroupAndReplicaAreRecorded) {
  test::TempDir dir;
  write_synthetic(dir / "t.h5");
  std::string out;
  ASSERT_EQ(test::run_rodflow("analyze '" + (dir / "t.h5").string() + "' -o '" + (dir / "a.h5").string() +
                                  "' --window-start 0 --group cs_R2 --replica 2 --json",
                              &out),
            0)
      << out;
  EXPECT_NE(out.find("\"group\": \"cs_R2\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"replica\": 2"), std::string::npos) << out;
  Hdf5Reader f(dir / "a.h5");
  EXPECT_EQ(f.string_attribute("/parameters", "group"), "cs_R2");
  EXPECT_EQ(f.attribute("/parameters", "replica"), 2.0);
  // A replica needs the case it realises.
  EXPECT_EQ(test::run_rodflow("analyze '" + (dir / "t.h5").string() + "' -o '" + (dir / "b.h5").string() +
                                  "' --window-start 0 --replica 2",
                              &out),
            2)
      << out;
  EXPECT_NE(out.find("replica needs group"), std::string::npos) << out;
}

TEST(AnalyzeCli, SceneFileSuppliesMissingKeys) {
  // A trajectory without scene keys (as from an import) plus --scene: the shear start is the
  // scene's settle_time, the aspect ratio and v_tilde come from it too.
  test::TempDir dir;
  test::SyntheticScene scene;
  scene.scene_keys = false;
  const auto h = test::make_header(scene, 200);
  {
    schema::TrajectoryWriter w(dir / "t.h5", h);
    for (int f = 0; f < 8; ++f)
      w.append(test::make_frame(h, scene, 2.0 + f, [&](std::size_t i, BodyState& b) {
        b.position = {0.3 * (i % 40), 5.0, 0.1 * i + 0.05};
        b.velocity = {1.0 - b.position[2] / 20.0, 0.0, 0.0};
      }));
  }
  std::ofstream(dir / "scene.toml") << "[scene]\nkind = \"cs\"\naspect_ratio = 1.5\nv_tilde = 1.0\n[run]\nsettle_time = 3.0\n";
  std::string out;
  ASSERT_EQ(test::run_rodflow("analyze '" + (dir / "t.h5").string() + "' -o '" + (dir / "a.h5").string() + "' --scene '" +
                                  (dir / "scene.toml").string() + "' --window-start 4",
                              &out),
            0)
      << out;
  Hdf5Reader f(dir / "a.h5");
  EXPECT_EQ(f.attribute("/parameters/setup", "shear_start"), 3.0);
  EXPECT_EQ(f.string_attribute("/parameters/setup", "shear_start_source"), "scene");
  EXPECT_EQ(f.attribute("/global", "aspect_ratio"), 1.5);
  // strain = 0.05 (4 - 3) = 0.05 < 5 in every slice: the automatic thresholds fall to half of it
  // and admit them all; the paper's 5, given, admits none.
  EXPECT_EQ(f.string_attribute("/parameters/setup", "strain_kinematic_source"), "auto (run length)");
  EXPECT_GT(f.attribute("/global", "kinematic_slices"), 0.0);
  ASSERT_EQ(test::run_rodflow("analyze '" + (dir / "t.h5").string() + "' -o '" + (dir / "b.h5").string() + "' --scene '" +
                                  (dir / "scene.toml").string() + "' --window-start 4 --strain-kinematic 5",
                              &out),
            0)
      << out;
  EXPECT_EQ(Hdf5Reader(dir / "b.h5").attribute("/global", "kinematic_slices"), 0.0);
  EXPECT_NE(out.find("kinematic strain threshold 5 (--strain-kinematic): admits 0 of"), std::string::npos) << out;
  std::ofstream(dir / "bad.toml") << "[scene\n";
  EXPECT_EQ(test::run_rodflow("analyze '" + (dir / "t.h5").string() + "' -o '" + (dir / "a.h5").string() + "' --scene '" +
                              (dir / "bad.toml").string() + "'"),
            1);  // bad data in the scene file (scene::load_file, as simulate): exit 1
}

TEST(AnalyzeCli, ExitCodes) {
  test::TempDir dir;
  write_synthetic(dir / "t.h5");
  const std::string base = "analyze '" + (dir / "t.h5").string() + "' -o '" + (dir / "a.h5").string() + "'";
  EXPECT_EQ(test::run_rodflow(base + " --order-parameter nematic"), 2);
  EXPECT_EQ(test::run_rodflow(base + " --derivative forward"), 2);
  EXPECT_EQ(test::run_rodflow(base + " --window-start soon"), 2);
  EXPECT_EQ(test::run_rodflow(base + " --slice -2"), 2);
  EXPECT_EQ(test::run_rodflow(base + " --drift-threshold 0"), 2);
  EXPECT_EQ(test::run_rodflow(base + " --window-start 1e6"), 2);  // after the last frame
  EXPECT_EQ(test::run_rodflow(base + " --strain-kinematic lots"), 2);
  EXPECT_EQ(test::run_rodflow(base + " --strain-orientation -1"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.h5"));
  std::ofstream(dir / "junk.h5") << "not hdf5";
  EXPECT_EQ(test::run_rodflow("analyze '" + (dir / "junk.h5").string() + "' -o '" + (dir / "a.h5").string() + "'"), 1);
}

TEST(AnalyzeCli, ShippedLiggghtsCsDump) {
  // datasets/liggghts/cs_clump_R2: 500 R = 2 clumps, dt = 2e-5, drive after 350000 steps (t = 7),
  // 50 frames from t = 7.1 to 12 (README there). A short run: no slice reaches strain 5, so the
  // thresholds are set to 0 to exercise every output.
  const auto dump = test::data_dir() / "liggghts" / "cs_clump_R2" / "dump.cs_clump.txt.gz";
  ASSERT_TRUE(std::filesystem::exists(dump)) << dump;
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_rodflow("import liggghts '" + dump.string() + "' --dt 2e-5 -o '" + (dir / "cs.h5").string() + "'", &out), 0)
      << out;
  ASSERT_EQ(test::run_rodflow("analyze '" + (dir / "cs.h5").string() + "' -o '" + (dir / "cs_ana.h5").string() +
                                  "' --shear-start 7 --strain-kinematic 0 --strain-orientation 0 --csv '" +
                                  (dir / "csv").string() + "'",
                              &out),
            0)
      << out;
  Hdf5Reader f(dir / "cs_ana.h5");
  const auto z = f.dataset("/profiles/z"), n = f.dataset("/profiles/n"), v = f.dataset("/profiles/v");
  const auto w = f.dataset("/profiles/omega_paper"), ok = f.dataset("/profiles/kinematic_ok");
  ASSERT_GE(z.size(), 3u);
  int used = 0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (!ok[k]) continue;
    ++used;
    EXPECT_GT(n[k], 50.0);
    EXPECT_GT(v[k], 0.0);
    EXPECT_LT(v[k], 1.0);  // the bottom wall drives at V = 1
    EXPECT_LT(w[k], 0.0);  // rods spin against the shear, as spheres do
  }
  EXPECT_EQ(used, 3);
  // The drift test runs on the 41-frame window: every used slice is tested, verdicts are 0/1.
  const auto tested = f.dataset("/profiles/drift_tested"), steady = f.dataset("/profiles/steady_ok");
  const auto sz = f.dataset("/profiles/S_drift_z");
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (!ok[k]) continue;
    EXPECT_EQ(tested[k], 1.0) << k;
    EXPECT_TRUE(std::isfinite(sz[k])) << k;
    EXPECT_TRUE(steady[k] == 0.0 || steady[k] == 1.0) << k;
  }
  EXPECT_GE(f.attribute("/global", "drift_tested_slices"), 3.0);
  // Bottom-driven: v falls with height.
  EXPECT_GT(v[0], v[1]);
  EXPECT_GT(v[1], v[2]);
  const double S = f.attribute("/global", "S"), tb = f.attribute("/global", "theta_bar");
  EXPECT_GT(S, 0.25);  // planar S of a random medium is 0.25; sheared rods order
  EXPECT_LT(S, 1.0);
  EXPECT_LT(tb, 0.0);  // tilted towards the extensional axis of the bottom-driven cell
  EXPECT_GT(tb, -45.0);
  const auto pdf = f.dataset("/orientation/pdf");
  double integral = 0;
  for (double p : pdf) integral += p * 5.0;
  EXPECT_NEAR(integral, 1.0, test::kRoundOff);  // 36 bins normalised to 1
  EXPECT_GT(f.scalar("/zones/slip_velocity"), 0.0);
  EXPECT_EQ(f.string_attribute("/parameters/provenance", "trajectory_source"), "liggghts import");
}

TEST(AnalyzeCli, ShippedLiggghtsCsDumpWithDefaultOptions) {
  // A first run as a user would make it: a fresh import, no option. The dump starts 0.1 after
  // the drive did (its bottom wall already moves in the first frame) and is a short transient:
  // no slice reaches the paper's strains, so the automatic thresholds fall to the run and the
  // analysis gives numbers, with a notice per threshold naming the slices it leaves out and the
  // option value that admits each. Given that value, the slice is admitted.
  const auto dump = test::data_dir() / "liggghts" / "cs_clump_R2" / "dump.cs_clump.txt.gz";
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_rodflow("import liggghts '" + dump.string() + "' --dt 2e-5 -o '" + (dir / "cs.h5").string() + "'", &out), 0)
      << out;
  ASSERT_EQ(test::run_rodflow("analyze '" + (dir / "cs.h5").string() + "' -o '" + (dir / "a.h5").string() + "'", &out), 0)
      << out;
  EXPECT_NE(out.find("the bottom wall already moves"), std::string::npos) << out;
  EXPECT_EQ(out.find("S = nan"), std::string::npos) << out;
  EXPECT_NE(out.find("slice profiles: window"), std::string::npos) << out;  // the profile table is printed
  Hdf5Reader f(dir / "a.h5");
  EXPECT_EQ(f.string_attribute("/parameters/setup", "shear_start_source"), "first frame");
  EXPECT_EQ(f.string_attribute("/parameters/setup", "strain_kinematic_source"), "auto (run length)");
  EXPECT_TRUE(std::isfinite(f.attribute("/global", "S")));
  EXPECT_TRUE(std::isfinite(f.attribute("/global", "k")));
  EXPECT_GE(f.attribute("/global", "kinematic_slices"), 2.0);
  EXPECT_NEAR(f.attribute("/parameters/setup", "strain_kinematic"), 0.5 * f.attribute("/parameters/setup", "max_strain"),
              test::kRoundOff);
  // The notice's first left-out slice and the value that admits it.
  const std::string marker = "below it: z = ";
  const auto at = out.find(marker);
  ASSERT_NE(at, std::string::npos) << out;
  const double z_left_out = std::stod(out.substr(at + marker.size()));
  const std::string option = "(--strain-kinematic ";
  const auto opt_at = out.find(option, at);
  ASSERT_NE(opt_at, std::string::npos) << out;
  const std::string value = out.substr(opt_at + option.size(), out.find(' ', opt_at + option.size()) - opt_at - option.size());
  const auto z = f.dataset("/profiles/z"), ok = f.dataset("/profiles/kinematic_ok");
  std::size_t k = 0;
  while (k < z.size() && std::abs(z[k] - z_left_out) > test::kRoundOff) ++k;
  ASSERT_LT(k, z.size()) << "no slice at z = " << z_left_out;
  EXPECT_EQ(ok[k], 0.0);
  ASSERT_EQ(test::run_rodflow("analyze '" + (dir / "cs.h5").string() + "' -o '" + (dir / "b.h5").string() +
                                  "' --strain-kinematic " + value,
                              &out),
            0)
      << out;
  EXPECT_EQ(Hdf5Reader(dir / "b.h5").dataset("/profiles/kinematic_ok")[k], 1.0) << "--strain-kinematic " << value;
}

}  // namespace
}  // namespace rodflow::analysis
