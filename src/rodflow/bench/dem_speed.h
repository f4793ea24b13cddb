// `rodflow bench dem`: the speed of minimal_dem on the downscaled CS scene of the shipped
// LIGGGHTS timing runs (500 R = 2 clumps, Lx = 21, Ly = 10, kn = 5e6, dt = 2e-5, mu = 0.3;
// 350000 settling steps (t = 7), then a timed shear segment of 50000 steps in the dense sheared
// bed). Lx grows by 21 per 500 clumps, so a larger scene is the same bed, longer.
//
// For each clump count the bed is settled once, its state captured (Run::state), and the shear
// segment timed from that same state for every thread count (results are bit-identical for any
// thread count, so every row times the same trajectory), in 10 blocks: s/step is the mean over the
// blocks with its standard error. With vs_liggghts the same scene goes through the project's deck
// writer (io/liggghts_deck.h, no dumps) and LIGGGHTS (engine_run.h) in a temporary folder, timed
// by its own "Loop time" of the shear run. The engines run one after the other, never at once.
// repeat N runs N rounds (each: the LIGGGHTS run, then every minimal_dem row from the same settled
// state), so that both engines sample the same spells of a noisy host; each row keeps its best
// round (noise only ever slows a run down) and every round's s/step. With a dump, the run ends
// with the dump-to-answer time of `rodflow analyze DUMP` against the numpy baseline.
//
// Scaling rows: the settled bed of the first clump count repeated along x (minimal_dem/tiling.h)
// to each of the scaling clump counts, run 200 steps (the contacts' springs build up again),
// then timed as the other rows for shear_steps x (first count / count) steps (at least 500): the
// same grain-sphere steps at every size, so the cost per grain-sphere step compares the sizes.
// Memory: the process's peak resident set while a bed exists (reset before it is built; the
// process's own libraries included) over its grain spheres; LIGGGHTS: the peak resident set of
// its largest process (one rank) over its grain spheres.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "rodflow/bench/analyze_speed.h"
#include "rodflow/common/speed_cache.h"
#include "rodflow/scene/scene.h"

namespace rodflow::bench {

inline constexpr int kTimingBlocks = 10;  // timing blocks of the shear segment (standard error of s/step)

struct DemSpeedOptions {
  std::vector<int> clumps = {500};
  double settle = 7.0;
  std::int64_t shear_steps = 50000;
  std::vector<int> threads = {0};  // 0: all cores
  bool vs_liggghts = false;
  std::vector<int> ranks = {1};  // LIGGGHTS MPI ranks, 1 or 2
  bool keep = false;             // keep the LIGGGHTS run folder
  int repeat = 1;
  std::vector<int> scaling = {500, 2000, 8000, 32000};  // tiled clump counts (empty: no scaling rows)
  // Where the fastest minimal_dem rate at the most threads is cached for `rodflow reproduce
  // --dry-run` (common/speed_cache.h); empty: not cached.
  std::filesystem::path cache;
  // Dumps to answers in the same run (dump_to_answer.dump set): `rodflow analyze DUMP` against the
  // numpy baseline on that dump (analyze_speed.h), timed after the engine rows, `repeat` times.
  AnalyzeSpeedOptions dump_to_answer;
  bool IsValid(std::string* why) const;  // the message names the field
};

struct SpeedRow {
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
  std::vector<double> round_s_per_step;  // every round's s/step (repeat); the row is the best
  double peak_memory = 0;                 // bytes (see the header); 0: not measured
  bool tiled = false;                     // a scaling row (a tiled bed)
  double rate() const { return grain_spheres / s_per_step; }
  double cost() const { return s_per_step / grain_spheres; }  // s per grain-sphere step
};

struct DemSpeedResult {
  DemSpeedOptions options;
  std::vector<SpeedRow> rows;
  std::vector<SpeedRow> scaling;  // minimal_dem on the tiled beds (the first clump count's rows first)
  std::string load_before, load_after;
  int cores = 0;
  double wall_seconds = 0;
  std::filesystem::path cached_to;  // the speed cache written (empty: none)
  std::string dump_to_answer;       // the dump-to-answer lines (analyze_speed.h; empty: not asked)
  // The best LIGGGHTS rate at a clump count (0: none).
  double liggghts_rate(int clumps) const;
  // The cost of the first row with the same engine and workers (the first clump count's).
  double base_cost(const SpeedRow& row) const;
  // The LIGGGHTS row of one rank at a clump count (nullptr: none).
  const SpeedRow* liggghts_one_rank(int clumps) const;
};

// The timed scene: CS, R = 2, Lx = 21 per 500 clumps, Ly = 10, kn = 5e6, dt = 2e-5, mu = 0.3.
scene::Scene speed_scene(int clumps, double settle, std::int64_t shear_steps);

// The timed steps of a scaling row of `clumps` tiled from a bed of `first` clumps.
std::int64_t scaling_steps(std::int64_t shear_steps, int first, int clumps);

// Adds one round of a row: a new row, or the best of it and the row already there.
void add_round(std::vector<SpeedRow>& rows, SpeedRow r);

// "500,1000" -> {500, 1000}; a UsageError naming `option` otherwise.
std::vector<int> parse_int_list(const std::string& text, const std::string& option);

// Runs the rows; then, with o.cache set, writes the speed cache (cached_speed) there.
DemSpeedResult run_dem_speed(const DemSpeedOptions& o);

// The minimal_dem row to cache: the fastest rate among the rows with the most threads (and, with
// LIGGGHTS rows, the fastest of those with the most ranks).
DemSpeed cached_speed(const DemSpeedResult& result);

}  // namespace rodflow::bench
