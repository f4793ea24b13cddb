// The whole LIGGGHTS import (`rodflow import liggghts`): the shipped real dumps (CS, SS, val_a,
// val_b) against an independent minimal parser written here; the same clumps from a dump with
// no mol column, shuffled rows and one file per frame given out of order (or as a quoted pattern
// rodflow expands); scaled coordinates; unknown ITEM blocks; repeated and going-back timesteps; a
// truncated last frame; every bad input -> exit 1, one line "FILE:LINE: what", no output file, an
// existing output untouched; and the CS dump scaled to SI units (d = 2 mm, g = 9.81 m/s^2)
// importing with --units si to the same trajectory as the reduced one, an SI dump refused without
// the option.
#include "rodflow/io/liggghts_import.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/dump_fixtures.h"
#include "rodflow/common/error.h"
#include "rodflow/io/liggghts_import.h"
#include "rodflow/schema/h5md_file.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

namespace fs = std::filesystem;

// The shipped dumps print %g (6 significant digits): a centre (mean of 3 spheres) or an
// axis component computed from them differs from the importer's only by double rounding
// (values recomputed from other columns: kPrintedDistance below).
constexpr double kSameArithmetic = 1e-12;
// Values read back without recomputation (time = step dt, the template's exact union mass and
// offsets, one sphere's own coordinates) use test::kRoundOff.
constexpr double kUnwrapX = 1e-9;         // x summed in another order, wrapped into the box, unwrapped with image * 21
constexpr double kAxisRoundTrip = 1e-9;   // the importer's axis goes through the quaternion and back (a few roundings)
constexpr double kPrintedDistance = 1e-4;  // a distance of %g-printed positions: up to 5e-5 per coordinate of order 10
constexpr double kReadmeDecimals = 0.01;  // the dataset README quotes the top wall height to 2 decimals
constexpr double kMonteCarloMass = 5e-4;  // LIGGGHTS's Monte Carlo clump masses scatter by a few 1e-4 (2.37624 in CS)
constexpr double kFixturePrinted = 1e-9;  // the synthetic fixtures print %.12g (xs times L = 10 too): far above that
constexpr double kBitIdentical = 0.0;     // the same clumps through the same code, only the text laid out differently

// ---- an independent, deliberately naive reader of a few frames of the CS dump -----------
struct NaiveAtom {
  long id, type, mol, ix;
  double x, y, z;
};
struct NaiveFrame {
  long step = 0;
  double lx = 0;
  std::vector<NaiveAtom> atoms;
};

std::vector<NaiveFrame> naive_read(const fs::path& p, const std::vector<int>& wanted) {
  gzFile f = gzopen(p.c_str(), "rb");
  std::vector<NaiveFrame> out;
  char buf[4096];
  int index = -1;
  auto line = [&]() { return std::string(gzgets(f, buf, sizeof buf) ? buf : ""); };
  while (true) {
    std::string l = line();
    if (l.empty()) break;
    if (l.rfind("ITEM: TIMESTEP", 0) != 0) continue;
    ++index;
    NaiveFrame fr;
    fr.step = std::stol(line());
    line();
    const long n = std::stol(line());
    line();
    std::istringstream bx(line());
    double lo, hi;
    bx >> lo >> hi;
    fr.lx = hi - lo;
    line();
    line();
    std::istringstream header(line());
    std::vector<std::string> cols{std::istream_iterator<std::string>(header), {}};
    std::map<std::string, int> col;
    for (std::size_t i = 2; i < cols.size(); ++i) col[cols[i]] = static_cast<int>(i - 2);
    const bool keep = std::find(wanted.begin(), wanted.end(), index) != wanted.end();
    for (long i = 0; i < n; ++i) {
      std::istringstream row(line());
      if (!keep) continue;
      std::vector<double> v{std::istream_iterator<double>(row), {}};
      fr.atoms.push_back({static_cast<long>(v[col["id"]]), static_cast<long>(v[col["type"]]),
                          static_cast<long>(v[col["mol"]]), static_cast<long>(v[col["ix"]]), v[col["x"]], v[col["y"]],
                          v[col["z"]]});
    }
    if (keep) out.push_back(fr);
  }
  gzclose(f);
  return out;
}

std::array<double, 3> body_x(const schema::Frame& f, std::size_t b) {
  const double w = f.orientation[4 * b], x = f.orientation[4 * b + 1], y = f.orientation[4 * b + 2],
               z = f.orientation[4 * b + 3];
  // First column of the rotation matrix of (w, x, y, z).
  return {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// Runs the CLI; returns its exit code, output in *out.
int cli(const std::string& args, std::string* out) { return test::run_rodflow("import liggghts " + args, out); }

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(LiggghtsImport, ShippedConfinedShearDump) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(cli(quoted(test::shipped("cs")) + " -o " + quoted(dir / "cs.h5") + " --dt 2e-5", &out), 0) << out;
  EXPECT_NE(out.find("imported 50 frames x 500 clumps (R = 2, 3 spheres per clump, mol column), walls bottom top"),
            std::string::npos)
      << out;
  schema::TrajectoryReader r(dir / "cs.h5");
  const auto& h = r.header();
  ASSERT_EQ(r.frames(), 50u);
  ASSERT_EQ(h.bodies(), 500u);
  EXPECT_EQ(r.steps().front(), 355000);
  EXPECT_EQ(r.steps().back(), 600000);
  EXPECT_NEAR(r.times().back(), 12.0, test::kRoundOff);
  ASSERT_EQ(h.templates.size(), 1u);
  EXPECT_EQ(h.templates[0].spheres, 3);
  EXPECT_NEAR(h.templates[0].offsets[1] - h.templates[0].offsets[0], 0.5, test::kRoundOff);
  EXPECT_NEAR(h.mass[0], 2.375, test::kRoundOff);  // exact union, not LIGGGHTS's Monte Carlo 2.376
  EXPECT_EQ(h.boundary[0], schema::Boundary::kPeriodic);
  EXPECT_EQ(h.boundary[1], schema::Boundary::kNone);
  EXPECT_EQ(h.scene.number("sidewalls", -1), 1.0);
  EXPECT_EQ(h.provenance.source, "liggghts import");
  ASSERT_EQ(h.provenance.inputs.size(), 1u);
  EXPECT_EQ(h.provenance.inputs[0].sha256.size(), 64u);
  EXPECT_EQ(h.provenance.inputs[0].bytes, fs::file_size(test::shipped("cs")));
  std::string notes;
  for (const auto& n : h.provenance.notes) notes += n + "\n";
  EXPECT_NE(notes.find("LIGGGHTS mass column: 2.37624 per clump"), std::string::npos) << notes;
  EXPECT_NE(notes.find("rigidity: worst sphere-spacing deviation"), std::string::npos) << notes;
  ASSERT_EQ(h.walls.size(), 2u);
  EXPECT_EQ(h.walls[0].name, "bottom");
  EXPECT_EQ(h.walls[1].name, "top");
  EXPECT_EQ(h.walls[0].geometry[2], 98.0);
  EXPECT_EQ(h.walls[1].geometry[2], 98.0);
  EXPECT_NEAR(h.walls[0].geometry[0], 1.5, kPrintedDistance);  // lattice spacing

  // Centres, axes and walls against the naive reader on the first and last frames.
  const auto naive = naive_read(test::shipped("cs"), {0, 49});
  ASSERT_EQ(naive.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const schema::Frame f = r.read(k == 0 ? 0 : 49);
    const NaiveFrame& nf = naive[k];
    EXPECT_EQ(f.step, nf.step);
    std::map<long, std::vector<NaiveAtom>> clumps;
    double top_z = 0;
    int top_n = 0;
    for (const auto& a : nf.atoms) {
      if (a.mol > 0) clumps[a.mol].push_back(a);
      if (a.type == 3) top_z += a.z, ++top_n;
    }
    EXPECT_EQ(top_n, 98);
    EXPECT_NEAR(f.walls[1].position[2], top_z / top_n, kSameArithmetic);
    EXPECT_NEAR(f.walls[0].position[2], 0.0, kSameArithmetic);
    for (long mol : {1L, 2L, 77L, 250L, 499L, 500L}) {
      auto atoms = clumps.at(mol);
      ASSERT_EQ(atoms.size(), 3u);
      std::sort(atoms.begin(), atoms.end(), [](auto& a, auto& b) { return a.id < b.id; });
      std::array<double, 3> c{}, first{}, last{};
      for (std::size_t i = 0; i < 3; ++i) {
        const std::array<double, 3> p{atoms[i].x + atoms[i].ix * nf.lx, atoms[i].y, atoms[i].z};
        for (int a = 0; a < 3; ++a) c[a] += p[a] / 3;
        if (i == 0) first = p;
        if (i == 2) last = p;
      }
      const std::size_t b = static_cast<std::size_t>(mol - 1);
      ASSERT_EQ(h.id[b], mol);
      EXPECT_NEAR(f.position[3 * b] + f.image[3 * b] * 21.0, c[0], kUnwrapX) << mol;
      EXPECT_NEAR(f.position[3 * b + 1], c[1], kSameArithmetic) << mol;
      EXPECT_NEAR(f.position[3 * b + 2], c[2], kSameArithmetic) << mol;
      const double len = std::hypot(last[0] - first[0], last[1] - first[1], last[2] - first[2]);
      EXPECT_NEAR(len, 1.0, kPrintedDistance);  // sphere spacing 1.0 end to end
      const auto u = body_x(f, b);
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(u[a], (last[a] - first[a]) / len, kAxisRoundTrip) << mol;
    }
  }
  // The top wall settles from 7.29 to 6.04 (README of the dataset).
  EXPECT_NEAR(r.read(0).walls[1].position[2], 7.29, kReadmeDecimals);
  EXPECT_NEAR(r.read(49).walls[1].position[2], 6.04, kReadmeDecimals);
}

TEST(LiggghtsImport, SummaryOfTheShippedDumpViaTheLibrary) {
  ImportOptions o;
  o.inputs = {test::shipped("cs")};
  o.dt = 2e-5;
  std::vector<std::string> warnings;
  o.warn = [&](const std::string& w) { warnings.push_back(w); };
  const ImportSummary s = import_liggghts(o);  // no output: parse and build only
  EXPECT_EQ(s.frames, 50u);
  EXPECT_EQ(s.bodies, 500u);
  EXPECT_EQ(s.aspect_ratio, 2.0);
  EXPECT_NEAR(s.template_mass, 2.375, test::kRoundOff);
  ASSERT_TRUE(s.mass_column.has_value());
  EXPECT_NEAR(*s.mass_column, 2.376, kMonteCarloMass);
  EXPECT_LT(s.worst_rigidity, 1e-4);  // spacing 0.5 / 1.0 within 1e-4
  EXPECT_GT(s.worst_rigidity, 0.0);
  EXPECT_EQ(s.worst_omega_disagreement, 0.0);
  EXPECT_TRUE(warnings.empty());
}

TEST(LiggghtsImport, ShippedSimpleShearDumpPeriodicYWithoutIy) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(cli(quoted(test::shipped("ss")) + " -o " + quoted(dir / "ss.h5") + " --dt 2e-5 --json", &out), 0) << out;
  EXPECT_NE(out.find("\"frames\": 30"), std::string::npos) << out;
  schema::TrajectoryReader r(dir / "ss.h5");
  EXPECT_EQ(r.header().bodies(), 500u);
  EXPECT_EQ(r.header().boundary[1], schema::Boundary::kPeriodic);
  EXPECT_EQ(r.header().scene.number("sidewalls", -1), 0.0);
  EXPECT_EQ(r.header().walls[0].geometry[2], 112.0);
  const auto pos = out.find("\"worst_rigidity_deviation\": ");
  ASSERT_NE(pos, std::string::npos);
  // Clumps intact across the y boundary: within the 6-digit tolerance (README: 9e-5 in CS;
  // here up to 1.0e-4, as coordinates of order 20 print with an error of up to 5e-5).
  EXPECT_LT(std::stod(out.substr(pos + 28)), 2e-4);
  const schema::Frame f = r.read(29);
  for (std::size_t b = 0; b < 500; ++b) {
    EXPECT_GE(f.position[3 * b + 1], 0.0);
    EXPECT_LT(f.position[3 * b + 1], 10.3923);
  }
}

TEST(LiggghtsImport, ShippedValidationDumps) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(cli(quoted(test::shipped("val_a")) + " -o " + quoted(dir / "a.h5") + " --dt 1e-5", &out), 0) << out;
  schema::TrajectoryReader a(dir / "a.h5");
  EXPECT_EQ(a.frames(), 2001u);
  EXPECT_EQ(a.header().bodies(), 1u);
  EXPECT_EQ(a.header().templates[0].spheres, 1);
  EXPECT_EQ(a.header().templates[0].aspect_ratio, 1.0);
  EXPECT_TRUE(a.header().walls.empty());
  EXPECT_NEAR(a.read(0).position[2], 0.6, test::kRoundOff);
  EXPECT_NEAR(a.read(0).velocity[2], -1.0, test::kRoundOff);
  // val_b (5000 frames of 2 clumps, %.10g): parsed and built without writing, to keep the test short.
  ImportOptions o;
  o.inputs = {test::shipped("val_b")};
  o.dt = 1e-5;
  const ImportSummary b = import_liggghts(o);
  EXPECT_EQ(b.frames, 5000u);
  EXPECT_EQ(b.bodies, 2u);
  EXPECT_EQ(b.aspect_ratio, 2.0);
  EXPECT_LT(b.worst_rigidity, 1e-8);  // 10 significant digits
  EXPECT_NEAR(*b.mass_column, 2.3752, kMonteCarloMass);  // the two clumps' Monte Carlo masses 2.374845, 2.375613
}

// ---- synthetic dumps --------------------------------------------------------------------

struct Imported {
  std::vector<schema::Frame> frames;
  schema::TrajectoryHeader header;
};

Imported read_back(const fs::path& p) {
  schema::TrajectoryReader r(p);
  Imported out{{}, r.header()};
  for (std::size_t i = 0; i < r.frames(); ++i) out.frames.push_back(r.read(i));
  return out;
}

void expect_same_bodies(const Imported& a, const Imported& b, double tol) {
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    const auto &fa = a.frames[i], &fb = b.frames[i];
    EXPECT_EQ(fa.step, fb.step);
    ASSERT_EQ(fa.position.size(), fb.position.size());
    for (std::size_t k = 0; k < fa.position.size(); ++k) {
      EXPECT_NEAR(fa.position[k], fb.position[k], tol) << i << " " << k;
      EXPECT_NEAR(fa.velocity[k], fb.velocity[k], tol) << i << " " << k;
      EXPECT_NEAR(fa.angular_velocity[k], fb.angular_velocity[k], tol) << i << " " << k;
    }
    for (std::size_t k = 0; k < fa.orientation.size(); ++k) EXPECT_NEAR(fa.orientation[k], fb.orientation[k], tol);
    EXPECT_EQ(fa.image, fb.image);
  }
}

const long kSteps[] = {0, 5000, 10000};

// Three frames of a moving synthetic scene.
std::vector<test::SyntheticScene> three_frames(unsigned seed) {
  std::vector<test::SyntheticScene> out{test::make_scene(seed, 40)};
  for (int i = 1; i < 3; ++i) {
    out.push_back(out.back());
    test::advance(out.back(), 0.7);
  }
  return out;
}

TEST(LiggghtsImport, NoMolShuffledOneFilePerFrameGivesTheSameClumps) {
  test::TempDir dir;
  const auto scenes = three_frames(21);
  std::string one;
  for (int i = 0; i < 3; ++i) one += test::dump_frame(scenes[i], kSteps[i], {});
  test::write_gz(dir / "all.txt.gz", one);
  test::DumpStyle st;
  st.mol = false;
  st.shuffle = true;
  for (int i = 0; i < 3; ++i)
    test::write_file(dir / ("dump." + std::to_string(kSteps[i]) + ".txt"), test::dump_frame(scenes[i], kSteps[i], st, 5 + i));
  std::string out;
  ASSERT_EQ(cli(quoted(dir / "all.txt.gz") + " -o " + quoted(dir / "mol.h5") + " --dt 1e-3", &out), 0) << out;
  // Lexical (glob) order puts dump.10000 before dump.5000: the importer orders by timestep.
  ASSERT_EQ(cli(quoted(dir / "dump.0.txt") + " " + quoted(dir / "dump.10000.txt") + " " + quoted(dir / "dump.5000.txt") +
                    " --spheres-per-clump 3 -o " + quoted(dir / "ids.h5") + " --dt 1e-3",
                &out),
            0)
      << out;
  EXPECT_NE(out.find("3 consecutive atom ids per clump"), std::string::npos) << out;
  const Imported mol = read_back(dir / "mol.h5"), ids = read_back(dir / "ids.h5");
  EXPECT_EQ(ids.header.id, (std::vector<std::int64_t>(mol.header.id)));  // mol k = k-th clump by id
  expect_same_bodies(mol, ids, kBitIdentical);
  EXPECT_NEAR(ids.frames[2].time, 10.0, test::kRoundOff);
  // The same files as a quoted pattern, which rodflow expands itself (no shell glob): the same bodies.
  ASSERT_EQ(cli(quoted(dir / "dump.*.txt") + " --spheres-per-clump 3 -o " + quoted(dir / "pattern.h5") + " --dt 1e-3", &out),
            0)
      << out;
  expect_same_bodies(read_back(dir / "pattern.h5"), ids, kBitIdentical);
  EXPECT_EQ(match_files(dir / "dump.*.txt"),
            (std::vector<fs::path>{dir / "dump.0.txt", dir / "dump.10000.txt", dir / "dump.5000.txt"}))
      << "name order; the import orders them by timestep";
  EXPECT_EQ(expand_inputs({dir / "all.txt.gz", dir / "dump.1*.txt"}),
            (std::vector<fs::path>{dir / "all.txt.gz", dir / "dump.10000.txt"}));
  EXPECT_EQ(cli(quoted(dir / "nothing.*.txt") + " -o " + quoted(dir / "none.h5") + " --dt 1e-3", &out), 1) << out;
  EXPECT_NE(out.find((dir / "nothing.*.txt").string() + ": no file matches this pattern"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "none.h5"));
  // And both agree with the scene's truth (the last frame: unwrap x with the image).
  for (std::size_t k = 0; k < 40; ++k)
    for (int a = 0; a < 3; ++a) {
      const double unwrapped = ids.frames[2].position[3 * k + a] + (a == 0 ? 10.0 * ids.frames[2].image[3 * k] : 0.0);
      EXPECT_NEAR(unwrapped, scenes[2].clumps[k].centre[a], kFixturePrinted);
    }
}

TEST(LiggghtsImport, ScaledCoordinatesAndUnknownItems) {
  test::TempDir dir;
  const auto scenes = three_frames(22);
  test::DumpStyle plain, scaled, scaled_unwrapped;
  scaled.scaled = true;
  scaled.unknown_item = true;
  scaled_unwrapped.scaled = scaled_unwrapped.unwrapped = true;
  scaled_unwrapped.reorder_columns = true;
  for (auto [name, st] : std::vector<std::pair<std::string, test::DumpStyle>>{
           {"plain", plain}, {"xs", scaled}, {"xsu", scaled_unwrapped}}) {
    std::string text;
    for (int i = 0; i < 3; ++i) text += test::dump_frame(scenes[i], kSteps[i], st);
    test::write_file(dir / (name + ".txt"), text);
    std::string out;
    ASSERT_EQ(cli(quoted(dir / (name + ".txt")) + " -o " + quoted(dir / (name + ".h5")) + " --dt 1", &out), 0) << out;
  }
  const Imported plain_i = read_back(dir / "plain.h5");
  expect_same_bodies(plain_i, read_back(dir / "xs.h5"), kFixturePrinted);  // %.12g of xs times L = 10
  expect_same_bodies(plain_i, read_back(dir / "xsu.h5"), kFixturePrinted);
}

TEST(LiggghtsImport, RepeatedTimestepKeepsTheLaterFrame) {
  test::TempDir dir;
  auto scenes = three_frames(23);
  auto later = scenes[1];
  test::advance(later, 0.1);  // a different frame with the same timestep
  test::write_file(dir / "a.txt", test::dump_frame(scenes[0], 0, {}) + test::dump_frame(scenes[1], 5000, {}));
  test::write_file(dir / "b.txt", test::dump_frame(later, 5000, {}) + test::dump_frame(scenes[2], 10000, {}));
  test::write_file(dir / "ref.txt", test::dump_frame(scenes[0], 0, {}) + test::dump_frame(later, 5000, {}) +
                                        test::dump_frame(scenes[2], 10000, {}));
  std::string out;
  ASSERT_EQ(cli(quoted(dir / "b.txt") + " " + quoted(dir / "a.txt") + " -o " + quoted(dir / "dup.h5") + " --dt 1", &out), 0)
      << out;
  EXPECT_NE(out.find("warning: timestep 5000 repeats the frame at"), std::string::npos) << out;
  ASSERT_EQ(cli(quoted(dir / "ref.txt") + " -o " + quoted(dir / "ref.h5") + " --dt 1", &out), 0) << out;
  expect_same_bodies(read_back(dir / "ref.h5"), read_back(dir / "dup.h5"), kBitIdentical);
}

TEST(LiggghtsImport, TimestepGoingBackReplacesTheLaterFrames) {
  // A restarted run appending to its dump: 0, 5000, 10000, then 5000 (new), 10000 (new).
  test::TempDir dir;
  auto scenes = three_frames(24);
  auto s1 = scenes[1], s2 = scenes[2];
  test::advance(s1, 0.05);
  test::advance(s2, 0.05);
  std::string text;
  for (int i = 0; i < 3; ++i) text += test::dump_frame(scenes[i], kSteps[i], {});
  text += test::dump_frame(s1, 5000, {}) + test::dump_frame(s2, 10000, {});
  test::write_file(dir / "restart.txt", text);
  test::write_file(dir / "ref.txt", test::dump_frame(scenes[0], 0, {}) + test::dump_frame(s1, 5000, {}) +
                                        test::dump_frame(s2, 10000, {}));
  std::string out;
  ASSERT_EQ(cli(quoted(dir / "restart.txt") + " -o " + quoted(dir / "r.h5") + " --dt 1 --json", &out), 0) << out;
  EXPECT_NE(out.find("goes back"), std::string::npos) << out;
  EXPECT_NE(out.find("\"frames_parsed\": 5"), std::string::npos) << out;
  ASSERT_EQ(cli(quoted(dir / "ref.txt") + " -o " + quoted(dir / "ref.h5") + " --dt 1", &out), 0) << out;
  expect_same_bodies(read_back(dir / "ref.h5"), read_back(dir / "r.h5"), kBitIdentical);
}

TEST(LiggghtsImport, TruncatedLastFrameIsDroppedWithAWarning) {
  test::TempDir dir;
  const auto scenes = three_frames(25);
  std::string text;
  for (int i = 0; i < 3; ++i) text += test::dump_frame(scenes[i], kSteps[i], {});
  test::write_file(dir / "t.txt", text.substr(0, text.size() - 500));
  std::string out;
  ASSERT_EQ(cli(quoted(dir / "t.txt") + " -o " + quoted(dir / "t.h5") + " --dt 1", &out), 0) << out;
  EXPECT_NE(out.find("warning: the last frame (timestep 10000, line"), std::string::npos) << out;
  EXPECT_NE(out.find("is truncated"), std::string::npos) << out;
  EXPECT_EQ(read_back(dir / "t.h5").frames.size(), 2u);
}

TEST(LiggghtsImport, SceneFileGivesTheTemplateAndDt) {
  test::TempDir dir;
  const auto scenes = three_frames(26);
  test::DumpStyle st;
  st.mol = false;
  std::string text;
  for (int i = 0; i < 3; ++i) text += test::dump_frame(scenes[i], kSteps[i], st);
  test::write_file(dir / "d.txt", text);
  test::write_file(dir / "scene.toml", "[scene]\naspect_ratio = 2.0\nspheres_per_clump = 0\n[run]\ndt = 2e-5\n");
  std::string out;
  ASSERT_EQ(cli(quoted(dir / "d.txt") + " --scene " + quoted(dir / "scene.toml") + " -o " + quoted(dir / "s.h5"), &out), 0)
      << out;
  const Imported s = read_back(dir / "s.h5");
  EXPECT_EQ(s.header.bodies(), 40u);  // 3 spheres per clump from the scene's R = 2 template
  EXPECT_NEAR(s.frames[2].time, 0.2, test::kRoundOff);
  EXPECT_NE(s.header.scene.toml.find("aspect_ratio = 2.0"), std::string::npos);
  EXPECT_EQ(out.find("notice"), std::string::npos) << out;  // dt came from the scene
}

// ---- bad input --------------------------------------------------------------------------

struct BadCase {
  std::string name;
  std::string text;       // dump text
  std::string expected;   // after "rodflow: <dir>/": "<file>:<line>: <what>"
};

std::string edit(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

TEST(LiggghtsImport, BadInputExitsOneWithFileAndLineAndLeavesNoOutput) {
  test::TempDir dir;
  const auto scenes = three_frames(27);
  const std::string f0 = test::dump_frame(scenes[0], 0, {}), f1 = test::dump_frame(scenes[1], 5000, {});
  const std::string good = f0 + f1;
  const std::size_t rows0 = 4 + 40 * 3 + 4;  // frame 0: header 9 lines, rows on lines 10..137
  const std::string second = std::to_string(9 + rows0 + 1);  // line of frame 1's TIMESTEP
  std::vector<BadCase> cases = {
      {"missing_column.txt", edit(good, "ITEM: ATOMS id type mol x y z", "ITEM: ATOMS id type mol x y"),
       "missing_column.txt:9: missing column 'z' (or zu, zs, zsu)"},
      {"non_numeric.txt", edit(good, "\n12 1 3 ", "\n12 1 3 1.2.3 "),
       "non_numeric.txt:21: field 4 (x) '1.2.3' is not a number of the expected kind"},
      {"nan.txt", edit(good, "\n12 1 3 ", "\n12 1 3 nan "), "nan.txt:21: field 4 (x) is nan: not a finite number"},
      {"count.txt", edit(good, "ATOMS\n128\n", "ATOMS\n129\n"),
       "count.txt:" + second + ": atom count disagrees with the rows: NUMBER OF ATOMS is 129 but the ATOMS block has 128 rows"},
      {"empty.txt", "", "empty.txt:1: empty file"},
      {"sphere_count.txt", edit(good, "\n12 1 3 ", "\n12 1 4 "),
       "sphere_count.txt:20: clump mol 3 has 2 spheres, expected 3 (as most clumps)"},
      {"not_a_dump.txt", "id type x y z\n1 1 0 0 0\n",
       "not_a_dump.txt:1: not a LAMMPS dump: expected 'ITEM: TIMESTEP', found 'id type x y z'"},
      {"missing.txt", "", "missing.txt: No such file or directory"},
  };
  const std::string existing = "an existing file that must survive\n";
  for (const auto& c : cases) {
    if (c.name != "missing.txt") test::write_file(dir / c.name, c.text);
    for (bool with_existing : {false, true}) {
      const fs::path output = dir / (c.name + ".h5");
      fs::remove(output);
      if (with_existing) test::write_file(output, existing);
      std::string out;
      EXPECT_EQ(cli(quoted(dir / c.name) + " -o " + quoted(output) + " --dt 1", &out), 1) << c.name << ": " << out;
      const auto lines = lines_of(out);
      ASSERT_EQ(lines.size(), 1u) << out;
      EXPECT_EQ(lines[0], "rodflow: " + (dir / c.expected).string()) << c.name;
      if (with_existing)
        EXPECT_EQ(test::read_file(output), existing) << c.name;
      else
        EXPECT_FALSE(fs::exists(output)) << c.name;
      for (const auto& e : fs::directory_iterator(dir.path()))  // no temporary left behind
        EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
    }
  }
  // A bad frame after good ones also leaves nothing (the writer had started).
  test::write_file(dir / "late.txt", f0 + edit(f1, "\n12 1 3 ", "\n12 1 3 inf "));
  std::string out;
  EXPECT_EQ(cli(quoted(dir / "late.txt") + " -o " + quoted(dir / "late.h5") + " --dt 1", &out), 1) << out;
  EXPECT_NE(out.find("late.txt:" + std::to_string(9 + rows0 + 9 + 12) + ": field 4 (x) is inf"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "late.h5"));
  // A usage error is exit 2.
  EXPECT_EQ(cli(quoted(dir / "empty.txt") + " -o " + quoted(dir / "u.h5") + " --dt -1", &out), 2) << out;
}

// ---- SI dumps ----------------------------------------------------------------------------

// The CS dump in SI units: each dimensional column of the first `frames` frames multiplied by its
// unit (positions, box, radius by d; velocities by sqrt(g d); angular velocities by sqrt(g/d);
// forces by m g; masses by m), written with 17 significant digits so that the text adds no
// rounding of its own.
struct Si {
  double d = 0.002, g = 9.81, density = 2500.0;
  double m() const { return density * 3.14159265358979323846 * d * d * d / 6.0; }
  double t() const { return std::sqrt(d / g); }
};

void write_si_dump(const fs::path& reduced, const fs::path& out, const Si& si, int frames) {
  gzFile in = gzopen(reduced.c_str(), "rb");
  ASSERT_NE(in, nullptr);
  std::ofstream o(out);
  char buf[8192];
  std::vector<double> factor;  // per ATOMS column
  int frame = -1, bounds_left = 0;
  char num[40];
  auto put = [&](double v) {
    std::snprintf(num, sizeof num, "%.17g", v);
    o << num;
  };
  while (gzgets(in, buf, sizeof buf)) {
    std::string line(buf);
    if (line.rfind("ITEM: TIMESTEP", 0) == 0 && ++frame == frames) break;
    if (bounds_left > 0) {
      --bounds_left;
      std::istringstream b(line);
      double lo, hi;
      b >> lo >> hi;
      put(lo * si.d);
      o << " ";
      put(hi * si.d);
      o << "\n";
      continue;
    }
    if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) bounds_left = 3;
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream h(line.substr(11));
      factor.clear();
      for (std::string c; h >> c;) {
        double f = 1.0;
        if (c == "x" || c == "y" || c == "z" || c == "radius") f = si.d;
        if (c == "vx" || c == "vy" || c == "vz") f = std::sqrt(si.g * si.d);
        if (c == "omegax" || c == "omegay" || c == "omegaz") f = std::sqrt(si.g / si.d);
        if (c == "fx" || c == "fy" || c == "fz") f = si.m() * si.g;
        if (c == "mass") f = si.m();
        factor.push_back(f);
      }
      o << line;
      continue;
    }
    if (line.rfind("ITEM:", 0) == 0 || factor.empty()) {
      o << line;
      continue;
    }
    // Rows follow the ATOMS line until the next ITEM; the two lines after TIMESTEP and NUMBER OF
    // ATOMS are single integers (one field), rows have one field per column.
    std::istringstream r(line);
    std::vector<std::string> fields{std::istream_iterator<std::string>(r), {}};
    if (fields.size() != factor.size()) {
      o << line;
      continue;
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (c) o << " ";
      if (factor[c] == 1.0)
        o << fields[c];
      else
        put(std::stod(fields[c]) * factor[c]);
    }
    o << "\n";
  }
  gzclose(in);
}

// Each SI value is multiplied by its unit once (a rounding of 2^-53 relative), printed exactly
// and divided by it once more on import: values agree within a few 1e-16 relative; body axes and
// centres are differences and means of positions of order 20 d over spacings of 0.5 d, which
// multiplies that by ~40. 1e-12 is far above both and far below any real disagreement.
constexpr double kSiRoundTrip = 1e-12;
// LIGGGHTS's Monte Carlo clump mass, 2.37624 m for the R = 2 template's exact 2.375 m: a sphere
// mass taken from the mass column is 5.2e-4 too large.
constexpr double kMassColumnScale = 1e-3;
constexpr int kSiFrames = 12;

void expect_same(const std::vector<double>& a, const std::vector<double>& b, double tol, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(test::near_relative(a[k], b[k], tol)) << what << " " << k;
}
void expect_same(const std::array<double, 3>& a, const std::array<double, 3>& b, double tol, const std::string& what) {
  expect_same(std::vector<double>(a.begin(), a.end()), std::vector<double>(b.begin(), b.end()), tol, what);
}

TEST(LiggghtsImport, SiDumpImportsToTheSameTrajectoryAsTheReducedOne) {
  test::TempDir dir;
  const Si si;
  write_si_dump(test::shipped("cs"), dir / "si.txt", si, kSiFrames);
  std::string out;
  ASSERT_EQ(cli(quoted(test::shipped("cs")) + " -o " + quoted(dir / "reduced.h5") + " --dt 2e-5", &out), 0) << out;
  char dt[64];
  std::snprintf(dt, sizeof dt, "%.17g", 2e-5 * si.t());  // the same time step in seconds
  ASSERT_EQ(cli(quoted(dir / "si.txt") + " -o " + quoted(dir / "si.h5") +
                    " --units si --diameter 0.002 --gravity 9.81 " + "--density 2500 --dt " + dt + " --json",
                &out),
            0)
      << out;
  const auto json = nlohmann::json::parse(out.substr(out.find('{')));
  EXPECT_EQ(json["units"], "si");
  EXPECT_EQ(json["scale"]["d_m"], 0.002);
  const Imported r = read_back(dir / "reduced.h5"), s = read_back(dir / "si.h5");
  ASSERT_EQ(s.frames.size(), static_cast<std::size_t>(kSiFrames));
  EXPECT_EQ(s.header.templates[0].aspect_ratio, r.header.templates[0].aspect_ratio);
  EXPECT_EQ(s.header.id, r.header.id);
  EXPECT_EQ(s.header.mass, r.header.mass);
  expect_same(s.header.origin, r.header.origin, kSiRoundTrip, "origin");
  ASSERT_EQ(s.header.walls.size(), r.header.walls.size());
  for (std::size_t w = 0; w < r.header.walls.size(); ++w)
    expect_same(s.header.walls[w].geometry, r.header.walls[w].geometry, kSiRoundTrip, "wall geometry");
  for (const char* key : {"lx", "ly", "dt"})
    EXPECT_TRUE(test::near_relative(s.header.scene.numbers.at(key), r.header.scene.numbers.at(key), kSiRoundTrip))
        << key;
  for (int i = 0; i < kSiFrames; ++i) {
    const auto &a = s.frames[i], &b = r.frames[i];
    const std::string at = "frame " + std::to_string(i) + ": ";
    EXPECT_EQ(a.step, b.step);
    EXPECT_TRUE(test::near_relative(a.time, b.time, kSiRoundTrip)) << at;
    expect_same(a.box_edges, b.box_edges, kSiRoundTrip, at + "box");
    expect_same(a.position, b.position, kSiRoundTrip, at + "position");
    expect_same(a.velocity, b.velocity, kSiRoundTrip, at + "velocity");
    expect_same(a.orientation, b.orientation, kSiRoundTrip, at + "orientation");
    expect_same(a.angular_velocity, b.angular_velocity, kSiRoundTrip, at + "angular velocity");
    EXPECT_EQ(a.image, b.image) << at;
    for (std::size_t w = 0; w < b.walls.size(); ++w) {
      expect_same(a.walls[w].position, b.walls[w].position, kSiRoundTrip, at + "wall position");
      expect_same(a.walls[w].velocity, b.walls[w].velocity, kSiRoundTrip, at + "wall velocity");
      expect_same(a.walls[w].force, b.walls[w].force, kSiRoundTrip, at + "wall force");
    }
    expect_same(a.observables, b.observables, kSiRoundTrip, at + "observables");
  }
  // The scale is in the file and in its provenance.
  EXPECT_EQ(s.header.scale.length_m, 0.002);
  EXPECT_TRUE(test::near_relative(s.header.scale.time_s, si.t(), 1e-9));  // written with 10 digits
  EXPECT_TRUE(test::near_relative(s.header.scale.mass_kg / si.m(), 1.0, 1e-9));
  EXPECT_FALSE(r.header.scale.known());
  const auto& notes = s.header.provenance.notes;
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.rfind("units: an SI dump (--units si) converted to reduced units: 1 d = 0.002 m (--diameter), g = 9.81",
                   0) == 0;
  })) << ::testing::PrintToString(notes);
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("from --density 2500 kg/m^3") != std::string::npos;
  })) << ::testing::PrintToString(notes);
}

TEST(LiggghtsImport, SiSphereMassFromTheMassColumnWithoutDensity) {
  test::TempDir dir;
  const Si si;
  write_si_dump(test::shipped("cs"), dir / "si.txt", si, 3);
  std::string out;
  ASSERT_EQ(cli(quoted(test::shipped("cs")) + " -o " + quoted(dir / "reduced.h5") + " --dt 2e-5", &out), 0) << out;
  ASSERT_EQ(cli(quoted(dir / "si.txt") + " -o " + quoted(dir / "si.h5") + " --units si --diameter 0.002", &out), 0)
      << out;
  const Imported r = read_back(dir / "reduced.h5"), s = read_back(dir / "si.h5");
  EXPECT_TRUE(test::near_relative(s.header.scale.mass_kg / si.m(), 1.0, kMassColumnScale)) << s.header.scale.mass_kg;
  std::size_t top = 0;
  while (top < r.header.walls.size() && r.header.walls[top].name != "top") ++top;
  ASSERT_LT(top, r.header.walls.size());
  const auto& top_r = r.frames[2].walls[top].force;
  const auto& top_s = s.frames[2].walls[top].force;
  ASSERT_NE(top_r[2], 0.0);
  EXPECT_NEAR(top_s[2] / top_r[2], 1.0, kMassColumnScale);
  const auto& notes = s.header.provenance.notes;
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("from the dump's mass column") != std::string::npos;
  })) << ::testing::PrintToString(notes);
  EXPECT_TRUE(s.header.time_is_step);  // no --dt: time = step
}

TEST(LiggghtsImport, SiDumpIsRefusedWithoutTheOptionAndWithAnotherDiameter) {
  test::TempDir dir;
  write_si_dump(test::shipped("cs"), dir / "si.txt", Si{}, 2);
  std::string out;
  EXPECT_EQ(cli(quoted(dir / "si.txt") + " -o " + quoted(dir / "x.h5") + " --dt 1e-5", &out), 1) << out;
  auto lines = lines_of(out);
  ASSERT_EQ(lines.size(), 1u) << out;
  EXPECT_EQ(lines[0].rfind("rodflow: " + (dir / "si.txt:").string(), 0), 0u) << out;
  EXPECT_NE(lines[0].find(": grain sphere diameter 0.002 is far from 1: rodflow reads reduced units (d = 1"),
            std::string::npos)
      << out;
  EXPECT_NE(lines[0].find("imports with --units si --diameter 0.002 [--gravity 9.81]"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "x.h5"));
  EXPECT_EQ(
      cli(quoted(dir / "si.txt") + " -o " + quoted(dir / "x.h5") + " --units si --diameter 0.003 --density 2500", &out),
      1)
      << out;
  lines = lines_of(out);
  ASSERT_EQ(lines.size(), 1u) << out;
  EXPECT_NE(lines[0].find("grain sphere diameter 0.002 m is not --diameter 0.003 m"), std::string::npos) << out;
  // Usage: --units si needs --diameter; the SI options need --units si.
  EXPECT_EQ(cli(quoted(dir / "si.txt") + " -o " + quoted(dir / "x.h5") + " --units si", &out), 2) << out;
  EXPECT_NE(out.find("--units si needs --diameter D"), std::string::npos) << out;
  EXPECT_EQ(cli(quoted(dir / "si.txt") + " -o " + quoted(dir / "x.h5") + " --diameter 0.002", &out), 2) << out;
  EXPECT_NE(out.find("give them with --units si"), std::string::npos) << out;
  EXPECT_EQ(cli(quoted(dir / "si.txt") + " -o " + quoted(dir / "x.h5") + " --units cgs --diameter 0.2", &out), 2)
      << out;
  EXPECT_NE(out.find("--units must be reduced or si, not 'cgs'"), std::string::npos) << out;
}

}  // namespace
}  // namespace rodflow::io
