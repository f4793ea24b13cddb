// The simulation speed a campaign's dry run assumes, and what it makes of it (cost_estimate.h).
#include "rodflow/campaign/cost_estimate.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "rodflow/campaign/realisation_commands.h"
#include "rodflow/common/input_file.h"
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

// The cost-weighted rate per core of the simulations that wrote <name>.simulate.json here.
std::optional<RateEstimate> measured_in_work_directory(const std::vector<CasePlan>& realisations) {
  double cost = 0, core_seconds = 0;
  int count = 0;
  fs::path work;
  for (const CasePlan& p : realisations) {
    if (!p.spec->simulated) continue;
    const fs::path log = produce_log(p);  // <name>.simulate.json (simulated realisations only)
    work = p.trajectory.parent_path();
    std::error_code ec;
    if (!fs::is_regular_file(log, ec)) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(read_input_file(log));
      const double rate = j.value("grain_sphere_steps_per_second", 0.0);
      const int threads = j.value("threads", 0);
      const double steps = j.value("steps_this_run", 0.0);
      if (!(rate > 0) || threads < 1 || !(steps > 0)) continue;  // before threads were recorded: not used
      const double run_cost = steps * static_cast<double>(p.bodies * p.spheres_per_body);
      cost += run_cost;
      core_seconds += run_cost / rate * threads;
      ++count;
    } catch (const std::exception&) {
      continue;  // a run in progress or killed: its log is not JSON yet
    }
  }
  if (count == 0 || !(core_seconds > 0)) return std::nullopt;
  RateEstimate r;
  r.source = RateSource::kWorkDirectory;
  r.threads = 1;
  r.rate = cost / core_seconds;
  r.detail = "measured by " + std::to_string(count) + " earlier realisation(s) in " + work.string();
  return r;
}

}  // namespace

RateEstimate estimate_rate(const std::vector<CasePlan>& realisations, std::optional<double> option, int cores,
                           const fs::path& cache) {
  RateEstimate r;
  if (option) {
    r.source = RateSource::kOption;
    r.rate = *option;
    r.threads = std::max(1, cores);
    r.detail = "--rate, on " + std::to_string(r.threads) + " core(s)";
    return r;
  }
  if (auto measured = measured_in_work_directory(realisations)) return *measured;
  if (auto cached = read_dem_speed(cache)) {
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
