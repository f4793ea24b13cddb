// `rodflow analyze` on LIGGGHTS dumps: the shipped CS dump analysed directly gives the same analysis
// file, value for value, as `rodflow import liggghts` then `rodflow analyze` on the trajectory
// (the frames are the same numbers, in memory instead of through the file), gzip (frames held)
// or plain (frames analysed as they come), also when a timestep goes back; --save-trajectory
// writes the importer's trajectory; a bad dump fails as the import does, leaving no output.
#include <hdf5.h>

#include <cstdio>
#include <fstream>
#include <map>

#include "io/dump_fixtures.h"
#include "rodflow/common/hdf5_io.h"
#include "test_util.h"

namespace rodflow {
namespace {

namespace fs = std::filesystem;

const fs::path kDump = test::data_dir() / "liggghts" / "cs_clump_R2" / "dump.cs_clump.txt.gz";

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// Every dataset (as doubles) and attribute (as text, 17 digits) of a file by path, less the
// attributes that name the input, the command line and the time of the run.
std::map<std::string, std::string> contents(const fs::path& path) {
  std::map<std::string, std::string> out;
  hdf5::Handle file = hdf5::open_file(path, false, path.string());
  struct Visit {
    std::map<std::string, std::string>* out;
    std::string file;
  } visit{&out, path.string()};
  H5Ovisit(
      file.get(), H5_INDEX_NAME, H5_ITER_NATIVE,
      [](hid_t root, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        auto& v = *static_cast<Visit*>(data);
        const std::string where = std::string("/") + name;
        const hid_t obj = H5Oopen(root, name, H5P_DEFAULT);
        if (info->type == H5O_TYPE_DATASET) {
          std::string text;
          char buf[32];
          for (double x : hdf5::read_dataset<double>(v.file, root, where)) {
            std::snprintf(buf, sizeof buf, "%.17g,", x);
            text += buf;
          }
          (*v.out)[where] = text;
        }
        const hdf5::AttributeNames names = hdf5::attribute_names(obj);
        for (const auto* list : {&names.numbers, &names.strings})
          for (const auto& n : *list) {
            if (where == "/parameters/provenance" && (n == "trajectory" || n == "command_line" || n == "created"))
              continue;
            const hid_t a = H5Aopen(obj, n.c_str(), H5P_DEFAULT);
            hdf5::AttributeText t;
            (*v.out)[where + "@" + n] = hdf5::read_attribute_text(a, &t) ? t.text : "(empty)";
            H5Aclose(a);
          }
        H5Oclose(obj);
        return 0;
      },
      &visit);
  return out;
}

void expect_same_contents(const fs::path& a, const fs::path& b) {
  const auto x = contents(a), y = contents(b);
  EXPECT_GT(x.size(), 100u);  // the analysis file's datasets and attributes were read
  for (const auto& [k, v] : x) {
    const auto it = y.find(k);
    ASSERT_NE(it, y.end()) << k << " only in " << a;
    EXPECT_EQ(v, it->second) << k;  // exactly: the same frames, the same arithmetic
  }
  for (const auto& [k, v] : y) EXPECT_TRUE(x.count(k)) << k << " only in " << b;
}

TEST(AnalyzeDump, ShippedDumpDirectlyEqualsImportThenAnalyze) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_rodflow("import liggghts " + q(kDump) + " -o " + q(dir / "t.h5") + " --dt 2e-5", &out), 0) << out;
  ASSERT_EQ(test::run_rodflow("analyze " + q(dir / "t.h5") + " -o " + q(dir / "via_import.h5"), &out), 0) << out;
  // The dump as a quoted pattern, with two workers, and the trajectory saved on the way.
  const fs::path pattern = kDump.parent_path() / "dump.cs_*.txt.gz";
  ASSERT_EQ(test::run_rodflow("analyze " + q(pattern) + " --dt 2e-5 --threads 2 -o " + q(dir / "direct.h5") +
                                  " --save-trajectory " + q(dir / "saved.h5"),
                              &out),
            0)
      << out;
  expect_same_contents(dir / "direct.h5", dir / "via_import.h5");
  // The saved trajectory is the import's (the provenance's command line and time aside).
  const auto saved = contents(dir / "saved.h5"), imported = contents(dir / "t.h5");
  for (const auto& [k, v] : imported)
    if (k.find("/parameters/provenance@") != 0 && k.find("/h5md@") != 0) {
      EXPECT_EQ(saved.at(k), v) << k;
    }
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 4u);  // no temporary left
}

std::string read_gz(const fs::path& p) {
  gzFile f = gzopen(p.c_str(), "rb");
  std::string text;
  char buf[1 << 16];
  for (int n; (n = gzread(f, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return text;
}

// The plain text of the shipped dump: its last frame is read from the end of the file, and the
// frames are analysed while the rest is parsed; then with its last 10 frames again after it (a
// restarted run: the timestep goes back, the import replaces those frames) the analysis falls
// back to the frames held in memory. Both times as import + analyze, exactly.
TEST(AnalyzeDump, PlainDumpAndATimestepGoingBackEqualImportThenAnalyze) {
  test::TempDir dir;
  const std::string text = read_gz(kDump);
  std::size_t cut = 0;
  for (int k = 0; k < 40; ++k) cut = text.find("ITEM: TIMESTEP", cut + 1);  // the 41st of 50 frames
  test::write_file(dir / "plain.txt", text);
  test::write_file(dir / "restarted.txt", text + text.substr(cut));
  for (const char* name : {"plain.txt", "restarted.txt"}) {
    SCOPED_TRACE(name);
    std::string out;
    const fs::path dump = dir / name;
    ASSERT_EQ(test::run_rodflow("import liggghts " + q(dump) + " -o " + q(dir / "t.h5") + " --dt 2e-5", &out), 0) << out;
    ASSERT_EQ(test::run_rodflow("analyze " + q(dir / "t.h5") + " -o " + q(dir / "via_import.h5"), &out), 0) << out;
    ASSERT_EQ(test::run_rodflow("analyze " + q(dump) + " --dt 2e-5 -o " + q(dir / "direct.h5"), &out), 0) << out;
    if (std::string(name) == "restarted.txt") {
      EXPECT_NE(out.find("goes back"), std::string::npos) << out;  // warned once, not again by the fallback
      EXPECT_EQ(out.find("goes back"), out.rfind("goes back")) << out;
    }
    expect_same_contents(dir / "direct.h5", dir / "via_import.h5");
    for (const char* f : {"t.h5", "via_import.h5", "direct.h5"}) fs::remove(dir / f);
  }
}

TEST(AnalyzeDump, WithoutSaveTrajectoryWritesOnlyTheAnalysis) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_rodflow("analyze " + q(kDump) + " --dt 2e-5 -o " + q(dir / "a.h5"), &out), 0) << out;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"a.h5"});
}

TEST(AnalyzeDump, BadDumpFailsAsTheImportDoesAndLeavesNoOutput) {
  test::TempDir dir;
  std::string text = "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                     "ITEM: ATOMS id type x y z\n1 1 0.5 zero 0.5\n";
  {
    std::ofstream f(dir / "bad.txt");
    f << text;
  }
  std::string import_out, analyze_out;
  EXPECT_EQ(test::run_rodflow("import liggghts " + q(dir / "bad.txt") + " -o " + q(dir / "t.h5"), &import_out), 1);
  EXPECT_EQ(test::run_rodflow("analyze " + q(dir / "bad.txt") + " -o " + q(dir / "a.h5") + " --save-trajectory " +
                                  q(dir / "s.h5"),
                              &analyze_out),
            1);
  const std::string line = dir.path().string() + "/bad.txt:10: field 4 (y) 'zero' is not a number of the expected kind";
  EXPECT_NE(import_out.find(line), std::string::npos) << import_out;
  EXPECT_NE(analyze_out.find(line), std::string::npos) << analyze_out;
  for (const char* name : {"t.h5", "a.h5", "s.h5"}) EXPECT_FALSE(fs::exists(dir / name)) << name;
}

TEST(AnalyzeDump, DumpOptionsOnATrajectoryAreAUsageError) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_rodflow("import liggghts " + q(kDump) + " -o " + q(dir / "t.h5") + " --dt 2e-5", &out), 0) << out;
  EXPECT_EQ(test::run_rodflow("analyze " + q(dir / "t.h5") + " -o " + q(dir / "a.h5") + " --dt 2e-5", &out), 2);
  EXPECT_NE(out.find("apply to LIGGGHTS dump input"), std::string::npos) << out;
  EXPECT_EQ(test::run_rodflow("analyze " + q(dir / "t.h5") + " -o " + q(dir / "a.h5") + " --save-trajectory " +
                                  q(dir / "s.h5"),
                              &out),
            2);
}

}  // namespace
}  // namespace rodflow
