// rodflow bench dem: speed of minimal_dem on the downscaled CS scene of the shipped LIGGGHTS
// timing runs (../shared/datasets/liggghts/README.md, section Timing: 500 R = 2 clumps,
// Lx = 21, Ly = 10, kn = 5e6, dt = 2e-5, mu = 0.3; 350000 settling steps (t = 7), then a timed
// shear segment of 50000 steps in the dense sheared bed). Lx grows by 21 per 500 clumps, so a
// larger scene is the same bed, longer.
//
// For each clump count the bed is settled once, its state captured (Run::state), and the shear
// segment timed from that same state for every thread count asked for (results are
// bit-identical for any thread count, so every row times the same trajectory). The segment is
// timed in 10 blocks: s/step is the mean over the blocks with its standard error.
// --vs-liggghts writes the same scene with the project's deck writer (io/liggghts_deck.h, no
// dumps), runs `liggghts -in in.bench -log log.bench` (or `mpirun -np 2` for --ranks 2) in a
// temporary folder with the same settle and shear steps, and reads LIGGGHTS's own
// "Loop time of X on P procs for N steps" of the shear run. Engines run one after the other,
// never at the same time. The load average before and after is printed: the machine is shared.
// --repeat N runs N rounds (each: the LIGGGHTS run, then every minimal_dem row from the same
// settled state), alternating the engines so that both sample the same spells of a noisy host;
// each row keeps its best round (noise only ever slows a run down) and prints the spread.
#include <omp.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>

#include "commands.h"
#include "minimal_dem/preparation.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/io/liggghts_deck.h"

namespace rodflow::tools {
namespace {

namespace fs = std::filesystem;

constexpr int kBlocks = 10;  // timing blocks of the shear segment (standard error of s/step)

struct Row {
  std::string engine;  // "minimal_dem" or "liggghts"
  int clumps = 0;
  int workers = 0;  // threads (minimal_dem) or MPI ranks (liggghts)
  double grain_spheres = 0;
  std::int64_t settle_steps = 0, shear_steps = 0;
  double s_per_step = 0, s_per_step_err = 0;  // err: standard error over the blocks (0: one block)
  double wall_seconds = 0;                     // what the row cost, settling included
  double parallel_fraction = -1;               // minimal_dem: share of steps run by the whole team
  double cpu_s_per_step = 0;                   // CPU seconds per step (all threads; liggghts: see cpu_share)
  double cpu_share = 0;                        // CPU seconds over wall seconds (below the workers: a loaded machine)
  std::int64_t builds = 0;
  std::vector<double> round_s_per_step;        // every round's s/step (--repeat); the row is the best
  double rate() const { return grain_spheres / s_per_step; }
  double cost() const { return s_per_step / grain_spheres; }  // s per grain-sphere step
};

scene::Scene bench_scene(int clumps, double settle, std::int64_t shear_steps) {
  scene::Scene s = scene::preset(scene::Kind::kCs);
  s.lx = 21.0 * std::max(1, (clumps + 250) / 500);  // 500 clumps per Lx = 21 (whole bump periods)
  s.n_particles = clumps;
  s.kn = 5e6;
  s.mu_p = s.mu_w = 0.3;
  s.dt = 2e-5;
  s.settle_time = settle;
  s.run_time = static_cast<double>(shear_steps) * s.dt;
  return scene::resolve(s);
}

std::string load_average() {
  double l[3] = {0, 0, 0};
  if (getloadavg(l, 3) != 3) return "unknown";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", l[0], l[1], l[2]);
  return buf;
}

// "500,1000" -> {500, 1000}; a UsageError names the option otherwise.
std::vector<int> int_list(const std::string& text, const std::string& option) {
  std::vector<int> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) throw UsageError("bench dem: " + option + " wants integers separated by commas (got '" + text + "')");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError("bench dem: " + option + " is empty");
  return out;
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

// minimal_dem for one clump count: settled once, then the shear segment timed from that state.
struct SettledBed {
  scene::Scene scene;
  std::unique_ptr<dem::Run> run;
  dem::Run::State settled;
  std::int64_t settle_steps = 0;
  double settle_seconds = 0;
};

SettledBed settle_bed(int clumps, double settle, std::int64_t shear_steps) {
  SettledBed bed;
  bed.scene = bench_scene(clumps, settle, shear_steps);
  Stopwatch settle_clock;
  bed.run = std::make_unique<dem::Run>(bed.scene);
  bed.settle_steps = std::llround(bed.scene.settle_time / bed.scene.dt);
  bed.run->advance(bed.settle_steps);
  bed.settled = bed.run->state();
  bed.settle_seconds = settle_clock.seconds();
  return bed;
}

Row time_minimal_dem(SettledBed& bed, int clumps, std::int64_t shear_steps, int threads) {
  dem::Run& run = *bed.run;
  omp_set_num_threads(threads);
  run.restore(bed.settled);
  const std::int64_t builds0 = static_cast<std::int64_t>(run.system().neighbor_builds());
  const std::int64_t par0 = run.system().parallel_steps();
  Stopwatch clock;
  const double cpu0 = process_cpu_seconds();
  std::vector<double> per_step;
  std::int64_t done = 0;
  for (int k = 0; k < kBlocks; ++k) {
    const std::int64_t n = shear_steps * (k + 1) / kBlocks - done;
    if (n <= 0) continue;
    Stopwatch block;
    run.advance(n);
    per_step.push_back(block.seconds() / static_cast<double>(n));
    done += n;
  }
  Row r;
  r.engine = "minimal_dem";
  r.clumps = clumps;
  r.workers = threads;
  r.grain_spheres = static_cast<double>(run.system().grain_spheres());
  r.settle_steps = bed.settle_steps;
  r.shear_steps = shear_steps;
  const double seconds = clock.seconds(), cpu = process_cpu_seconds() - cpu0;
  r.s_per_step = seconds / static_cast<double>(shear_steps);
  r.cpu_s_per_step = cpu / static_cast<double>(shear_steps);
  r.cpu_share = cpu / seconds;
  if (per_step.size() > 1) {
    double m = 0, v = 0;
    for (double x : per_step) m += x;
    m /= static_cast<double>(per_step.size());
    for (double x : per_step) v += (x - m) * (x - m);
    r.s_per_step_err = std::sqrt(v / static_cast<double>(per_step.size() - 1) / static_cast<double>(per_step.size()));
  }
  r.wall_seconds = seconds;
  r.parallel_fraction = static_cast<double>(run.system().parallel_steps() - par0) / static_cast<double>(shear_steps);
  r.builds = static_cast<std::int64_t>(run.system().neighbor_builds()) - builds0;
  return r;
}

// Keeps the best round of each row (same engine, size and workers) and every round's s/step.
void add_round(std::vector<Row>& rows, Row r) {
  for (Row& x : rows)
    if (x.engine == r.engine && x.clumps == r.clumps && x.workers == r.workers) {
      std::vector<double> rounds = x.round_s_per_step;
      rounds.push_back(r.s_per_step);
      const double wall = x.wall_seconds + r.wall_seconds;
      if (r.s_per_step < x.s_per_step) x = r;
      x.round_s_per_step = rounds;
      x.wall_seconds = wall;
      return;
    }
  r.round_s_per_step = {r.s_per_step};
  rows.push_back(r);
}

// A LIGGGHTS row: the same scene through the deck writer, run in a temporary folder.
Row run_liggghts(int clumps, double settle, std::int64_t shear_steps, int ranks, bool keep) {
  if (!on_path("liggghts"))
    throw DataError("bench dem --vs-liggghts: 'liggghts' not found on PATH (install the Debian package liggghts)");
  if (ranks > 1 && !on_path("mpirun"))
    throw DataError("bench dem --vs-liggghts --ranks " + std::to_string(ranks) + ": 'mpirun' not found on PATH (Debian package openmpi-bin)");
  const scene::Scene s = bench_scene(clumps, settle, shear_steps);
  io::DeckOptions options;
  options.name = "bench";
  options.ranks = ranks;
  options.dumps = false;
  const io::Deck deck = io::make_liggghts_deck(s, options);
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("rodflow-bench-dem-" + std::to_string(getpid()) + "-" + std::to_string(rd()));
  io::write_deck(deck, dir);
  const std::string launcher =
      ranks > 1 ? "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " liggghts" : "liggghts";
  const std::string command = "cd '" + dir.string() + "' && " + launcher + " -in " + deck.main_input +
                              " -log log.bench > screen.bench.txt 2>&1";
  Stopwatch clock;
  const double cpu0 = children_cpu_seconds();
  const int rc = std::system(command.c_str());
  const double seconds = clock.seconds(), cpu = children_cpu_seconds() - cpu0;
  std::ifstream log(dir / "log.bench");
  std::string line, last;
  const std::regex loop(R"(Loop time of ([0-9.eE+-]+) on ([0-9]+) procs for ([0-9]+) steps)");
  std::smatch m;
  double loop_seconds = -1;
  std::int64_t loop_steps = -1;
  int procs = 0;
  while (std::getline(log, line))
    if (std::regex_search(line, m, loop)) {
      loop_seconds = std::stod(m[1].str());
      procs = std::stoi(m[2].str());
      loop_steps = std::stoll(m[3].str());
    }
  if (rc != 0 || loop_seconds < 0 || loop_steps != shear_steps) {
    const std::string where = (dir / "log.bench").string();
    if (!keep) fs::remove_all(dir);
    throw DataError("bench dem: LIGGGHTS run failed (exit status " + std::to_string(rc) + "; " +
                    (loop_seconds < 0 ? "no 'Loop time' line" : "last run had " + std::to_string(loop_steps) + " steps, expected " + std::to_string(shear_steps)) +
                    ") in " + where + (keep ? "" : " (removed; rerun with --keep to inspect)"));
  }
  if (!keep) fs::remove_all(dir);
  else std::cerr << "bench dem: LIGGGHTS run kept in " << dir.string() << "\n";
  Row r;
  r.engine = "liggghts";
  r.clumps = clumps;
  r.workers = procs;
  r.grain_spheres = static_cast<double>(clumps) * geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump).spheres;
  r.settle_steps = std::llround(s.settle_time / s.dt);
  r.shear_steps = loop_steps;
  r.s_per_step = loop_seconds / static_cast<double>(loop_steps);
  r.wall_seconds = seconds;
  // CPU share of the whole run (settling included), applied to the shear loop: an estimate.
  r.cpu_share = seconds > 0 ? cpu / seconds : 0;
  r.cpu_s_per_step = r.s_per_step * r.cpu_share;
  return r;
}

}  // namespace

void register_bench_dem(CLI::App& bench) {
  struct Options {
    std::string clumps = "500";
    double settle = 7.0;
    std::int64_t shear_steps = 50000;
    std::string threads = "0";
    bool vs_liggghts = false;
    std::string ranks = "1";
    bool keep = false;
    bool json = false;
    int repeat = 1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand("dem", "minimal_dem speed on the downscaled CS scene (grain-sphere-steps/s), optionally against LIGGGHTS");
  cmd->add_option("--clumps", opt->clumps, "R = 2 clump counts, e.g. 500,1000,2000 (Lx = 21 per 500 clumps)");
  cmd->add_option("--settle", opt->settle, "settling time before the timed shear segment (LIGGGHTS timing: 7)");
  cmd->add_option("--shear-steps", opt->shear_steps, "timed shear steps (LIGGGHTS timing: 50000)");
  cmd->add_option("--threads", opt->threads, "OpenMP thread counts, e.g. 1,2 (0 = all cores)");
  cmd->add_flag("--vs-liggghts", opt->vs_liggghts, "also run the same scene with LIGGGHTS (deck writer) and print the ratio");
  cmd->add_option("--ranks", opt->ranks, "LIGGGHTS MPI ranks, 1 or 2 (e.g. 1,2)");
  cmd->add_option("--repeat", opt->repeat, "rounds of every row, the engines alternating; each row keeps its best round");
  cmd->add_flag("--keep", opt->keep, "keep the LIGGGHTS run folder");
  cmd->add_flag("--json", opt->json, "print JSON");
  cmd->callback([opt] {
    const Options& o = *opt;
    const std::vector<int> clumps = int_list(o.clumps, "--clumps"), ranks = int_list(o.ranks, "--ranks");
    for (int c : clumps)
      if (c < 1) throw UsageError("bench dem: --clumps must be >= 1");
    for (int r : ranks)
      if (r < 1 || r > 2) throw UsageError("bench dem: --ranks must be 1 or 2");
    if (!(o.settle > 0) || o.shear_steps < kBlocks) throw UsageError("bench dem: --settle must be > 0 and --shear-steps >= 10");
    if (o.repeat < 1) throw UsageError("bench dem: --repeat must be >= 1");
    std::vector<int> threads;
    for (int t : int_list(o.threads, "--threads")) {
      if (t < 0) throw UsageError("bench dem: --threads must be >= 0");
      threads.push_back(t > 0 ? t : omp_get_num_procs());
    }
    if (o.vs_liggghts && !on_path("liggghts"))
      throw DataError("bench dem --vs-liggghts: 'liggghts' not found on PATH (install the Debian package liggghts)");
    Stopwatch total;
    const std::string load_before = load_average();
    std::vector<Row> rows;
    for (int c : clumps) {
      SettledBed bed = settle_bed(c, o.settle, o.shear_steps);
      for (int round = 0; round < o.repeat; ++round) {
        if (o.vs_liggghts)
          for (int r : ranks) add_round(rows, run_liggghts(c, o.settle, o.shear_steps, r, o.keep));
        for (int t : threads) {
          Row r = time_minimal_dem(bed, c, o.shear_steps, t);
          // The settling is shared by the rows of this size: each carries its share once.
          if (round == 0) r.wall_seconds += bed.settle_seconds / static_cast<double>(threads.size());
          add_round(rows, r);
        }
      }
    }
    const std::string load_after = load_average();
    // Ratios: against the best LIGGGHTS row of the same clump count; cost against the first
    // clump count's row with the same engine and worker count.
    auto liggghts_rate = [&](int clumps) {
      double best = 0;
      for (const Row& r : rows)
        if (r.engine == "liggghts" && r.clumps == clumps) best = std::max(best, r.rate());
      return best;
    };
    auto base_cost = [&](const Row& x) {
      for (const Row& r : rows)
        if (r.engine == x.engine && r.workers == x.workers) return r.cost();
      return x.cost();
    };
    if (o.json) {
      nlohmann::ordered_json j;
      j["scene"] = "cs, R = 2, Lx = 21 per 500 clumps, Ly = 10, kn = 5e6, dt = 2e-5, mu = 0.3";
      j["settle_time"] = o.settle;
      j["shear_steps"] = o.shear_steps;
      j["rounds"] = o.repeat;
      j["load_average_before"] = load_before;
      j["load_average_after"] = load_after;
      j["cores"] = omp_get_num_procs();
      j["rows"] = nlohmann::json::array();
      for (const Row& r : rows) {
        nlohmann::ordered_json x;
        x["engine"] = r.engine;
        x["clumps"] = r.clumps;
        x[r.engine == "liggghts" ? "ranks" : "threads"] = r.workers;
        x["grain_spheres"] = r.grain_spheres;
        x["settle_steps"] = r.settle_steps;
        x["shear_steps"] = r.shear_steps;
        x["seconds_per_step"] = r.s_per_step;
        x["seconds_per_step_err"] = r.s_per_step_err;
        x["seconds_per_step_rounds"] = r.round_s_per_step;
        x["grain_sphere_steps_per_second"] = r.rate();
        x["seconds_per_grain_sphere_step"] = r.cost();
        x["cpu_seconds_per_step"] = r.cpu_s_per_step;
        x["cpu_share"] = r.cpu_share;
        x["cost_vs_first_clump_count"] = r.cost() / base_cost(r);
        const double lr = liggghts_rate(r.clumps);
        if (lr > 0) x["ratio_vs_liggghts"] = r.rate() / lr;
        if (r.parallel_fraction >= 0) x["parallel_step_fraction"] = r.parallel_fraction;
        if (r.engine == "minimal_dem") x["neighbor_builds"] = r.builds;
        x["wall_seconds"] = r.wall_seconds;
        j["rows"].push_back(x);
      }
      j["wall_seconds"] = total.seconds();
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("bench dem: CS scene, R = 2, settle %g (%lld steps), shear %lld steps, %d round%s; load average %s before, %s after\n",
                o.settle, static_cast<long long>(std::llround(o.settle / 2e-5)), static_cast<long long>(o.shear_steps), o.repeat,
                o.repeat > 1 ? "s (each row: its best)" : "", load_before.c_str(), load_after.c_str());
    std::printf("%-11s %6s %7s %8s %21s %14s %17s %11s %8s %12s %9s %9s\n", "engine", "clumps", "workers", "spheres", "s/step",
                "sphere-steps/s", "s/sphere-step", "vs first N", "ratio", "cpu s/step", "cpu/wall", "wall s");
    for (const Row& r : rows) {
      char err[32] = "";
      if (r.s_per_step_err > 0) std::snprintf(err, sizeof err, " +- %.1e", r.s_per_step_err);
      const double lr = liggghts_rate(r.clumps);
      char ratio[32] = "-";
      if (lr > 0) std::snprintf(ratio, sizeof ratio, "%.2f", r.rate() / lr);
      char workers[32];
      std::snprintf(workers, sizeof workers, "%d%s", r.workers, r.engine == "liggghts" ? "r" : "t");
      std::printf("%-11s %6d %7s %8.0f %12.3e%-9s %14.3e %17.3e %11.2f %8s %12.3e %9.2f %9.1f\n", r.engine.c_str(), r.clumps,
                  workers, r.grain_spheres, r.s_per_step, err, r.rate(), r.cost(), r.cost() / base_cost(r), ratio,
                  r.cpu_s_per_step, r.cpu_share, r.wall_seconds);
      if (r.round_s_per_step.size() > 1) {
        std::printf("            (best of %zu rounds; s/step of the rounds:", r.round_s_per_step.size());
        for (double x : r.round_s_per_step) std::printf(" %.3e", x);
        std::printf(")\n");
      }
      if (r.parallel_fraction >= 0 && r.workers > 1 && r.parallel_fraction < 0.999)
        std::printf("            (%d threads used on %.0f%% of the steps: one thread timed faster on the others)\n", r.workers,
                    100 * r.parallel_fraction);
    }
    std::printf("total %.1f s; ratio = grain-sphere-steps/s over the best LIGGGHTS row of the same size; "
                "vs first N = cost per grain-sphere step over the first clump count's; cpu/wall below the "
                "workers = a loaded machine (liggghts: share over its whole run)\n",
                total.seconds());
  });
}

}  // namespace rodflow::tools
