// The trajectory file read by real H5MD readers, on the shipped CS dump imported as a trajectory:
// h5py (python3-h5py) checks the layout against the H5MD 1.1 points (scalar box dimension,
// step/time of every element the very datasets of position's, unit attributes as the units
// module writes them, author and creator); MDAnalysis (python3-mdanalysis 2.4.2) loads it by the
// call docs/trajectory-schema.md documents, run as written, and gets frame k's positions; and
// H5MD files written by MDAnalysis's H5MDWriter are refused by rodflow naming what they lack,
// or read once h5py has added it. The Python scripts are tests/schema/*.py; the packages come
// from scripts/setup-deps.sh.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "rodflow/common/child_process.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/version.h"
#include "test_util.h"

namespace rodflow {
namespace {

namespace fs = std::filesystem;

constexpr double kFloat32 = 2e-6;   // MDAnalysis's float32 positions, velocities, times below ~25: 25 * 2^-24 ~ 1.5e-6
constexpr std::size_t kFrame = 17;  // the frame the readers look at

fs::path source_dir() { return test::data_dir().parent_path(); }
fs::path script(const std::string& name) { return source_dir() / "tests" / "schema" / name; }
fs::path schema_doc() { return source_dir() / "docs" / "trajectory-schema.md"; }

// Runs a Python script and parses the first line of its standard output as JSON.
nlohmann::json run_python(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv{"/usr/bin/python3"};
  argv.insert(argv.end(), args.begin(), args.end());
  process::ChildOptions options;
  options.stderr_file = log;
  const auto result = process::run(argv, options);
  std::ifstream err(log);
  const std::string err_text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_EQ(result.exit_code, 0) << process::command_line(argv) << " failed (install the readers with "
                                 << "scripts/setup-deps.sh):\n"
                                 << err_text.substr(0, 3000);
  const std::string first_line = result.stdout_text.substr(0, result.stdout_text.find('\n'));
  return nlohmann::json::parse(first_line.empty() ? "{}" : first_line);
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < s.size()) {
    const auto end = s.find('\n', start);
    out.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

class H5mdReaders : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    trajectory_ = *dir_ / "cs.h5";
    const fs::path dump = test::data_dir() / "liggghts" / "cs_clump_R2" / "dump.cs_clump.txt.gz";
    std::string out;
    ASSERT_EQ(test::run_rodflow("import liggghts '" + dump.string() + "' --dt 2e-5 --author 'Test Author' -o '" +
                                    trajectory_.string() + "'",
                                &out),
              0)
        << out;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path log(const std::string& name) { return *dir_ / name; }

  static test::TempDir* dir_;
  static fs::path trajectory_;
};

test::TempDir* H5mdReaders::dir_ = nullptr;
fs::path H5mdReaders::trajectory_;

TEST_F(H5mdReaders, H5pyFindsTheH5md11Layout) {
  const auto j = run_python({script("read_h5md_layout.py").string(), trajectory_.string()}, log("layout.log"));
  ASSERT_TRUE(j.contains("dimension"));
  EXPECT_EQ(j["dimension"]["shape"], nlohmann::json::array());  // a scalar, not [3]
  EXPECT_EQ(j["dimension"]["value"], 3);
  // Every time-dependent element, its value's unit ("" = none: dimensionless).
  const std::map<std::string, std::string> elements = {
      {"/particles/clumps/position", "d"},
      {"/particles/clumps/velocity", "d tau-1"},
      {"/particles/clumps/orientation", ""},
      {"/particles/clumps/angular_velocity", "tau-1"},
      {"/particles/clumps/image", ""},
      {"/particles/clumps/box/edges", "d"},
      {"/walls/bottom/position", "d"},
      {"/walls/bottom/velocity", "d tau-1"},
      {"/walls/bottom/force", "m d tau-2"},
      {"/walls/top/position", "d"},
      {"/walls/top/velocity", "d tau-1"},
      {"/walls/top/force", "m d tau-2"},
      {"/observables/kinetic_energy", "m d+2 tau-2"},
      {"/observables/rotational_energy", "m d+2 tau-2"},
  };
  ASSERT_EQ(j["elements"].size(), elements.size()) << j["elements"].dump();
  for (const auto& [name, unit] : elements) {
    ASSERT_TRUE(j["elements"].contains(name)) << name;
    const auto& e = j["elements"][name];
    EXPECT_TRUE(e["step_is_position_step"].get<bool>()) << name;
    EXPECT_TRUE(e["time_is_position_time"].get<bool>()) << name;
    EXPECT_EQ(e["value_unit"].is_null() ? "" : e["value_unit"].get<std::string>(), unit) << name;
    EXPECT_EQ(e["time_unit"], "tau") << name;
  }
  EXPECT_EQ(j["position_step_links"], elements.size());  // one step dataset, one name per element
  const auto& datasets = j["datasets"];
  EXPECT_EQ(datasets["/particles/clumps/mass"], "m");
  EXPECT_EQ(datasets["/particles/clumps/inertia"], "m d+2");
  EXPECT_EQ(datasets["/particles/clumps/box/origin"], "d");
  EXPECT_EQ(datasets["/templates/0/offsets"], "d");
  EXPECT_EQ(datasets["/templates/0/radii"], "d");
  EXPECT_TRUE(datasets["/particles/clumps/id"].is_null());
  EXPECT_EQ(j["h5md_version"], nlohmann::json::array({1, 1}));
  EXPECT_EQ(j["author"], "Test Author");
  EXPECT_EQ(j["creator"]["name"], "rodflow");
  EXPECT_EQ(j["creator"]["version"], rodflow::kVersion);
  const auto& units = j["units_module"];
  EXPECT_EQ(units["version"], nlohmann::json::array({1, 0}));
  EXPECT_EQ(units["system"], "rodflow reduced");
  EXPECT_EQ(units["d"], "sphere diameter");
  EXPECT_EQ(units["m"], "sphere mass");
  EXPECT_FALSE(units.contains("d_si"));  // a reduced import: the physical scale is not known
  EXPECT_EQ(j["rodflow_module_version"], nlohmann::json::array({schema::kSchemaMajor, schema::kSchemaMinor}));
}

TEST_F(H5mdReaders, MDAnalysisLoadsTheTrajectoryByTheDocumentedCall) {
  const auto j = run_python(
      {script("read_with_mdanalysis.py").string(), schema_doc().string(), trajectory_.string(), std::to_string(kFrame)},
      log("mdanalysis.log"));
  const schema::TrajectoryReader reader(trajectory_);
  const auto f = reader.read(kFrame);
  ASSERT_EQ(j.value("frames", 0u), reader.frames());
  ASSERT_EQ(j["atoms"].get<std::size_t>(), f.bodies());
  EXPECT_NEAR(j["time"].get<double>(), f.time, test::kRoundOff);
  EXPECT_EQ(j["step"].get<std::int64_t>(), f.step);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j["dimensions"][a].get<double>(), f.box_edges[a], kFloat32);
  const auto position = j["position"].get<std::vector<double>>();
  const auto velocity = j["velocity"].get<std::vector<double>>();
  ASSERT_EQ(position.size(), f.position.size());
  for (std::size_t i = 0; i < position.size(); ++i) {
    ASSERT_NEAR(position[i], f.position[i], kFloat32) << i;
    ASSERT_NEAR(velocity[i], f.velocity[i], kFloat32) << i;
  }
  EXPECT_EQ(j["units"]["length"], "d");  // kept, not converted
}

TEST_F(H5mdReaders, H5mdFilesWrittenByMDAnalysisAreRefusedNamingWhatTheyLackOrReadWhenComplete) {
  const fs::path out = *dir_ / "mda";
  fs::create_directories(out);
  run_python({script("write_with_mdanalysis.py").string(), schema_doc().string(), trajectory_.string(), out.string()},
             log("mdanalysis_writer.log"));
  // Positions and velocities only: no sphere layout, no orientations.
  std::string text;
  EXPECT_EQ(test::run_rodflow("inspect '" + (out / "mdanalysis.h5").string() + "'", &text), 1) << text;
  auto lines = lines_of(text);
  ASSERT_EQ(lines.size(), 1u) << text;
  EXPECT_EQ(lines[0].rfind("rodflow: " + (out / "mdanalysis.h5").string() + ": an H5MD file written by MDAnalysis ", 0),
            0u)
      << text;
  EXPECT_NE(lines[0].find("it lacks /templates (the bodies' sphere layout)"), std::string::npos) << text;
  EXPECT_NE(lines[0].find("/particles/trajectory/orientation (body orientations"), std::string::npos) << text;
  // In MDAnalysis's own units: the unit is named too.
  EXPECT_EQ(test::run_rodflow("inspect '" + (out / "angstrom.h5").string() + "'", &text), 1) << text;
  lines = lines_of(text);
  ASSERT_EQ(lines.size(), 1u) << text;
  EXPECT_NE(lines[0].find("/particles/trajectory/position/value is in 'Angstrom'"), std::string::npos) << text;
  // With the layout and the orientations added (h5py), the MDAnalysis file reads.
  const schema::TrajectoryReader original(trajectory_);
  const schema::TrajectoryReader completed(out / "completed.h5");
  EXPECT_EQ(completed.version().major, 0);
  EXPECT_EQ(completed.header().provenance.code_version.rfind("MDAnalysis ", 0), 0u);
  ASSERT_EQ(completed.frames(), original.frames());
  ASSERT_EQ(completed.header().bodies(), original.header().bodies());
  EXPECT_EQ(completed.header().templates[0].offsets, original.header().templates[0].offsets);
  const auto a = completed.read(kFrame), b = original.read(kFrame);
  EXPECT_EQ(a.step, b.step);
  EXPECT_NEAR(a.time, b.time, kFloat32);  // MDAnalysis writes times as float32 too
  EXPECT_EQ(a.orientation, b.orientation);
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    ASSERT_NEAR(a.position[i], b.position[i], kFloat32) << i;
    ASSERT_NEAR(a.velocity[i], b.velocity[i], kFloat32) << i;
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.box_edges[k], b.box_edges[k], kFloat32);
}

}  // namespace
}  // namespace rodflow
