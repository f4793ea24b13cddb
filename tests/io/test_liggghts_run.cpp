// Running LIGGGHTS on a deck (rodflow/io/liggghts_run.h): the command line under each launcher,
// the "Loop time" and thermo lines of a log, one log for both output streams, and, with liggghts
// installed, a tiny real deck on one rank (about a second): its steps, ranks and dumps as the deck
// says, its last thermo step, the earlier outputs removed before a rerun, and the refusals (a
// LIGGGHTS error, a log that does not report the deck's steps). The 2-rank run under mpirun is
// test_liggghts_deck.cpp's round trip; srun's, test_slurm_executor.cpp's.
#include "rodflow/io/liggghts_run.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rodflow/common/error.h"
#include "rodflow/io/liggghts_import.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LiggghtsRun, CommandLineUnderEachLauncher) {
  LaunchOptions l;
  EXPECT_EQ(liggghts_argv(l, "in.cs", "log.cs"), (std::vector<std::string>{"liggghts", "-in", "in.cs", "-log", "log.cs"}));
  l.ranks = 2;
  l.launcher = Launcher::kMpirun;
  EXPECT_EQ(process::command_line(liggghts_argv(l, "in.cs", "log.cs")),
            "mpirun --allow-run-as-root -np 2 liggghts -in in.cs -log log.cs");
  l.oversubscribe = true;  // the benchmarks'
  EXPECT_EQ(process::command_line(liggghts_argv(l, "in.cs", "log.cs")),
            "mpirun --allow-run-as-root --oversubscribe -np 2 liggghts -in in.cs -log log.cs");
  l.launcher = Launcher::kSrun;
  l.launcher_args = {"--mpi=pmix"};
  EXPECT_EQ(process::command_line(liggghts_argv(l, "in.cs", "log.cs")), "srun --mpi=pmix -n 2 liggghts -in in.cs -log log.cs");
  EXPECT_EQ(default_launcher(1), Launcher::kNone);
  EXPECT_EQ(default_launcher(4), Launcher::kMpirun);
  for (Launcher x : {Launcher::kNone, Launcher::kMpirun, Launcher::kSrun}) EXPECT_EQ(launcher_from_string(to_string(x)), x);
  EXPECT_THROW(launcher_from_string("mpiexec"), UsageError);
  std::string why;
  l.launcher = Launcher::kNone;
  EXPECT_FALSE(l.IsValid(&why));
  EXPECT_NE(why.find("2 ranks need mpirun or srun"), std::string::npos) << why;
  l.ranks = 0;
  EXPECT_FALSE(l.IsValid(&why));
}

TEST(LiggghtsRun, LoopTimesAndLastThermoStepOfALog) {
  const test::TempDir dir;
  std::ofstream(dir / "log") << "Setting up run ...\nStep Time Atoms KinEng\n       0    0     180   0 \n"
                                "    2000  0.4   180  1.5e-3\nLoop time of 12.5 on 1 procs for 350000 steps with 500 atoms\n"
                                "junk\n  2500 0.5 180 nan\nMemory usage per processor = 5.1 Mbytes\n"
                                "Loop time of 1.75 on 2 procs for 50000 steps with 500 atoms\n";
  const std::vector<LoopTime> loops = loop_times(dir / "log");
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[0].seconds, 12.5);
  EXPECT_EQ(loops[1].procs, 2);
  EXPECT_EQ(loops[1].steps, 50000);
  EXPECT_TRUE(loop_times(dir / "missing").empty());
  EXPECT_EQ(last_thermo_step(dir / "log"), 2500);  // "Memory usage ... 5.1 Mbytes" is no thermo line
  EXPECT_EQ(last_thermo_step(dir / "missing"), std::nullopt);
}

TEST(LiggghtsRun, OneLogForBothStreams) {
  const test::TempDir dir;
  std::ofstream(dir / "log") << "stale\n";
  const process::ChildResult r =
      process::run({"/bin/sh", "-c", "echo out; echo err >&2; echo out2"}, combined_log(dir / "log", dir.path()));
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(read(dir / "log"), "out\nerr\nout2\n");
}

TEST(LiggghtsRun, MissingProgramIsADataError) {
  LaunchOptions l;
  l.program = "/nonexistent/liggghts";
  EXPECT_THROW(require_liggghts(l, "test"), DataError);
}

// 6 clumps of R = 2 in a 6 x 5 cell, soft (kn = 5e5, dt = 2e-4), 0.2 time units of deposition and
// 0.04 of shear, a dump every 0.02: a LIGGGHTS run of 1200 steps.
scene::Scene tiny_scene() {
  scene::Scene s = scene::preset(scene::Kind::kCs);
  s.n_particles = 6;
  s.lx = 6.0;
  s.ly = 5.0;
  s.kn = 5e5;
  s.dt = 2e-4;
  s.settle_time = 0.2;
  s.run_time = 0.04;
  s.output_interval = 0.02;
  return s;
}

TEST(LiggghtsRun, TinyDeckOnOneRankRunsAsTheDeckSaysAndRerunsFromTheStart) {
  if (!process::on_path("liggghts")) GTEST_SKIP() << "liggghts not installed: the LIGGGHTS runs are not checked";
  const test::TempDir dir;
  DeckOptions o;
  o.name = "t";
  o.ranks = 1;
  const Deck deck = make_liggghts_deck(tiny_scene(), o);
  EXPECT_EQ(deck.driven_start, 1000);
  EXPECT_EQ(deck.steps, 1200);
  EXPECT_EQ(deck.dump_every, 100);
  EXPECT_EQ(deck.dump_frames(), 3);  // steps 1000, 1100, 1200
  write_deck(deck, dir.path());
  std::ofstream(dir / "dump.t.999999.txt") << "a stale dump of an earlier run\n";
  const DeckRun r = run_deck(deck, dir.path(), LaunchOptions{}, "test");
  EXPECT_EQ(r.steps, deck.steps);
  EXPECT_EQ(r.procs, 1);
  EXPECT_GT(r.wall_seconds, 0);
  EXPECT_EQ(r.core_seconds, r.wall_seconds);  // one rank
  EXPECT_EQ(r.grain_spheres_inserted, deck.grain_spheres);
  EXPECT_EQ(r.dumps, (std::vector<fs::path>{dir / "dump.t.1000.txt", dir / "dump.t.1100.txt", dir / "dump.t.1200.txt"}))
      << "the stale dump is gone; LIGGGHTS wrote one per output interval of the driven stage";
  EXPECT_EQ(last_thermo_step(r.log), deck.steps);
  EXPECT_EQ(r.screen, dir / "screen.t.txt");

  // A deck whose steps disagree with what LIGGGHTS ran is refused, naming the log.
  Deck other = deck;
  other.steps += 1;
  try {
    run_deck(other, dir.path(), LaunchOptions{}, "test");
    ADD_FAILURE() << "the steps differ";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("reports 1200 steps, the deck runs 1201"), std::string::npos) << e.what();
  }
  // A LIGGGHTS error at the deck's first line: its exit status and the screen file's last line
  // (LIGGGHTS's ERROR line, whose text LIGGGHTS 3.8 garbles about one run in ten: compared with
  // the file, not with what LIGGGHTS should have printed); the earlier run's dumps were removed
  // before it started.
  const std::string text = read(dir / "in.t");
  std::ofstream(dir / "in.t") << "no_such_command 1 2 3\n" << text;
  try {
    run_deck(deck, dir.path(), LaunchOptions{}, "test");
    ADD_FAILURE() << "LIGGGHTS fails";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test: `liggghts -in in.t -log log.t` in " + dir.path().string() + " failed (exit"), std::string::npos)
        << what;
    const std::string screen = read(dir / "screen.t.txt");
    const std::string last = screen.substr(screen.rfind('\n', screen.size() - 2) + 1);
    EXPECT_NE(what.find("its output: " + (dir / "screen.t.txt").string() + "; last line: " +
                        last.substr(0, last.find_last_not_of('\n') + 1)),
              std::string::npos)
        << what;
  }
  EXPECT_TRUE(match_files(dir / deck.dump_pattern).empty());
}

}  // namespace
}  // namespace rodflow::io
