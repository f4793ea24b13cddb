// The cost of a campaign before it runs (issue 14 item 4; docs/campaign.md#cost-before-it-runs):
// the simulation speed to expect on this machine, from the best source there is, in this order:
//   1. --rate R given on the command line (grain-sphere steps/s of one simulation on every core);
//   2. the rates the earlier realisations of this work directory measured (their
//      <name>.simulate.json: grain_sphere_steps_per_second at `threads` threads), cost-weighted;
//   3. the rate `rodflow bench dem` cached for this host (common/speed_cache.h);
//   4. the stated default kDefaultRate (dense CS beds on 2 cores).
// A rate is converted to a rate per core (rate / threads: minimal_dem scales about linearly on
// few cores, an assumption the dry run states), so that each realisation's wall time on the
// cores it gets, its core-hours, and the totals per executor can be given.
// LIGGGHTS cases have their own rate, per rank, from: 2. the earlier LIGGGHTS realisations of the
// work directory (<name>.liggghts.json); 3. the LIGGGHTS rate `rodflow bench dem --vs-liggghts`
// cached; 4. the stated default kDefaultLiggghtsRate (--rate is minimal_dem's).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/campaign/plan.h"

namespace rodflow::campaign {

// Grain-sphere steps per second assumed with nothing measured: dense CS beds on 2 cores.
inline constexpr double kDefaultRate = 4e6;
inline constexpr int kDefaultRateThreads = 2;
// LIGGGHTS 3.8 with nothing measured: the deck `rodflow deck` writes for the downscaled dense CS bed
// on 1 rank of the 2-core development machine (README, minimal_dem performance: 3.3e6 to 3.6e6).
inline constexpr double kDefaultLiggghtsRate = 3.3e6;
inline constexpr int kDefaultLiggghtsRanks = 1;

enum class RateSource { kOption, kWorkDirectory, kBenchCache, kDefault };
std::string to_string(RateSource source);  // option | work_directory | bench_cache | default

struct RateEstimate {
  Engine engine = Engine::kMinimalDem;
  RateSource source = RateSource::kDefault;
  double rate = kDefaultRate;        // grain-sphere steps/s of one simulation
  int threads = kDefaultRateThreads;  // at this many threads (LIGGGHTS: ranks)
  std::string detail;                 // where it comes from, for the dry run's first line
  double per_core() const { return rate / threads; }
};

// The rate to expect (see above). option: --rate; cores: of this machine (the --rate's threads);
// cache: the bench dem cache file (empty: none). The earlier runs measured are those of the
// realisations of `engine`.
RateEstimate estimate_rate(const std::vector<CasePlan>& realisations, std::optional<double> option, int cores,
                           const std::filesystem::path& cache, Engine engine = Engine::kMinimalDem);

// The wall seconds of `cost` grain-sphere steps on `cores` cores at the estimate.
double estimated_seconds(const RateEstimate& rate, double cost, int cores);
// Core-hours of `cost` grain-sphere steps.
double core_hours(const RateEstimate& rate, double cost);

}  // namespace rodflow::campaign
