// Checkpoint/restart (minimal_dem/checkpoint.h, System::state/restore, Run::state/restore and
// `rodflow simulate --checkpoint/--resume`): a run restored from a captured state continues
// bit-identically (clumps with sidewalls and bumpy walls; spheres on a slope), a simulate run
// killed with SIGKILL and resumed writes exactly the trajectory of the uninterrupted run, and
// checkpoints of another scene, of an unknown version or damaged are refused.
#include "minimal_dem/checkpoint.h"

#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <thread>
#include <type_traits>

#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/schema/h5md_file.h"
#include "test_util.h"

namespace rodflow::dem {
namespace {

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

// Every member of a state as bytes, by name (System::State::visit lists them all).
std::map<std::string, std::string> bytes_of(const System::State& s) {
  std::map<std::string, std::string> out;
  s.visit([&](const char* name, const auto& m) {
    using T = std::decay_t<decltype(m)>;
    if constexpr (IsVector<T>::value)
      out[name] = std::string(reinterpret_cast<const char*>(m.data()), m.size() * sizeof(m[0]));
    else
      out[name] = std::string(reinterpret_cast<const char*>(&m), sizeof m);
  });
  return out;
}

void expect_same_state(const System::State& a, const System::State& b) {
  const auto ba = bytes_of(a), bb = bytes_of(b);
  ASSERT_EQ(ba.size(), bb.size());
  for (const auto& [name, bytes] : ba) EXPECT_TRUE(bytes == bb.at(name)) << "state member " << name << " differs";
}

// A small preset cell with soft contacts (kn = 2e5: dt = t_c/50 ~ 1.5e-4) so that the grains
// reach the bottom and touch within ~1 time unit.
scene::Scene small_preset(scene::Kind kind, double aspect_ratio, int n) {
  scene::Scene s = scene::preset(kind);
  s.aspect_ratio = aspect_ratio;
  s.lx = 21;
  s.n_particles = n;
  s.kn = 2e5;
  s.settle_time = 1.0;
  s.prep_time = kind == scene::Kind::kSsh ? 0.1 : 0.0;
  s.run_time = 0.1;
  s.output_interval = 0.05;
  return scene::resolve(s);
}

// Runs `total` steps uninterrupted, and `split` steps + checkpoint file + fresh Run + restore +
// the rest; the final states must be identical bit for bit.
void check_restart(const scene::Scene& s, std::int64_t split, bool through_file) {
  Run a(s);
  const std::int64_t total = a.total_steps();
  ASSERT_LT(split, total);
  a.advance(total);
  Run b(s);
  b.advance(split);
  EXPECT_GT(b.system().contacts(), 0) << "the test needs contacts (histories) at the split";
  Run::State captured = b.state();
  if (through_file) {
    test::TempDir dir;
    Checkpoint c;
    c.scene_toml = "test";
    c.scene_sha256 = sha256_hex(c.scene_toml);
    c.frames_written = 7;
    c.run = captured;
    write_checkpoint(dir / "ck.h5", c);
    const Checkpoint r = read_checkpoint(dir / "ck.h5");
    EXPECT_EQ(r.frames_written, 7);
    EXPECT_EQ(r.run.stage, captured.stage);
    expect_same_state(r.run.system, captured.system);
    captured = r.run;
  }
  Run c(s);
  c.restore(captured);
  EXPECT_EQ(c.stage(), b.stage());
  c.advance(total - split);
  EXPECT_EQ(c.stage(), a.stage());
  EXPECT_EQ(c.settle_kinetic_energy(), a.settle_kinetic_energy());
  expect_same_state(c.system().state(), a.system().state());
}

TEST(Checkpoint, ClumpsWithWallsRestartBitIdentical) {
  // cs: R = 2 clumps, sidewalls (plane histories), bumpy bottom then driven, top wall placed
  // and free in z at the stage change, which happens after the split.
  const scene::Scene s = small_preset(scene::Kind::kCs, 2.0, 60);
  const auto settle = static_cast<std::int64_t>(std::llround(s.settle_time / s.dt));
  check_restart(s, settle - 200, true);
  check_restart(s, settle + 150, false);  // after the change: walls moving
}

TEST(Checkpoint, SpheresOnASlopeRestartBitIdentical) {
  // ssh with R = 1 spheres (the engine's sphere path), gravity changed at the two stage changes.
  // Split in the preparation flow at psi = 60 deg, before the change to psi_deg.
  const scene::Scene s = small_preset(scene::Kind::kSsh, 1.0, 200);
  const auto settle = static_cast<std::int64_t>(std::llround(s.settle_time / s.dt));
  check_restart(s, settle + 300, true);
}

TEST(Checkpoint, RestoreRefusesAnotherSystem) {
  dem::Run a(small_preset(scene::Kind::kCs, 2.0, 60));
  dem::Run b(small_preset(scene::Kind::kCs, 2.0, 61));
  EXPECT_THROW(b.restore(a.state()), DataError);
}

// Writes a scene file for the CLI tests: a cs cell long enough to be killed mid-run.
std::string write_scene(const test::TempDir& dir, const std::string& name, int seed, double run_time) {
  const std::string path = (dir / name).string();
  std::string out;
  const std::string args = "scene --preset cs --set lx=21 --set n_particles=60 --set kn=2e5 --set settle_time=1.0 "
                           "--set run_time=" + std::to_string(run_time) + " --set output_interval=0.05 --set seed=" +
                           std::to_string(seed) + " -o " + path;
  EXPECT_EQ(test::run_rodflow(args, &out), 0) << out;
  return path;
}

// Every frame dataset of two trajectories, value by value.
void expect_same_frames(const std::filesystem::path& a, const std::filesystem::path& b) {
  schema::TrajectoryReader ra(a), rb(b);
  ASSERT_EQ(ra.frames(), rb.frames());
  ASSERT_EQ(ra.header().observables, rb.header().observables);
  for (std::size_t i = 0; i < ra.frames(); ++i) {
    const schema::Frame fa = ra.read(i), fb = rb.read(i);
    ASSERT_EQ(fa.step, fb.step) << "frame " << i;
    ASSERT_EQ(fa.time, fb.time) << "frame " << i;
    EXPECT_EQ(fa.box_edges, fb.box_edges) << "frame " << i;
    EXPECT_EQ(fa.position, fb.position) << "frame " << i;
    EXPECT_EQ(fa.velocity, fb.velocity) << "frame " << i;
    EXPECT_EQ(fa.orientation, fb.orientation) << "frame " << i;
    EXPECT_EQ(fa.angular_velocity, fb.angular_velocity) << "frame " << i;
    EXPECT_EQ(fa.image, fb.image) << "frame " << i;
    ASSERT_EQ(fa.walls.size(), fb.walls.size());
    for (std::size_t w = 0; w < fa.walls.size(); ++w) {
      EXPECT_EQ(fa.walls[w].position, fb.walls[w].position) << "frame " << i << " wall " << w;
      EXPECT_EQ(fa.walls[w].velocity, fb.walls[w].velocity) << "frame " << i << " wall " << w;
      EXPECT_EQ(fa.walls[w].force, fb.walls[w].force) << "frame " << i << " wall " << w;
    }
    EXPECT_EQ(fa.observables, fb.observables) << "frame " << i;
  }
}

std::int64_t checkpoint_frames(const std::filesystem::path& p) {
  try {
    return read_checkpoint(p).frames_written;
  } catch (const Error&) {
    return -1;
  }
}

TEST(Checkpoint, SimulateKilledAndResumedIsBitIdentical) {
  test::TempDir dir;
  const std::string scene = write_scene(dir, "s.toml", 1, 2.5);
  std::string out;
  ASSERT_EQ(test::run_rodflow("simulate " + scene + " -o " + (dir / "ref.h5").string() + " --threads 1", &out), 0) << out;

  const std::string traj = (dir / "t.h5").string(), ck = (dir / "ck.h5").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string bin = test::rodflow_binary().string();
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(bin.c_str(), bin.c_str(), "simulate", scene.c_str(), "-o", traj.c_str(), "--threads", "1", "--checkpoint",
          ck.c_str(), "--checkpoint-interval", "0.25", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for the second checkpoint, then for about half a checkpoint interval (a few frames
  // past it), and kill.
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  std::int64_t first = -1, second = -1;
  Clock::time_point t_first;
  int status = 0;
  bool exited = false;
  while (Clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    const std::int64_t f = checkpoint_frames(ck);
    if (f > 0 && first < 0) {
      first = f;
      t_first = Clock::now();
    } else if (f > first && first > 0) {
      second = f;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(exited) << "simulate ended before it could be killed (status " << status << ")";
  ASSERT_GT(second, first);
  std::this_thread::sleep_for((Clock::now() - t_first) / 2);
  kill(pid, SIGKILL);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "simulate was not killed mid-run";

  // The killed run's trajectory in progress (OUTPUT.partial, renamed to OUTPUT only at the end)
  // keeps every frame it committed, identical to the reference's.
  const std::int64_t at = read_checkpoint(ck).frames_written;
  std::size_t killed_frames = 0;
  EXPECT_FALSE(std::filesystem::exists(traj)) << "the output appears only when the run is complete";
  {
    schema::TrajectoryReader killed(traj + ".partial"), ref(dir / "ref.h5");
    killed_frames = killed.frames();
    EXPECT_GE(killed_frames, static_cast<std::size_t>(at));
    EXPECT_LT(killed_frames, ref.frames());
    for (std::size_t i = 0; i < killed_frames; ++i) EXPECT_EQ(killed.read(i).position, ref.read(i).position) << i;
  }
  ASSERT_EQ(test::run_rodflow("simulate " + scene + " -o " + traj + " --threads 1 --checkpoint " + ck + " --resume", &out), 0)
      << out;
  EXPECT_NE(out.find("resuming from"), std::string::npos) << out;
  expect_same_frames(dir / "ref.h5", traj);
  EXPECT_EQ(test::run_rodflow("inspect " + traj, &out), 0) << out;
}

TEST(Checkpoint, ResumeRefusesAnotherSceneAndBadCheckpoints) {
  test::TempDir dir;
  const std::string a = write_scene(dir, "a.toml", 1, 0.2), b = write_scene(dir, "b.toml", 2, 0.2);
  const std::string traj = (dir / "t.h5").string(), ck = (dir / "ck.h5").string();
  std::string out;
  // No checkpoint yet: --resume starts from scratch with a notice.
  ASSERT_EQ(test::run_rodflow("simulate " + a + " -o " + traj + " --threads 1 --checkpoint " + ck +
                                  " --checkpoint-interval 0.5 --resume",
                              &out),
            0)
      << out;
  EXPECT_NE(out.find("starting from scratch"), std::string::npos) << out;
  ASSERT_GT(checkpoint_frames(ck), 0);
  const std::string before = sha256_file(traj);
  EXPECT_EQ(test::run_rodflow("simulate " + b + " -o " + traj + " --checkpoint " + ck + " --resume", &out), 1) << out;
  EXPECT_NE(out.find("another scene"), std::string::npos) << out;
  EXPECT_EQ(sha256_file(traj), before);  // refused before touching the trajectory
  EXPECT_EQ(test::run_rodflow("simulate " + a + " -o " + traj + " --resume", &out), 2) << out;  // needs --checkpoint

  // Unknown version.
  std::filesystem::copy_file(ck, dir / "v.h5");
  {
    const hid_t f = H5Fopen((dir / "v.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t attr = H5Aopen(f, "version", H5P_DEFAULT);
    const int v = kCheckpointVersion + 98;
    ASSERT_GE(H5Awrite(attr, H5T_NATIVE_INT, &v), 0);
    H5Aclose(attr);
    H5Fclose(f);
  }
  try {
    read_checkpoint(dir / "v.h5");
    ADD_FAILURE() << "unknown version accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("version " + std::to_string(kCheckpointVersion + 98)), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::run_rodflow("simulate " + a + " -o " + traj + " --checkpoint " + (dir / "v.h5").string() + " --resume", &out), 1)
      << out;
  EXPECT_NE(out.find("not supported"), std::string::npos) << out;

  // A value changed after writing: the state hash no longer matches.
  std::filesystem::copy_file(ck, dir / "d.h5");
  {
    const hid_t f = H5Fopen((dir / "d.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t set = H5Dopen2(f, "/system/x", H5P_DEFAULT);
    ASSERT_GE(set, 0);
    std::vector<double> x(3 * 60);
    ASSERT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data()), 0);
    x[4] = std::nextafter(x[4], 1e300);
    ASSERT_GE(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data()), 0);
    H5Dclose(set);
    H5Fclose(f);
  }
  EXPECT_THROW(read_checkpoint(dir / "d.h5"), DataError);
  // Truncated, and not HDF5 at all.
  std::filesystem::copy_file(ck, dir / "cut.h5");
  std::filesystem::resize_file(dir / "cut.h5", std::filesystem::file_size(ck) / 2);
  EXPECT_THROW(read_checkpoint(dir / "cut.h5"), DataError);
  std::ofstream(dir / "text.h5") << "not a checkpoint\n";
  EXPECT_THROW(read_checkpoint(dir / "text.h5"), DataError);
}

}  // namespace
}  // namespace rodflow::dem
