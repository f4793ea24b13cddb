// The team choice by timing (minimal_dem/thread_team.h): a trial runs the other choice for
// kTrialRuns runs and is judged without its first run (the caches moving to the new team's
// cores), so a choice that is faster once warm wins even when its first run is slow; a slower
// one loses and is tried again after a doubling gap.
#include "minimal_dem/thread_team.h"

#include <gtest/gtest.h>

namespace rodflow::dem {
namespace {

constexpr std::int64_t kRun = kTeamSteps;  // steps per run

// Runs `runs` runs of steps on a new team (which starts on all threads), each timed by
// pace(choice, runs of that choice in a row before it); the fraction of runs on one thread.
template <class Pace>
double one_thread_share(int runs, Pace pace) {
  ThreadTeam team;
  int last = -1, streak = 0, single = 0;
  for (int k = 0; k < runs; ++k) {
    const int c = team.choice();
    streak = c == last ? streak + 1 : 0;
    last = c;
    single += c == 0;
    team.record(c, pace(c, streak), static_cast<std::int64_t>(k + 1) * kRun);
  }
  return static_cast<double>(single) / runs;
}

TEST(ThreadTeam, AFasterTeamWinsItsTrialDespiteASlowFirstRun) {
  // One thread: 1.0 once warm, 3.0 on the first run after a switch; all threads: 1.2.
  EXPECT_GT(one_thread_share(2000, [](int c, int streak) { return c == 0 ? (streak == 0 ? 3.0 : 1.0) : 1.2; }), 0.95);
  // And the other way round.
  EXPECT_LT(one_thread_share(2000, [](int c, int streak) { return c == 1 ? (streak == 0 ? 3.0 : 1.0) : 1.2; }), 0.05);
}

TEST(ThreadTeam, ASlowerTeamLosesAndIsTriedLessOften) {
  int trials = 0, last = 1;
  ThreadTeam team;
  for (int k = 0; k < 4000; ++k) {
    const int c = team.choice();
    trials += c == 0 && last == 1;
    last = c;
    team.record(c, c == 0 ? 2.0 : 1.0, static_cast<std::int64_t>(k + 1) * kRun);
  }
  EXPECT_EQ(team.choice(), 1);
  EXPECT_GE(trials, 3);   // tried again after each gap
  EXPECT_LE(trials, 12);  // the gap doubles: about log2(steps / 256) trials
}

}  // namespace
}  // namespace rodflow::dem
