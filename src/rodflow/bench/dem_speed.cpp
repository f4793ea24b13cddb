// The speed of minimal_dem, and of LIGGGHTS on the same scene (see dem_speed.h).
#include "rodflow/bench/dem_speed.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "minimal_dem/preparation.h"
#include "minimal_dem/tiling.h"
#include "rodflow/io/liggghts_run.h"
#include "rodflow/bench/host.h"
#include "rodflow/bench/work_directory.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/io/liggghts_deck.h"

namespace rodflow::bench {

namespace {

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
  bed.scene = speed_scene(clumps, settle, shear_steps);
  Stopwatch settle_clock;
  bed.run = std::make_unique<dem::Run>(bed.scene);
  bed.settle_steps = std::llround(bed.scene.settle_time / bed.scene.dt);
  bed.run->advance(bed.settle_steps);
  bed.settled = bed.run->state();
  bed.settle_seconds = settle_clock.seconds();
  return bed;
}

// Mean and standard error of the mean (0 for fewer than two values).
double standard_error(const std::vector<double>& x) {
  if (x.size() < 2) return 0;
  double m = 0, v = 0;
  for (double y : x) m += y;
  m /= static_cast<double>(x.size());
  for (double y : x) v += (y - m) * (y - m);
  return std::sqrt(v / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
}

// The settled bed of `small` repeated along x to `clumps`, run kTiledWarmUp steps.
constexpr std::int64_t kTiledWarmUp = 200;
SettledBed tiled_bed(SettledBed& small, int first, int clumps, std::int64_t shear_steps) {
  small.run->restore(small.settled);  // the rows have run it on
  SettledBed bed;
  bed.scene = speed_scene(clumps, small.scene.settle_time, kTiledWarmUp + shear_steps);
  Stopwatch clock;
  bed.run = std::make_unique<dem::Run>(bed.scene);
  dem::tile_along_x(*small.run, *bed.run, clumps / first);
  bed.run->advance(kTiledWarmUp);
  bed.settled = bed.run->state();
  bed.settle_steps = small.settle_steps;
  bed.settle_seconds = clock.seconds();
  return bed;
}

SpeedRow time_minimal_dem(SettledBed& bed, int clumps, std::int64_t shear_steps, int threads) {
  dem::Run& run = *bed.run;
  omp_set_num_threads(threads);
  run.restore(bed.settled);
  const std::int64_t builds0 = static_cast<std::int64_t>(run.system().neighbor_builds());
  const std::int64_t par0 = run.system().parallel_steps();
  Stopwatch clock;
  const double cpu0 = process_cpu_seconds();
  std::vector<double> per_step;
  std::int64_t done = 0;
  for (int k = 0; k < kTimingBlocks; ++k) {
    const std::int64_t n = shear_steps * (k + 1) / kTimingBlocks - done;
    if (n <= 0) continue;
    Stopwatch block;
    run.advance(n);
    per_step.push_back(block.seconds() / static_cast<double>(n));
    done += n;
  }
  SpeedRow r;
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
  r.s_per_step_err = standard_error(per_step);
  r.wall_seconds = seconds;
  r.parallel_fraction = static_cast<double>(run.system().parallel_steps() - par0) / static_cast<double>(shear_steps);
  r.builds = static_cast<std::int64_t>(run.system().neighbor_builds()) - builds0;
  r.peak_memory = peak_memory_bytes();
  return r;
}

// A LIGGGHTS row: the same scene through the deck writer, run in a temporary folder.
io::LaunchOptions liggghts_launch(int ranks) {
  io::LaunchOptions l;
  l.ranks = ranks;
  l.launcher = io::default_launcher(ranks);
  l.oversubscribe = true;  // a benchmark may be asked for more ranks than free cores
  return l;
}

SpeedRow time_liggghts(int clumps, double settle, std::int64_t shear_steps, int ranks, bool keep) {
  const std::string what = "bench dem --vs-liggghts";
  const scene::Scene s = speed_scene(clumps, settle, shear_steps);
  io::DeckOptions options;
  options.name = "bench";
  options.ranks = ranks;
  options.dumps = false;
  const io::Deck deck = io::make_liggghts_deck(s, options);
  const WorkDirectory dir({}, "rodflow-bench-dem", keep);
  io::write_deck(deck, dir.path());
  const double cpu0 = children_cpu_seconds();
  io::DeckRun run;
  try {
    run = io::run_deck(deck, dir.path(), liggghts_launch(ranks), what);
  } catch (const DataError& e) {
    throw DataError(std::string(e.what()) + (keep ? "" : " (removed; rerun with --keep to inspect)"));
  }
  const double cpu = children_cpu_seconds() - cpu0;
  const io::LoopTime& shear = run.loops.back();  // the driven stage: the last `run`
  if (shear.steps != shear_steps)
    throw DataError(what + ": the LIGGGHTS shear run had " + std::to_string(shear.steps) + " steps, expected " +
                    std::to_string(shear_steps) + " (" + run.log.string() + ")");
  if (keep) std::cerr << "bench dem: LIGGGHTS run kept in " << dir.path().string() << "\n";
  SpeedRow r;
  r.engine = "liggghts";
  r.clumps = clumps;
  r.workers = shear.procs;
  r.grain_spheres = static_cast<double>(deck.grain_spheres);
  r.settle_steps = std::llround(s.settle_time / s.dt);
  r.shear_steps = shear.steps;
  r.s_per_step = shear.seconds / static_cast<double>(shear.steps);
  r.wall_seconds = run.wall_seconds;
  // CPU share of the whole run (settling included), applied to the shear loop: an estimate.
  r.cpu_share = run.wall_seconds > 0 ? cpu / run.wall_seconds : 0;
  r.cpu_s_per_step = r.s_per_step * r.cpu_share;
  r.peak_memory = ranks == 1 ? children_peak_memory_bytes() : 0;  // one process holds the whole bed
  return r;
}

}  // namespace

bool DemSpeedOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (clumps.empty() || threads.empty() || ranks.empty()) return fail("clumps, threads and ranks must not be empty");
  for (int c : clumps)
    if (c < 1) return fail("clumps must be >= 1");
  for (int r : ranks)
    if (r < 1 || r > 2) return fail("ranks must be 1 or 2");
  for (int t : threads)
    if (t < 0) return fail("threads must be >= 0");
  if (!(settle > 0)) return fail("settle must be > 0");
  if (shear_steps < kTimingBlocks) return fail("shear_steps must be >= " + std::to_string(kTimingBlocks));
  if (repeat < 1) return fail("repeat must be >= 1");
  for (int c : scaling)
    if (c < clumps.front() || c % clumps.front() != 0 || clumps.front() % 500 != 0)
      return fail("scaling clump counts must be multiples of the first clump count, itself a multiple of 500 (Lx = 21 "
                  "per 500 clumps: whole copies of its bed)");
  if (dump_to_answer.dump.empty() && !dump_to_answer.baseline.empty())
    return fail("dump_to_answer: a baseline needs the dump it parses");
  return true;
}

double DemSpeedResult::liggghts_rate(int clumps) const {
  double best = 0;
  for (const SpeedRow& r : rows)
    if (r.engine == "liggghts" && r.clumps == clumps) best = std::max(best, r.rate());
  return best;
}

double DemSpeedResult::base_cost(const SpeedRow& x) const {
  for (const SpeedRow& r : rows)
    if (r.engine == x.engine && r.workers == x.workers) return r.cost();
  return x.cost();
}

const SpeedRow* DemSpeedResult::liggghts_one_rank(int clumps) const {
  for (const SpeedRow& r : rows)
    if (r.engine == "liggghts" && r.clumps == clumps && r.workers == 1) return &r;
  return nullptr;
}

std::int64_t scaling_steps(std::int64_t shear_steps, int first, int clumps) {
  return std::max<std::int64_t>(500, shear_steps * first / clumps);
}

scene::Scene speed_scene(int clumps, double settle, std::int64_t shear_steps) {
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

void add_round(std::vector<SpeedRow>& rows, SpeedRow r) {
  for (SpeedRow& x : rows)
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

std::vector<int> parse_int_list(const std::string& text, const std::string& option) {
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
    if (used == 0 || used != item.size())
      throw UsageError(option + " wants integers separated by commas (got '" + text + "')");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError(option + " is empty");
  return out;
}

DemSpeedResult run_dem_speed(const DemSpeedOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw UsageError("bench dem: " + why);
  std::vector<int> threads;
  for (int t : o.threads) threads.push_back(t > 0 ? t : omp_get_num_procs());
  if (o.vs_liggghts)
    for (int r : o.ranks) io::require_liggghts(liggghts_launch(r), "bench dem --vs-liggghts");
  DemSpeedResult result;
  result.options = o;
  result.cores = omp_get_num_procs();
  Stopwatch total;
  result.load_before = load_average();
  // Rounds of minimal_dem rows on a bed (the bed's construction shared by its rows).
  auto time_rounds = [&](SettledBed& bed, int c, std::int64_t steps, std::vector<SpeedRow>& rows, bool with_liggghts) {
    for (int round = 0; round < o.repeat; ++round) {
      if (with_liggghts)
        for (int r : o.ranks) add_round(rows, time_liggghts(c, o.settle, o.shear_steps, r, o.keep));
      for (int t : threads) {
        SpeedRow r = time_minimal_dem(bed, c, steps, t);
        if (round == 0) r.wall_seconds += bed.settle_seconds / static_cast<double>(threads.size());
        add_round(rows, r);
      }
    }
  };
  const int first = o.clumps.front();
  std::optional<SettledBed> first_bed;
  for (int c : o.clumps) {
    reset_peak_memory();  // the peak of this bed, not of an earlier one
    SettledBed bed = settle_bed(c, o.settle, o.shear_steps);
    time_rounds(bed, c, o.shear_steps, result.rows, o.vs_liggghts);
    if (c == first) first_bed = std::move(bed);
  }
  for (int c : o.scaling) {
    if (c == first) {
      for (const SpeedRow& r : result.rows)
        if (r.engine == "minimal_dem" && r.clumps == first) result.scaling.push_back(r);
      continue;
    }
    reset_peak_memory();
    SettledBed bed = tiled_bed(*first_bed, first, c, scaling_steps(o.shear_steps, first, c));
    const std::size_t before = result.scaling.size();
    time_rounds(bed, c, scaling_steps(o.shear_steps, first, c), result.scaling, false);
    for (std::size_t k = before; k < result.scaling.size(); ++k) result.scaling[k].tiled = true;
  }
  if (!o.dump_to_answer.dump.empty()) {
    AnalyzeSpeedOptions a = o.dump_to_answer;
    a.trajectory.clear();
    a.repeat = o.repeat;
    result.dump_to_answer = run_analyze_speed(a);
  }
  result.load_after = load_average();
  result.wall_seconds = total.seconds();
  if (!o.cache.empty()) {
    write_dem_speed(o.cache, cached_speed(result));
    result.cached_to = o.cache;
  }
  return result;
}

DemSpeed cached_speed(const DemSpeedResult& result) {
  DemSpeed best;
  best.host = host_name();
  best.date = utc_timestamp();
  best.threads = 0;
  for (const SpeedRow& r : result.rows) {
    if (r.engine == "liggghts") {
      if (r.workers > best.liggghts_ranks || (r.workers == best.liggghts_ranks && r.rate() > best.liggghts_rate)) {
        best.liggghts_ranks = r.workers;
        best.liggghts_rate = r.rate();
      }
      continue;
    }
    if (r.engine != "minimal_dem") continue;
    // A row whose engine ran most steps on one thread (its timed team choice) is a one-thread
    // rate: the dry run divides a rate by its threads to get the rate per core.
    const int used = r.workers > 1 && r.parallel_fraction >= 0 && r.parallel_fraction < 0.5 ? 1 : r.workers;
    if (used > best.threads || (used == best.threads && r.rate() > best.rate)) {
      best.threads = used;
      best.rate = r.rate();
      best.clumps = r.clumps;
    }
  }
  return best;
}

}  // namespace rodflow::bench
