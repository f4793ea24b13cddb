// `rodflow export` read back by the real readers of each format, on the shipped CS dump imported
// as a trajectory: the gsd package (python3-gsd) reads the GSD export, ParaView's pvpython (its
// XDMF Reader, on a private Xvfb display) reads the XDMF sidecar and renders it to a PNG, MDAnalysis reads
// the LAMMPS dump, and rodflow's own importer reads the LAMMPS dump back. Each compares what the
// reader got at one frame with what rodflow's TrajectoryReader reads from the trajectory. The
// readers are Debian packages installed by scripts/setup-deps.sh; the Python scripts that drive
// them are tests/export/read_*.py.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "rodflow/common/child_process.h"
#include "rodflow/schema/h5md_file.h"
#include "test_util.h"

namespace rodflow {
namespace {

namespace fs = std::filesystem;

constexpr double kFloat32 = 2e-6;        // float32 of values below ~25 (GSD chunks, MDAnalysis): 25 * 2^-24 ~ 1.5e-6
constexpr double kRigidBody = 1e-12;     // r_cm + o u of O(10) values: a few roundings
constexpr double kSameDoubles = 0.0;     // ParaView reads the trajectory's own float64 datasets
constexpr double kReimport = 1e-9;       // centres re-averaged from the dump's 12-digit sphere positions
constexpr std::uintmax_t kNonTrivialPng = 20000;  // a 1600 x 1000 render of 500 grains is ~400 kB; a blank one is a few kB

// The export's frame selection and the frame of the export that the readers look at.
constexpr const char* kFrames = "3:40:9";  // trajectory frames 3, 12, 21, 30, 39
constexpr std::size_t kExportFrame = 2;
constexpr std::size_t kTrajectoryFrame = 21;
constexpr std::size_t kSelected = 5;

fs::path script(const std::string& name) { return test::data_dir().parent_path() / "tests" / "export" / name; }

// pvpython under a private virtual X display (Debian's ParaView renders through X): with_xvfb.sh.
std::vector<std::string> pvpython(const std::vector<std::string>& args) {
  std::vector<std::string> argv{script("with_xvfb.sh").string(), "pvpython", script("read_xdmf.py").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

// Runs a reader and parses the first line of its standard output as JSON.
nlohmann::json run_reader(const std::vector<std::string>& argv, const fs::path& log) {
  process::ChildOptions options;
  options.stderr_file = log;
  const auto result = process::run(argv, options);
  std::ifstream err(log);
  const std::string err_text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_EQ(result.exit_code, 0) << process::command_line(argv) << " failed (install the readers with "
                                 << "scripts/setup-deps.sh):\n" << err_text.substr(0, 2000);
  const std::string first_line = result.stdout_text.substr(0, result.stdout_text.find('\n'));
  return nlohmann::json::parse(first_line.empty() ? "{}" : first_line);
}

std::array<double, 3> rotate_x(const double* q, double length) {
  // R(q) (length, 0, 0) for q = (w, x, y, z), the first column of the rotation matrix.
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {length * (1 - 2 * (y * y + z * z)), length * 2 * (x * y + w * z), length * 2 * (x * z - w * y)};
}

class ExportReaders : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    trajectory_ = (*dir_ / "cs.h5").string();
    const fs::path dump = test::data_dir() / "liggghts" / "cs_clump_R2" / "dump.cs_clump.txt.gz";
    std::string out;
    ASSERT_EQ(test::run_rodflow("import liggghts '" + dump.string() + "' --dt 2e-5 -o '" + trajectory_ + "'", &out), 0)
        << out;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  std::string export_to(const std::string& format, const std::string& name, const std::string& extra = "") {
    const std::string path = (*dir_ / name).string();
    std::string out;
    EXPECT_EQ(test::run_rodflow("export '" + trajectory_ + "' --format " + format + " -o '" + path + "' --frames " +
                                    kFrames + " " + extra,
                                &out),
              0)
        << out;
    return path;
  }

  static schema::Frame trajectory_frame() { return schema::TrajectoryReader(trajectory_).read(kTrajectoryFrame); }
  static schema::TrajectoryHeader header() { return schema::TrajectoryReader(trajectory_).header(); }
  static fs::path log(const std::string& name) { return *dir_ / name; }

  static test::TempDir* dir_;
  static std::string trajectory_;
};

test::TempDir* ExportReaders::dir_ = nullptr;
std::string ExportReaders::trajectory_;

TEST_F(ExportReaders, GsdPackageReadsBodiesWithTheirShape) {
  const auto gsd = export_to("gsd", "bodies.gsd");
  const auto j = run_reader({"/usr/bin/python3", script("read_gsd.py").string(), gsd, std::to_string(kExportFrame)},
                            log("gsd.log"));
  const auto f = trajectory_frame();
  const auto h = header();
  ASSERT_EQ(j.value("frames", 0), static_cast<int>(kSelected));
  EXPECT_EQ(j["step"].get<std::int64_t>(), f.step);
  EXPECT_NEAR(j["time"].get<double>(), f.time, test::kRoundOff);
  ASSERT_EQ(j["N"].get<std::size_t>(), h.bodies());
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j["box"][a].get<double>(), f.box_edges[a], kFloat32);
  const auto position = j["position"].get<std::vector<double>>();
  const auto orientation = j["orientation"].get<std::vector<double>>();
  ASSERT_EQ(position.size(), f.position.size());
  ASSERT_EQ(orientation.size(), f.orientation.size());
  for (std::size_t i = 0; i < position.size(); ++i) {
    const std::size_t a = i % 3;
    ASSERT_NEAR(position[i], f.position[i] - h.origin[a] - 0.5 * f.box_edges[a], kFloat32) << "value " << i;
  }
  for (std::size_t i = 0; i < orientation.size(); ++i) ASSERT_NEAR(orientation[i], f.orientation[i], kFloat32);
  // One type, R2, drawn as the template's three spheres along the body x axis.
  ASSERT_EQ(j["types"], nlohmann::json::array({"R2"}));
  const auto& shape = j["type_shapes"][0];
  EXPECT_EQ(shape["type"], "SphereUnion");
  const auto& t = h.templates[0];
  ASSERT_EQ(shape["centers"].size(), static_cast<std::size_t>(t.spheres));
  for (int k = 0; k < t.spheres; ++k) {
    EXPECT_NEAR(shape["centers"][k][0].get<double>(), t.offsets[k], test::kRoundOff);
    EXPECT_EQ(shape["centers"][k][1].get<double>(), 0.0);
    EXPECT_NEAR(shape["diameters"][k].get<double>(), 2 * t.radii[k], test::kRoundOff);
  }
}

TEST_F(ExportReaders, GsdPackageReadsOneParticlePerSphereWithItsBody) {
  const auto gsd = export_to("gsd", "spheres.gsd", "--spheres");
  const auto j = run_reader({"/usr/bin/python3", script("read_gsd.py").string(), gsd, std::to_string(kExportFrame)},
                            log("gsd_spheres.log"));
  const auto f = trajectory_frame();
  const auto h = header();
  const int per_body = h.templates[0].spheres;
  ASSERT_EQ(j.value("N", 0), static_cast<int>(h.bodies()) * per_body);
  const auto position = j["position"].get<std::vector<double>>();
  const auto body = j["body"].get<std::vector<int>>();
  for (std::size_t s = 0; s < body.size(); ++s) {
    const std::size_t b = s / per_body;
    ASSERT_EQ(body[s], static_cast<int>(b));
    const auto arm = rotate_x(&f.orientation[4 * b], h.templates[0].offsets[s % per_body]);
    for (int a = 0; a < 3; ++a)
      ASSERT_NEAR(position[3 * s + a], f.position[3 * b + a] + arm[a] - h.origin[a] - 0.5 * f.box_edges[a], kFloat32);
  }
  EXPECT_EQ(j["type_shapes"][0]["type"], "Sphere");
}

TEST_F(ExportReaders, ParaViewOpensTheXdmfSidecarAndRendersIt) {
  const auto xdmf = export_to("xdmf", "bodies.xdmf");
  const auto png = (*dir_ / "bodies.png").string();
  const auto j = run_reader(pvpython({xdmf, std::to_string(kExportFrame), png}), log("pvpython.log"));
  const schema::TrajectoryReader reader(trajectory_);
  const auto f = reader.read(kTrajectoryFrame);
  ASSERT_EQ(j["times"].size(), kSelected);
  for (std::size_t r = 0; r < kSelected; ++r)
    EXPECT_NEAR(j["times"][r].get<double>(), reader.times()[3 + 9 * r], test::kRoundOff);
  ASSERT_EQ(j["blocks"].size(), 1u);
  const auto& block = j["blocks"][0];
  ASSERT_EQ(block["points"].get<std::size_t>(), f.bodies());
  const auto position = block["position"].get<std::vector<double>>();
  ASSERT_EQ(position.size(), f.position.size());
  for (std::size_t i = 0; i < position.size(); ++i) ASSERT_NEAR(position[i], f.position[i], kSameDoubles) << i;
  const auto& arrays = block["arrays"];
  EXPECT_EQ(arrays["velocity"].get<std::vector<double>>(), f.velocity);
  EXPECT_EQ(arrays["angular_velocity"].get<std::vector<double>>(), f.angular_velocity);
  EXPECT_EQ(arrays["orientation"].get<std::vector<double>>(), f.orientation);
  EXPECT_EQ(block["components"]["orientation"], 4);
  const auto director = arrays["director"].get<std::vector<double>>();
  for (std::size_t b = 0; b < f.bodies(); ++b) {
    const auto u = rotate_x(&f.orientation[4 * b], 1.0);
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(director[3 * b + a], u[a], kRigidBody);
  }
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), kNonTrivialPng);
}

TEST_F(ExportReaders, ParaViewReadsTheSpheresBlockBesideTheBodies) {
  const auto xdmf = export_to("xdmf", "spheres.xdmf", "--spheres");
  const auto png = (*dir_ / "spheres.png").string();
  const auto j = run_reader(pvpython({xdmf, std::to_string(kExportFrame), png}), log("pvpython_spheres.log"));
  const auto f = trajectory_frame();
  const auto h = header();
  ASSERT_EQ(j["blocks"].size(), 2u);
  EXPECT_EQ(j["blocks"][0]["points"].get<std::size_t>(), f.bodies());
  const auto& spheres = j["blocks"][1];
  EXPECT_EQ(spheres["name"].get<std::string>().rfind("spheres", 0), 0u);
  const int per_body = h.templates[0].spheres;
  ASSERT_EQ(spheres["points"].get<std::size_t>(), f.bodies() * per_body);
  const auto position = spheres["position"].get<std::vector<double>>();
  const auto body = spheres["arrays"]["body"].get<std::vector<double>>();
  for (std::size_t s = 0; s < body.size(); ++s) {
    const std::size_t b = s / per_body;
    ASSERT_EQ(body[s], static_cast<double>(h.id[b]));
    const auto arm = rotate_x(&f.orientation[4 * b], h.templates[0].offsets[s % per_body]);
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(position[3 * s + a], f.position[3 * b + a] + arm[a], kRigidBody);
  }
}

TEST_F(ExportReaders, MDAnalysisReadsTheLammpsDumpOfSpheres) {
  const auto dump = export_to("lammps", "spheres.dump");
  const auto j = run_reader({"/usr/bin/python3", script("read_lammps_dump.py").string(), dump,
                             std::to_string(kExportFrame)},
                            log("mdanalysis.log"));
  const auto f = trajectory_frame();
  const auto h = header();
  const int per_body = h.templates[0].spheres;
  ASSERT_EQ(j.value("frames", 0), static_cast<int>(kSelected));
  ASSERT_EQ(j["atoms"].get<std::size_t>(), h.bodies() * per_body);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j["dimensions"][a].get<double>(), f.box_edges[a], kFloat32);
  const auto position = j["position"].get<std::vector<double>>();
  for (std::size_t s = 0; s < position.size() / 3; ++s) {
    const std::size_t b = s / per_body;
    const auto arm = rotate_x(&f.orientation[4 * b], h.templates[0].offsets[s % per_body]);
    // MDAnalysis moves the box's lower corner to the origin.
    for (int a = 0; a < 3; ++a)
      ASSERT_NEAR(position[3 * s + a], f.position[3 * b + a] + arm[a] - h.origin[a], kFloat32) << "atom " << s + 1;
  }
}

TEST_F(ExportReaders, MDAnalysisReadsTheLammpsDumpOfBodies) {
  const auto dump = export_to("lammps", "bodies.dump", "--bodies");
  const auto j = run_reader({"/usr/bin/python3", script("read_lammps_dump.py").string(), dump,
                             std::to_string(kExportFrame)},
                            log("mdanalysis_bodies.log"));
  const auto f = trajectory_frame();
  const auto h = header();
  ASSERT_EQ(j.value("atoms", 0), static_cast<int>(h.bodies()));
  const auto position = j["position"].get<std::vector<double>>();
  const auto velocity = j["velocity"].get<std::vector<double>>();
  ASSERT_EQ(position.size(), f.position.size());
  for (std::size_t i = 0; i < position.size(); ++i) {
    ASSERT_NEAR(position[i], f.position[i] - h.origin[i % 3], kFloat32);
    ASSERT_NEAR(velocity[i], f.velocity[i], kFloat32);
  }
}

TEST_F(ExportReaders, RodflowImportsTheLammpsDumpBackToTheSameBodies) {
  const auto dump = export_to("lammps", "roundtrip.dump");
  const auto back = (*dir_ / "roundtrip.h5").string();
  std::string out;
  ASSERT_EQ(test::run_rodflow("import liggghts '" + dump + "' --dt 2e-5 -o '" + back + "'", &out), 0) << out;
  const schema::TrajectoryReader reader(back);
  ASSERT_EQ(reader.frames(), kSelected);
  const auto again = reader.read(kExportFrame);
  const auto f = trajectory_frame();
  EXPECT_EQ(again.step, f.step);
  ASSERT_EQ(again.position.size(), f.position.size());
  for (std::size_t i = 0; i < f.position.size(); ++i) {
    ASSERT_TRUE(test::near_relative(again.position[i], f.position[i], kReimport)) << i;
    ASSERT_TRUE(test::near_relative(again.velocity[i], f.velocity[i], kReimport)) << i;
  }
  for (std::size_t b = 0; b < f.bodies(); ++b) {
    const auto u = rotate_x(&f.orientation[4 * b], 1.0);
    const auto v = rotate_x(&again.orientation[4 * b], 1.0);
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(u[a], v[a], kReimport) << "body " << b;
  }
}

}  // namespace
}  // namespace rodflow
