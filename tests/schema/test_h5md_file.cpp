// Trajectory schema: write -> read -> equal (every field, bit for bit), a writer killed after k
// frames leaves k readable frames, restarts append after a kept prefix, and readers refuse files
// that are not rodflow trajectories or carry an unknown major schema version. The H5MD points of
// schema 1.1 (scalar dimension, hard-linked step/time, units, author); files of schema 1.0 read
// and appended to; H5MD files of other programs read when they carry what rodflow needs, and
// refused naming what they lack. (tests/schema/test_h5md_readers.cpp checks the layout with h5py
// and MDAnalysis.)
#include <hdf5.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <map>
#include <random>

#include "rodflow/common/error.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/version.h"
#include "test_util.h"

namespace rodflow::schema {
namespace {

TrajectoryHeader make_header(std::size_t n) {
  TrajectoryHeader h;
  h.boundary = {Boundary::kPeriodic, Boundary::kNone, Boundary::kNone};
  h.origin = {0.0, 0.0, -1.0};
  h.templates.push_back(geometry::make_clump_template(2.0));
  for (std::size_t i = 0; i < n; ++i) {
    h.id.push_back(static_cast<std::int64_t>(i + 1));
    h.species.push_back(0);
    h.mass.push_back(h.templates[0].mass);
    h.inertia.insert(h.inertia.end(), h.templates[0].inertia.begin(), h.templates[0].inertia.end());
  }
  h.walls.push_back({"bottom", "bumpy", {1.5, 1.0, 98, 0.0}, "triangular lattice"});
  h.walls.push_back({"side_lo", "plane", {0, 0, 0, 0, 1, 0}, "sidewall"});
  h.observables = {"kinetic_energy", "max_overlap"};
  h.scene.numbers = {{"aspect_ratio", 2.0}, {"ly", 10.0}, {"v_tilde", 1.0}};
  h.scene.strings = {{"kind", "cs"}, {"drive", "bottom"}};
  h.scene.toml = "[scene]\nkind = \"cs\"\n";
  h.provenance.source = "test";
  h.provenance.inputs.push_back({"a.txt", std::string(64, 'a'), 12});
  h.provenance.notes = {"note one", "note two"};
  h.provenance.created = "2026-12-14T00:00:00Z";
  h.author = "Ada Lovelace";
  h.scale = {0.002, 0.014278431229270643, 1.0471975511965976e-05};
  return h;
}

Frame make_frame(const TrajectoryHeader& h, int k) {
  std::mt19937_64 rng(1000 + k);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  Frame f;
  f.resize(h);
  f.step = 1000 * k;
  f.time = 0.02 * k;
  f.box_edges = {21.0, 10.0, 23.0 + 0.1 * k};
  for (auto* v : {&f.position, &f.velocity, &f.orientation, &f.angular_velocity})
    for (double& x : *v) x = u(rng);
  for (std::size_t i = 0; i < f.image.size(); ++i) f.image[i] = static_cast<std::int32_t>(i % 7) - 3 + k;
  for (auto& w : f.walls) {
    w.position = {u(rng), u(rng), u(rng)};
    w.velocity = {u(rng), u(rng), u(rng)};
    w.force = {u(rng), u(rng), u(rng)};
  }
  for (double& o : f.observables) o = u(rng);
  return f;
}

void expect_equal(const Frame& a, const Frame& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.box_edges, b.box_edges);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.orientation, b.orientation);
  EXPECT_EQ(a.angular_velocity, b.angular_velocity);
  EXPECT_EQ(a.image, b.image);
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t w = 0; w < a.walls.size(); ++w) {
    EXPECT_EQ(a.walls[w].position, b.walls[w].position);
    EXPECT_EQ(a.walls[w].velocity, b.walls[w].velocity);
    EXPECT_EQ(a.walls[w].force, b.walls[w].force);
  }
  EXPECT_EQ(a.observables, b.observables);
}

TEST(H5mdFile, RoundTripIsExact) {
  test::TempDir dir;
  const auto h = make_header(37);
  {
    TrajectoryWriter w(dir / "t.h5", h);
    for (int k = 0; k < 5; ++k) w.append(make_frame(h, k));
    EXPECT_EQ(w.frames(), 5u);
  }
  TrajectoryReader r(dir / "t.h5");
  EXPECT_EQ(r.version().major, kSchemaMajor);
  ASSERT_EQ(r.frames(), 5u);
  const auto& g = r.header();
  EXPECT_EQ(g.boundary, h.boundary);
  EXPECT_EQ(g.origin, h.origin);
  EXPECT_EQ(g.id, h.id);
  EXPECT_EQ(g.species, h.species);
  EXPECT_EQ(g.mass, h.mass);
  EXPECT_EQ(g.inertia, h.inertia);
  ASSERT_EQ(g.templates.size(), 1u);
  EXPECT_EQ(g.templates[0].offsets, h.templates[0].offsets);
  EXPECT_EQ(g.templates[0].mass, h.templates[0].mass);
  EXPECT_EQ(g.templates[0].rule, h.templates[0].rule);
  ASSERT_EQ(g.walls.size(), 2u);
  EXPECT_EQ(g.walls[0].name, "bottom");
  EXPECT_EQ(g.walls[1].geometry, h.walls[1].geometry);
  EXPECT_EQ(g.observables, h.observables);
  EXPECT_EQ(g.scene.numbers, h.scene.numbers);
  EXPECT_EQ(g.scene.strings, h.scene.strings);
  EXPECT_EQ(g.scene.toml, h.scene.toml);
  EXPECT_EQ(g.provenance.notes, h.provenance.notes);
  EXPECT_EQ(g.provenance.inputs[0].sha256, h.provenance.inputs[0].sha256);
  EXPECT_EQ(g.provenance.inputs[0].bytes, 12u);
  EXPECT_EQ(g.author, h.author);
  EXPECT_FALSE(g.time_is_step);
  // The SI sizes are written as "0.002 m" with 10 significant digits.
  constexpr double kTenDigits = 1e-9;
  EXPECT_NEAR(g.scale.length_m / h.scale.length_m, 1.0, kTenDigits);
  EXPECT_NEAR(g.scale.time_s / h.scale.time_s, 1.0, kTenDigits);
  EXPECT_NEAR(g.scale.mass_kg / h.scale.mass_kg, 1.0, kTenDigits);
  for (int k = 0; k < 5; ++k) expect_equal(r.read(k), make_frame(h, k));
  EXPECT_EQ(r.times()[3], 0.06);
  int visited = 0;
  r.for_each(1, 4, [&](const Frame& f) { EXPECT_EQ(f.step, 1000 * (1 + visited++)); });
  EXPECT_EQ(visited, 3);
  EXPECT_THROW(r.read(5), DataError);
}

TEST(H5mdFile, WriterKilledAfterKFramesKeepsThem) {
  // A child process appends k frames, then kills itself with SIGKILL in the middle of the next
  // append's data (after some datasets were extended). The parent reads k complete frames.
  test::TempDir dir;
  const auto h = make_header(200);
  const auto path = dir / "killed.h5";
  const int k = 4;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    TrajectoryWriter w(path, h);
    for (int i = 0; i < k; ++i) w.append(make_frame(h, i));
    // Start frame k by hand: extend and write part of it, then die without flushing.
    Frame f = make_frame(h, k);
    f.observables.pop_back();  // invalid size: append throws after nothing was written
    try {
      w.append(f);
    } catch (...) {
    }
    raise(SIGKILL);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  TrajectoryReader r(path);
  ASSERT_EQ(r.frames(), static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) expect_equal(r.read(i), make_frame(h, i));
}

TEST(H5mdFile, WriterKilledAtRandomMomentsLeavesReadableFrames) {
  // SIGKILL at an arbitrary point of a long append loop (mid-frame most of the time): every
  // committed frame reads back exactly, and the partial frame is not counted.
  const auto h = make_header(3000);
  std::size_t frames_seen = 0;
  for (int delay_ms : {150, 260, 410}) {
    test::TempDir dir;
    const auto path = dir / "random.h5";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      TrajectoryWriter w(path, h);
      for (int i = 0;; ++i) w.append(make_frame(h, i % 50));
    }
    usleep(delay_ms * 1000);
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    if (!std::filesystem::exists(path)) continue;  // killed before the file existed
    TrajectoryReader r(path);
    frames_seen += r.frames();
    for (std::size_t i = 0; i < r.frames(); ++i) expect_equal(r.read(i), make_frame(h, static_cast<int>(i % 50)));
  }
  EXPECT_GT(frames_seen, 0u);  // the kills did land after some frames were written
}

TEST(H5mdFile, ReopenKeepsPrefixAndAppends) {
  test::TempDir dir;
  const auto h = make_header(10);
  {
    TrajectoryWriter w(dir / "r.h5", h);
    for (int k = 0; k < 6; ++k) w.append(make_frame(h, k));
  }
  {
    auto w = TrajectoryWriter::reopen(dir / "r.h5", 3);
    EXPECT_EQ(w.frames(), 3u);
    for (int k = 3; k < 5; ++k) w.append(make_frame(h, 100 + k));
    EXPECT_THROW(TrajectoryWriter::reopen(dir / "r.h5", 99), DataError);
  }
  TrajectoryReader r(dir / "r.h5");
  ASSERT_EQ(r.frames(), 5u);
  expect_equal(r.read(2), make_frame(h, 2));
  expect_equal(r.read(3), make_frame(h, 103));
  expect_equal(r.read(4), make_frame(h, 104));
}

TEST(H5mdFile, RefusesUnknownMajorVersion) {
  test::TempDir dir;
  const auto h = make_header(3);
  {
    TrajectoryWriter w(dir / "v.h5", h);
    w.append(make_frame(h, 0));
  }
  {
    hid_t file = H5Fopen((dir / "v.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t g = H5Gopen2(file, "/h5md/modules/rodflow", H5P_DEFAULT);
    hid_t a = H5Aopen(g, "version", H5P_DEFAULT);
    const std::int32_t v[2] = {kSchemaMajor + 1, 0};
    H5Awrite(a, H5T_NATIVE_INT32, v);
    H5Aclose(a);
    H5Gclose(g);
    H5Fclose(file);
  }
  try {
    TrajectoryReader r(dir / "v.h5");
    FAIL() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 2.0 is not supported"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("v.h5"), std::string::npos) << e.what();
  }
}

TEST(H5mdFile, RefusesNonTrajectories) {
  test::TempDir dir;
  EXPECT_THROW(TrajectoryReader(dir / "missing.h5"), DataError);
  {
    std::FILE* f = std::fopen((dir / "text.h5").c_str(), "w");
    std::fputs("not hdf5\n", f);
    std::fclose(f);
  }
  EXPECT_THROW(TrajectoryReader(dir / "text.h5"), DataError);
  hid_t file = H5Fcreate((dir / "empty.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(file);
  EXPECT_THROW(TrajectoryReader(dir / "empty.h5"), DataError);
}

namespace {

// Replaces the dataset at `path` of a trajectory by one of shape dims (chunked along an
// unlimited first axis when `chunked`), with `write` values (0.5 each) or none at all.
void replace_dataset(const std::filesystem::path& file, const char* path, std::vector<hsize_t> dims, bool chunked,
                     bool write) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Ldelete(f, path, H5P_DEFAULT), 0);
  std::vector<hsize_t> maxdims = dims, chunk = dims;
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (chunked) {
    maxdims[0] = H5S_UNLIMITED;
    chunk[0] = 1;
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  }
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data());
  hid_t d = H5Dcreate2(f, path, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  if (write) {
    std::size_t n = 1;
    for (hsize_t x : dims) n *= x;
    const std::vector<double> values(n, 0.5);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  H5Dclose(d);
  H5Sclose(space);
  H5Pclose(dcpl);
  H5Fclose(f);
}

std::string reader_error(const std::filesystem::path& file) {
  try {
    TrajectoryReader r(file);
    Frame f;
    for (std::size_t i = 0; i < r.frames(); ++i) r.read(i, f);
  } catch (const DataError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

// Found by tests/fuzz/fuzz_trajectory_schema: frames were read into buffers sized from the
// header, whatever the shape of the file's rows (heap overflows), and the header's datasets
// were allocated at the size they claimed before anything was read (2^40 ids: 8 TB).
TEST(H5mdFile, RefusesSeriesWhoseRowsDisagreeWithTheHeader) {
  test::TempDir dir;
  const auto h = make_header(2);
  {
    TrajectoryWriter w(dir / "s.h5", h);
    w.append(make_frame(h, 0));
  }
  replace_dataset(dir / "s.h5", "/particles/clumps/velocity/value", {1, 2, 4}, true, true);
  const std::string e = reader_error(dir / "s.h5");
  EXPECT_NE(e.find("s.h5: /particles/clumps/velocity/value has shape (T, 2, 4), expected (T, 2, 3)"), std::string::npos)
      << e;
  {
    TrajectoryWriter w(dir / "w.h5", h);
    w.append(make_frame(h, 0));
  }
  replace_dataset(dir / "w.h5", "/walls/side_lo/force/value", {1, 9}, true, true);
  const std::string ew = reader_error(dir / "w.h5");
  EXPECT_NE(ew.find("/walls/side_lo/force/value has shape (T, 9), expected (T, 3)"), std::string::npos) << ew;
}

TEST(H5mdFile, RefusesSeriesShorterThanTheCommittedFrames) {
  test::TempDir dir;
  const auto h = make_header(2);
  {
    TrajectoryWriter w(dir / "c.h5", h);
    w.append(make_frame(h, 0));
    w.append(make_frame(h, 1));
  }
  replace_dataset(dir / "c.h5", "/observables/max_overlap/time", {1}, true, true);
  const std::string e = reader_error(dir / "c.h5");
  EXPECT_NE(e.find("/observables/max_overlap/time holds 1 frames; frames_committed is 2"), std::string::npos) << e;
}

TEST(H5mdFile, RefusesCountsTheFileDoesNotStore) {
  test::TempDir dir;
  const auto h = make_header(2);
  {
    TrajectoryWriter w(dir / "n.h5", h);
    w.append(make_frame(h, 0));
  }
  replace_dataset(dir / "n.h5", "/particles/clumps/id", {hsize_t{1} << 40}, true, false);
  const std::string e = reader_error(dir / "n.h5");
  EXPECT_NE(e.find("/particles/clumps/id claims 1099511627776 values in 1099511627776 chunks but stores 0"),
            std::string::npos)
      << e;
  replace_dataset(dir / "n.h5", "/particles/clumps/mass", {2}, false, false);  // contiguous, never written
  replace_dataset(dir / "n.h5", "/particles/clumps/id", {2}, false, true);
  const std::string em = reader_error(dir / "n.h5");
  EXPECT_NE(em.find("/particles/clumps/mass claims 2 values but stores none"), std::string::npos) << em;
}

TEST(H5mdFile, AppendRejectsBadFrames) {
  test::TempDir dir;
  const auto h = make_header(4);
  TrajectoryWriter w(dir / "b.h5", h);
  Frame f = make_frame(h, 0);
  f.position.pop_back();
  EXPECT_THROW(w.append(f), DataError);
  f = make_frame(h, 0);
  f.velocity[2] = std::nan("");
  EXPECT_THROW(w.append(f), DataError);
  EXPECT_EQ(w.frames(), 0u);
}

TEST(H5mdFile, LayoutFollowsH5md) {
  // The paths other tools (h5py users, H5MD readers) rely on.
  test::TempDir dir;
  const auto h = make_header(2);
  {
    TrajectoryWriter w(dir / "l.h5", h);
    w.append(make_frame(h, 0));
  }
  hid_t file = H5Fopen((dir / "l.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  for (const char* p : {"/h5md", "/h5md/creator", "/particles/clumps/position/value", "/particles/clumps/position/step",
                        "/particles/clumps/position/time", "/particles/clumps/orientation/value",
                        "/particles/clumps/box/edges/value", "/particles/clumps/image/value", "/particles/clumps/mass",
                        "/templates/0/offsets", "/walls/bottom/force/value", "/observables/kinetic_energy/value",
                        "/parameters/scene", "/parameters/provenance"}) {
    EXPECT_GT(H5Lexists(file, p, H5P_DEFAULT), 0) << p;
  }
  hid_t set = H5Dopen2(file, "/particles/clumps/position/value", H5P_DEFAULT);
  hid_t dcpl = H5Dget_create_plist(set);
  hsize_t chunk[3];
  EXPECT_EQ(H5Pget_chunk(dcpl, 3, chunk), 3);
  EXPECT_EQ(chunk[0], 1u);
  EXPECT_EQ(chunk[1], 2u);
  EXPECT_EQ(chunk[2], 3u);
  EXPECT_GE(H5Pget_nfilters(dcpl), 2);  // shuffle + deflate
  H5Pclose(dcpl);
  H5Dclose(set);
  H5Fclose(file);
}

}  // namespace
}  // namespace rodflow::schema

namespace rodflow::schema {
namespace {

// Issue 17: on a full disk the writer's error is one line naming the file and the system's
// reason, and no HDF5 object outlives it (the HDF5 library used to crash in H5F__close_cb when
// it closed the failed file at exit). Needs root for a 256 KiB tmpfs; skipped otherwise.
TEST(H5mdFile, FullDiskIsOneLineErrorAndExitDoesNotCrash) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs (a full disk on demand)";
  test::TempDir dir;
  const auto mount_point = dir / "small";
  std::filesystem::create_directories(mount_point);
  if (mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=256k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  const auto path = mount_point / "full.h5";
  const auto message_file = dir / "message.txt";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // Random positions do not compress: 2000 bodies fill 256 KiB within a few frames.
    const auto h = make_header(2000);
    int code = 4;  // never failed
    try {
      TrajectoryWriter w(path, h);
      for (int i = 0; i < 100; ++i) w.append(make_frame(h, i));
    } catch (const DataError& e) {
      std::ofstream(message_file) << e.what();
      code = 3;
    }
    std::exit(code);  // runs the HDF5 library's shutdown, where the crash was
  }
  int status = 0;
  waitpid(pid, &status, 0);
  umount(mount_point.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "child killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  ASSERT_EQ(WEXITSTATUS(status), 3);
  std::ifstream in(message_file);
  const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
}

}  // namespace
}  // namespace rodflow::schema

// ---- schema 1.1: the H5MD points, schema 1.0 files, other programs' files ------------------
namespace rodflow::schema {
namespace {

namespace fs = std::filesystem;

// Read with the HDF5 C API directly, not through the codec under test.
struct File {
  hid_t id;
  explicit File(const fs::path& p, unsigned mode = H5F_ACC_RDONLY) : id(H5Fopen(p.c_str(), mode, H5P_DEFAULT)) {}
  ~File() { H5Fclose(id); }
};

// A fixed- or variable-length string attribute of obj (a path), or "<none>".
std::string text(hid_t file, const std::string& obj, const char* name) {
  if (H5Aexists_by_name(file, obj.c_str(), name, H5P_DEFAULT) <= 0) return "<none>";
  hid_t a = H5Aopen_by_name(file, obj.c_str(), name, H5P_DEFAULT, H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  std::string out;
  if (H5Tis_variable_str(t) > 0) {
    char* p = nullptr;
    H5Aread(a, t, &p);
    out = p ? p : "";
    H5free_memory(p);
  } else {
    std::vector<char> buf(H5Tget_size(t) + 1, '\0');
    H5Aread(a, t, buf.data());
    out = buf.data();
  }
  H5Tclose(t);
  H5Aclose(a);
  return out;
}

haddr_t address(hid_t file, const std::string& path) {
  H5O_info_t info;
  return H5Oget_info_by_name(file, path.c_str(), &info, H5P_DEFAULT) < 0 ? HADDR_UNDEF : info.addr;
}
unsigned links(hid_t file, const std::string& path) {
  H5O_info_t info;
  return H5Oget_info_by_name(file, path.c_str(), &info, H5P_DEFAULT) < 0 ? 0 : info.rc;
}

fs::path write_file(const fs::path& path, const TrajectoryHeader& h, int frames) {
  TrajectoryWriter w(path, h);
  for (int k = 0; k < frames; ++k) w.append(make_frame(h, k));
  return path;
}

// Every time-dependent element of a make_header file.
std::vector<std::string> elements() {
  return {"/particles/clumps/position",    "/particles/clumps/velocity",
          "/particles/clumps/orientation", "/particles/clumps/angular_velocity",
          "/particles/clumps/image",       "/particles/clumps/box/edges",
          "/walls/bottom/position",        "/walls/bottom/velocity",
          "/walls/bottom/force",           "/walls/side_lo/position",
          "/walls/side_lo/velocity",       "/walls/side_lo/force",
          "/observables/kinetic_energy",   "/observables/max_overlap"};
}

TEST(H5mdSchema11, ScalarDimensionAndOneHardLinkedStepAndTime) {
  test::TempDir dir;
  const auto h = make_header(3);
  const auto path = write_file(dir / "l.h5", h, 4);
  {
    File f(path);
    hid_t a = H5Aopen_by_name(f.id, "/particles/clumps/box", "dimension", H5P_DEFAULT, H5P_DEFAULT);
    hid_t space = H5Aget_space(a);
    EXPECT_EQ(H5Sget_simple_extent_type(space), H5S_SCALAR);
    std::int32_t dim = 0;
    H5Aread(a, H5T_NATIVE_INT32, &dim);
    EXPECT_EQ(dim, 3);
    H5Sclose(space);
    H5Aclose(a);
    const auto clock_step = address(f.id, "/particles/clumps/position/step");
    const auto clock_time = address(f.id, "/particles/clumps/position/time");
    ASSERT_NE(clock_step, HADDR_UNDEF);
    for (const auto& e : elements()) {
      EXPECT_EQ(address(f.id, e + "/step"), clock_step) << e;
      EXPECT_EQ(address(f.id, e + "/time"), clock_time) << e;
    }
    // One dataset with a name per element: no copies left anywhere.
    EXPECT_EQ(links(f.id, "/particles/clumps/position/step"), elements().size());
    EXPECT_EQ(links(f.id, "/particles/clumps/position/time"), elements().size());
  }
  TrajectoryReader r(path);
  EXPECT_EQ(r.version().minor, kSchemaMinor);
  ASSERT_EQ(r.frames(), 4u);
  for (int k = 0; k < 4; ++k) expect_equal(r.read(k), make_frame(h, k));
}

TEST(H5mdSchema11, UnitAttributesAsTheUnitsModuleWritesThem) {
  test::TempDir dir;
  const auto path = write_file(dir / "u.h5", make_header(2), 1);
  File f(path);
  const std::map<std::string, std::string> expected = {
      {"/particles/clumps/position/value", "d"},
      {"/particles/clumps/position/time", "tau"},
      {"/particles/clumps/velocity/value", "d tau-1"},
      {"/particles/clumps/angular_velocity/value", "tau-1"},
      {"/particles/clumps/box/edges/value", "d"},
      {"/particles/clumps/box/origin", "d"},
      {"/particles/clumps/mass", "m"},
      {"/particles/clumps/inertia", "m d+2"},
      {"/templates/0/offsets", "d"},
      {"/templates/0/radii", "d"},
      {"/walls/bottom/position/value", "d"},
      {"/walls/bottom/velocity/value", "d tau-1"},
      {"/walls/bottom/force/value", "m d tau-2"},
      {"/observables/kinetic_energy/value", "m d+2 tau-2"},
      {"/observables/max_overlap/value", "d"},
      // Dimensionless: no unit, as the units module asks units only of dimensionful data.
      {"/particles/clumps/orientation/value", "<none>"},
      {"/particles/clumps/image/value", "<none>"},
      {"/particles/clumps/position/step", "<none>"},
  };
  for (const auto& [obj, unit] : expected) EXPECT_EQ(text(f.id, obj, "unit"), unit) << obj;
  EXPECT_EQ(text(f.id, "/h5md/modules/units", "system"), "rodflow reduced");
  EXPECT_EQ(text(f.id, "/h5md/modules/units", "tau"), "sqrt(d/g), g the gravitational acceleration");
  EXPECT_EQ(text(f.id, "/h5md/modules/units", "d_si"), "0.002 m");
  EXPECT_EQ(text(f.id, "/h5md/modules/units", "tau_si"), "0.01427843123 s");
  EXPECT_EQ(text(f.id, "/h5md/modules/units", "m_si"), "1.047197551e-05 kg");
}

TEST(H5mdSchema11, TimeAsStepNumberHasNoUnitAndUnknownScaleNoSiSizes) {
  test::TempDir dir;
  auto h = make_header(2);
  h.time_is_step = true;
  h.scale = {};
  const auto path = write_file(dir / "s.h5", h, 2);
  {
    File f(path);
    EXPECT_EQ(text(f.id, "/particles/clumps/position/time", "unit"), "<none>");
    EXPECT_EQ(text(f.id, "/h5md/modules/units", "d_si"), "<none>");
    EXPECT_EQ(text(f.id, "/h5md/modules/units", "system"), "rodflow reduced");
  }
  TrajectoryReader r(path);
  EXPECT_TRUE(r.header().time_is_step);
  EXPECT_FALSE(r.header().scale.known());
}

TEST(H5mdSchema11, AuthorFromTheWriterElseTheEnvironment) {
  test::TempDir dir;
  auto h = make_header(2);
  const char* saved = std::getenv("USER");
  const std::string user = saved ? saved : "";
  setenv("USER", "rodflow-test-author", 1);
  h.author = "";
  const auto from_env = write_file(dir / "e.h5", h, 1);
  h.author = "Ada Lovelace";
  const auto given = write_file(dir / "g.h5", h, 1);
  if (saved)
    setenv("USER", user.c_str(), 1);
  else
    unsetenv("USER");
  File e(from_env), g(given);
  EXPECT_EQ(text(e.id, "/h5md/author", "name"), "rodflow-test-author");
  EXPECT_EQ(text(g.id, "/h5md/author", "name"), "Ada Lovelace");
  EXPECT_EQ(text(g.id, "/h5md/creator", "name"), "rodflow");
  EXPECT_EQ(text(g.id, "/h5md/creator", "version"), rodflow::kVersion);
  EXPECT_EQ(TrajectoryReader(from_env).header().author, "rodflow-test-author");
}

// The fuzz seed is a two-frame import written by rodflow before schema 1.1: a one-element
// dimension, a step/time copy per element, no units.
fs::path schema_1_0_file() { return test::data_dir().parent_path() / "tests/fuzz/corpus/trajectory_bytes/val_b_2frames.h5"; }

TEST(H5mdSchema11, ReadsSchema10FilesAndAppendsToThem) {
  const fs::path old = schema_1_0_file();
  {
    File f(old);
    hid_t a = H5Aopen_by_name(f.id, "/particles/clumps/box", "dimension", H5P_DEFAULT, H5P_DEFAULT);
    hid_t space = H5Aget_space(a);
    ASSERT_EQ(H5Sget_simple_extent_type(space), H5S_SIMPLE) << "the seed is no longer a schema 1.0 file";
    H5Sclose(space);
    H5Aclose(a);
    ASSERT_NE(address(f.id, "/particles/clumps/velocity/step"), address(f.id, "/particles/clumps/position/step"));
  }
  const TrajectoryReader r(old);
  EXPECT_EQ(r.version().major, 1);
  EXPECT_EQ(r.version().minor, 0);
  ASSERT_EQ(r.frames(), 2u);
  EXPECT_FALSE(r.header().scale.known());
  const Frame second = r.read(1);
  // A restart appends to it: every element keeps writing its own step and time.
  test::TempDir dir;
  const fs::path copy = dir / "old.h5";
  fs::copy_file(old, copy);
  {
    auto w = TrajectoryWriter::reopen(copy, 1);
    Frame f = second;
    f.step += 777;
    f.time += 1.5;
    w.append(f);
  }
  const TrajectoryReader again(copy);
  ASSERT_EQ(again.frames(), 2u);
  EXPECT_EQ(again.read(1).step, second.step + 777);
  EXPECT_EQ(again.read(1).position, second.position);
  File f(copy);
  for (const char* e :
       {"/particles/clumps/velocity/step", "/particles/clumps/box/edges/step", "/observables/kinetic_energy/step"}) {
    hid_t set = H5Dopen2(f.id, e, H5P_DEFAULT);
    ASSERT_GE(set, 0) << e;
    std::vector<std::int64_t> steps(2);
    H5Dread(set, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps.data());
    H5Dclose(set);
    EXPECT_EQ(steps[1], second.step + 777) << e;
  }
}

// A rodflow file without everything that is rodflow's own: the module, walls, observables,
// parameters; another creator.
void strip_to_plain_h5md(const fs::path& path) {
  File f(path, H5F_ACC_RDWR);
  for (const char* p : {"/h5md/modules/rodflow", "/walls", "/observables", "/parameters"})
    H5Ldelete(f.id, p, H5P_DEFAULT);
  hid_t creator = H5Gopen2(f.id, "/h5md/creator", H5P_DEFAULT);
  for (const auto& [name, value] : {std::pair{"name", "other code"}, std::pair{"version", "0.1"}}) {
    H5Adelete(creator, name);
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, std::strlen(value) + 1);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(creator, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, value);
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
  }
  H5Gclose(creator);
}

std::array<double, 3> axis_of(const double* q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
}

TEST(H5mdForeign, ReadsAPlainH5mdFileThatCarriesPositionsOrientationsAndTheLayout) {
  test::TempDir dir;
  auto h = make_header(6);
  const auto path = write_file(dir / "plain.h5", h, 3);
  strip_to_plain_h5md(path);
  {
    const TrajectoryReader r(path);
    EXPECT_EQ(r.version().major, 0);
    ASSERT_EQ(r.frames(), 3u);
    const auto& g = r.header();
    EXPECT_EQ(g.id, h.id);
    EXPECT_EQ(g.mass, h.mass);
    EXPECT_EQ(g.templates[0].offsets, h.templates[0].offsets);
    EXPECT_TRUE(g.walls.empty());
    EXPECT_TRUE(g.observables.empty());
    EXPECT_EQ(g.provenance.source, "h5md file");
    EXPECT_EQ(g.provenance.code_version, "other code 0.1");
    EXPECT_EQ(g.author, h.author);
    for (int k = 0; k < 3; ++k) {
      const Frame a = r.read(k), b = make_frame(h, k);
      EXPECT_EQ(a.step, b.step);
      EXPECT_EQ(a.time, b.time);
      EXPECT_EQ(a.box_edges, b.box_edges);
      EXPECT_EQ(a.position, b.position);
      EXPECT_EQ(a.velocity, b.velocity);
      EXPECT_EQ(a.orientation, b.orientation);
      EXPECT_EQ(a.angular_velocity, b.angular_velocity);
      EXPECT_EQ(a.image, b.image);
    }
  }
  // Rod axes (T, N, 3) in place of quaternions (H5MD proposal 0104), and no velocities.
  {
    File f(path, H5F_ACC_RDWR);
    H5Ldelete(f.id, "/particles/clumps/orientation", H5P_DEFAULT);
    H5Ldelete(f.id, "/particles/clumps/velocity", H5P_DEFAULT);
    hid_t g = H5Gcreate2(f.id, "/particles/clumps/orientation", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Lcreate_hard(f.id, "/particles/clumps/position/step", g, "step", H5P_DEFAULT, H5P_DEFAULT);
    std::vector<double> axes;
    for (int k = 0; k < 3; ++k) {
      const Frame b = make_frame(h, k);
      for (std::size_t i = 0; i < h.bodies(); ++i) {
        const auto u = axis_of(&b.orientation[4 * i]);
        const double norm = std::sqrt(
            b.orientation[4 * i] * b.orientation[4 * i] + b.orientation[4 * i + 1] * b.orientation[4 * i + 1] +
            b.orientation[4 * i + 2] * b.orientation[4 * i + 2] + b.orientation[4 * i + 3] * b.orientation[4 * i + 3]);
        for (double c : u) axes.push_back(c / (norm * norm));  // make_frame's quaternions are not unit
      }
    }
    const hsize_t dims[3] = {3, h.bodies(), 3};
    hid_t space = H5Screate_simple(3, dims, nullptr);
    hid_t set = H5Dcreate2(g, "value", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, axes.data());
    H5Dclose(set);
    H5Sclose(space);
    H5Gclose(g);
  }
  const TrajectoryReader r(path);
  const Frame a = r.read(2), b = make_frame(h, 2);
  EXPECT_TRUE(std::all_of(a.velocity.begin(), a.velocity.end(), [](double v) { return v == 0.0; }));
  const auto& notes = r.header().provenance.notes;
  EXPECT_NE(std::find(notes.begin(), notes.end(), "velocity: not in the file, zero"), notes.end());
  for (std::size_t i = 0; i < h.bodies(); ++i) {
    const auto u = axis_of(&a.orientation[4 * i]), v = axis_of(&b.orientation[4 * i]);
    const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(u[c], v[c] / nv, test::kRoundOff) << "body " << i;
  }
}

TEST(H5mdForeign, RefusalNamesTheFileTheCreatorAndEverythingMissing) {
  test::TempDir dir;
  const auto path = write_file(dir / "poor.h5", make_header(4), 2);
  strip_to_plain_h5md(path);
  {
    File f(path, H5F_ACC_RDWR);
    H5Ldelete(f.id, "/templates", H5P_DEFAULT);
    H5Ldelete(f.id, "/particles/clumps/orientation", H5P_DEFAULT);
    hid_t set = H5Dopen2(f.id, "/particles/clumps/position/value", H5P_DEFAULT);
    H5Adelete(set, "unit");
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, 3);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(set, "unit", t, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, "nm");
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
    H5Dclose(set);
  }
  try {
    TrajectoryReader r(path);
    FAIL() << "expected a refusal";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind(path.string() + ": an H5MD file written by other code 0.1", 0), 0u) << m;
    EXPECT_NE(m.find("/templates (the bodies' sphere layout)"), std::string::npos) << m;
    EXPECT_NE(m.find("/particles/clumps/orientation (body orientations"), std::string::npos) << m;
    EXPECT_NE(m.find("/particles/clumps/position/value is in 'nm'"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace rodflow::schema
