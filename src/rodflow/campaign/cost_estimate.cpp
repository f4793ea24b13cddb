// The simulation speed a campaign's dry run assumes, and what it makes of it (cost_estimate.h).
#include "rodflow/campaign/cost_estimate.h"

#include <algorithm>
#include <cstdio>

#include "rodflow/campaign/realisation_commands.h"
#include "rodflow/common/speed_cache.h"

namespace rodflow::campaign {

namespace fs = std::filesystem;

std::string to_string(RateSource source) {
  switch (source) {
    case RateSource::kOption: return "option";
    case RateSource::kWorkDirectory: return "work_directory";
    case RateSource::kBenchCache: return "bench_cache";
    case RateSource::kDefault: return "default";
  }
  return "default";
}

namespace {

// The cost-weighted rate per core of the runs of `engine` whose engine record (<name>.simulate.json,
// <name>.liggghts.json) is here.
std::optional<RateEstimate> measured_in_work_directory(const std::vector<CasePlan>& realisations, Engine engine) {
  double cost = 0, core_seconds = 0;
  int count = 0;
  fs::path work;
  for (const CasePlan& p : realisations) {
    if (!p.spec->simulated || p.engine() != engine) continue;
    work = p.trajectory.parent_path();
    const std::optional<EngineRecord> r = read_engine_record(p);
    // Records without threads (made before they were recorded) or rate are not used.
    if (!r || !(r->rate > 0) || r->cores < 1 || !(r->steps > 0)) continue;
    const double run_cost = r->steps * static_cast<double>(p.bodies * p.spheres_per_body);
    cost += run_cost;
    core_seconds += run_cost / r->rate * r->cores;
    ++count;
  }
  if (count == 0 || !(core_seconds > 0)) return std::nullopt;
  RateEstimate r;
  r.engine = engine;
  r.source = RateSource::kWorkDirectory;
  r.threads = 1;
  r.rate = cost / core_seconds;
  r.detail = "measured by " + std::to_string(count) + " earlier realisation(s) (" + to_string(engine) + ") in " +
             work.string();
  return r;
}

}  // namespace

RateEstimate estimate_rate(const std::vector<CasePlan>& realisations, std::optional<double> option, int cores,
                           const fs::path& cache, Engine engine) {
  RateEstimate r;
  r.engine = engine;
  if (option && engine == Engine::kMinimalDem) {
    r.source = RateSource::kOption;
    r.rate = *option;
    r.threads = std::max(1, cores);
    r.detail = "--rate, on " + std::to_string(r.threads) + " core(s)";
    return r;
  }
  if (auto measured = measured_in_work_directory(realisations, engine)) return *measured;
  const std::optional<DemSpeed> cached = read_dem_speed(cache);
  if (engine == Engine::kLiggghts) {
    if (cached && cached->liggghts_ranks > 0) {
      r.source = RateSource::kBenchCache;
      r.rate = cached->liggghts_rate;
      r.threads = cached->liggghts_ranks;
      r.detail = "rodflow bench dem --vs-liggghts on " + cached->host + " at " + std::to_string(r.threads) +
                 " rank(s), " + cached->date + " (" + cache.string() + ")";
      return r;
    }
    r.rate = kDefaultLiggghtsRate;
    r.threads = kDefaultLiggghtsRanks;
    r.detail = "LIGGGHTS 3.8 on the dense CS bed, 1 rank of the development machine; `rodflow bench dem "
               "--vs-liggghts` measures this machine";
    return r;
  }
  if (cached) {
    r.source = RateSource::kBenchCache;
    r.rate = cached->rate;
    r.threads = cached->threads;
    r.detail = "rodflow bench dem on " + cached->host + " at " + std::to_string(cached->threads) + " thread(s), " +
               cached->date + " (" + cache.string() + ")";
    return r;
  }
  r.detail = "dense CS beds on 2 cores; `rodflow bench dem` measures this machine, or give --rate";
  return r;
}

double estimated_seconds(const RateEstimate& rate, double cost, int cores) {
  return cost / (rate.per_core() * std::max(1, cores));
}

double core_hours(const RateEstimate& rate, double cost) { return cost / rate.per_core() / 3600.0; }

}  // namespace rodflow::campaign
