// Team choice by timing (thread_team.h): the other team size is tried for kTrialSteps steps
// after kFirstGap steps, then again after a gap that doubles (up to kMaxGap) each time the
// trial loses.
#include "minimal_dem/thread_team.h"

#include <algorithm>

namespace rodflow::dem {
namespace {

constexpr int kTrialSteps = 16;
constexpr std::int64_t kFirstGap = 256, kMaxGap = 65536;

}  // namespace

void ThreadTeam::record(int choice, double seconds, std::int64_t step) {
  if (gap_ == 0) next_probe_ = step + (gap_ = kFirstGap);
  if (probe_left_ > 0) {
    probe_seconds_ += seconds;
    if (--probe_left_ > 0) return;
    pace_[choice] = probe_seconds_ / kTrialSteps;
    if (pace_[choice] < pace_[best_]) {
      best_ = choice;
      gap_ = kFirstGap;
    } else {
      gap_ = std::min(2 * gap_, kMaxGap);
    }
    next_probe_ = step + gap_;
    return;
  }
  // Running mean over about 100 steps.
  pace_[choice] = pace_[choice] == 0 ? seconds : 0.99 * pace_[choice] + 0.01 * seconds;
  if (step >= next_probe_) {
    probe_left_ = kTrialSteps;
    probe_seconds_ = 0;
  }
}

}  // namespace rodflow::dem
