// Team choice by timing (thread_team.h): the other team size is tried for kTrialRuns runs of
// steps after kFirstGap steps, then again after a gap that doubles (up to kMaxGap) each time the
// trial loses. A trial's pace is the mean of its runs after the first.
#include "minimal_dem/thread_team.h"

#include <algorithm>

namespace rodflow::dem {
namespace {

constexpr std::int64_t kFirstGap = 256, kMaxGap = 65536;
constexpr double kPaceWeight = 0.1;  // running mean over about 10 runs of steps

}  // namespace

void ThreadTeam::record(int choice, double seconds_per_step, std::int64_t step) {
  if (gap_ == 0) next_trial_ = step + (gap_ = kFirstGap);
  if (trial_runs_ > 0) {
    if (trial_runs_ < kTrialRuns) trial_sum_ += seconds_per_step;  // the first run warms the caches
    if (--trial_runs_ > 0) return;
    pace_[choice] = trial_sum_ / (kTrialRuns - 1);
    if (pace_[choice] < pace_[best_]) {
      best_ = choice;
      gap_ = kFirstGap;
    } else {
      gap_ = std::min(2 * gap_, kMaxGap);
    }
    next_trial_ = step + gap_;
    return;
  }
  pace_[choice] = pace_[choice] == 0 ? seconds_per_step : (1 - kPaceWeight) * pace_[choice] + kPaceWeight * seconds_per_step;
  if (step >= next_trial_) {
    trial_runs_ = kTrialRuns;
    trial_sum_ = 0;
  }
}

}  // namespace rodflow::dem
