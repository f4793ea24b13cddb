// `rodflow export` on the command line (tools/export.cpp, export/export.h): the summary, the
// files of each format (the XDMF's derived sibling and its datasets, the GSD header, the dump's
// frame blocks), and the refusals: exit 2 with one line naming the option for bad options and
// an output that is the trajectory, exit 1 naming the file for a missing or non-trajectory input;
// no output is left behind by a refused export and an existing one stays untouched.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "rodflow/common/hdf5_file.h"
#include "rodflow/schema/h5md_file.h"
#include "test_util.h"

namespace rodflow {
namespace {

namespace fs = std::filesystem;

class ExportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path dump = test::data_dir() / "liggghts" / "cs_clump_R2" / "dump.cs_clump.txt.gz";
    std::string out;
    ASSERT_EQ(test::run_rodflow("import liggghts '" + dump.string() + "' --dt 2e-5 -o '" + traj() + "'", &out), 0) << out;
  }
  std::string traj() const { return (dir_ / "cs.h5").string(); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  int run(const std::string& args, std::string* out) { return test::run_rodflow("export '" + traj() + "' " + args, out); }

  test::TempDir dir_;
};

std::string read_text(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST_F(ExportCli, XdmfWritesTheSidecarAndItsDerivedSibling) {
  std::string out;
  ASSERT_EQ(run("--format xdmf --spheres --frames ::10 -o '" + path("v.xdmf") + "' --json", &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["frames"], 5);
  EXPECT_EQ(j["bodies"], 500);
  EXPECT_EQ(j["spheres"], 1500);
  EXPECT_EQ(j["files"][1], path("v.derived.h5"));
  const std::string xml = read_text(path("v.xdmf"));
  EXPECT_NE(xml.find("cs.h5:/particles/clumps/position/value"), std::string::npos);  // points into the trajectory
  EXPECT_NE(xml.find("v.derived.h5:/spheres/position"), std::string::npos);
  const hdf5::Reader derived(path("v.derived.h5"));
  const schema::TrajectoryReader reader(traj());
  const auto time = derived.dataset("/time");
  ASSERT_EQ(time.size(), 5u);
  for (std::size_t r = 0; r < time.size(); ++r) EXPECT_EQ(time[r], reader.times()[10 * r]);
  EXPECT_EQ(derived.dataset("/spheres/radius").size(), 1500u);
}

TEST_F(ExportCli, GsdAndLammpsHoldTheSelectedFrames) {
  std::string out;
  ASSERT_EQ(run("--format gsd --frames -2: -o '" + path("t.gsd") + "'", &out), 0) << out;
  EXPECT_NE(out.find("exported 2 frames x 500 bodies as gsd"), std::string::npos) << out;
  const std::string gsd = read_text(path("t.gsd"));
  ASSERT_GE(gsd.size(), 256u);
  EXPECT_EQ(gsd.substr(0, 8), std::string("\xdf\x65\xdf\x65\xdf\x65\xdf\x65", 8));  // the magic, little-endian
  EXPECT_EQ(gsd.substr(112, 5), "hoomd");
  ASSERT_EQ(run("--format lammps --frames 0:3 -o '" + path("t.dump") + "'", &out), 0) << out;
  const std::string dump = read_text(path("t.dump"));
  std::size_t blocks = 0;
  for (std::size_t at = dump.find("ITEM: TIMESTEP"); at != std::string::npos; at = dump.find("ITEM: TIMESTEP", at + 1))
    ++blocks;
  EXPECT_EQ(blocks, 3u);
  EXPECT_NE(dump.find("ITEM: BOX BOUNDS pp ff ff\n0 21\n"), std::string::npos);
  EXPECT_NE(dump.find("ITEM: ATOMS id mol type x y z vx vy vz quatw quati quatj quatk radius omegax omegay omegaz\n"),
            std::string::npos);
}

TEST_F(ExportCli, BadOptionsExitTwoWithOneLineNamingThem) {
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases{
      {"--format vtk -o '" + path("x") + "'", "--format vtk: expected xdmf, gsd or lammps"},
      {"--format gsd --frames 60: -o '" + path("x") + "'", "--frames 60: selects no frame of"},
      {"--format gsd --frames 1:x -o '" + path("x") + "'", "--frames 1:x: 'x' is not an integer"},
      {"--format gsd -o '" + traj() + "'", "the export would overwrite the trajectory"},
  };
  for (const auto& c : cases) {
    std::string out;
    EXPECT_EQ(run(c.args, &out), 2) << c.args << "\n" << out;
    EXPECT_NE(out.find(c.message), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(path("x")));
  }
  EXPECT_EQ(schema::TrajectoryReader(traj()).frames(), 50u);  // the refused export left the trajectory whole
  // An XDMF whose derived sibling would be the trajectory: run.xdmf -> run.derived.h5.
  fs::copy_file(traj(), path("run.derived.h5"));
  std::string out;
  EXPECT_EQ(test::run_rodflow("export '" + path("run.derived.h5") + "' --format xdmf -o '" + path("run.xdmf") + "'", &out),
            2);
  EXPECT_NE(out.find("the export would overwrite the trajectory"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(path("run.xdmf")));
}

TEST_F(ExportCli, BadInputExitsOneNamingTheFileAndLeavesTheOutputAlone) {
  std::ofstream(path("keep.gsd")) << "previous";
  std::string out;
  EXPECT_EQ(test::run_rodflow("export '" + path("missing.h5") + "' --format gsd -o '" + path("keep.gsd") + "'", &out), 1);
  EXPECT_NE(out.find(path("missing.h5") + ": No such file or directory"), std::string::npos) << out;
  std::ofstream(path("text.h5")) << "not hdf5";
  EXPECT_EQ(test::run_rodflow("export '" + path("text.h5") + "' --format gsd -o '" + path("keep.gsd") + "'", &out), 1);
  EXPECT_NE(out.find(path("text.h5") + ": not an HDF5 file"), std::string::npos) << out;
  EXPECT_EQ(read_text(path("keep.gsd")), "previous");
}

}  // namespace
}  // namespace rodflow
