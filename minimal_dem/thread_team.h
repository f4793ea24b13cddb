// The team size of the engine's steps: one thread or all of omp_get_max_threads(), whichever
// the timing of recent runs of steps found faster. Results do not depend on it (every sum runs
// in a fixed order); an oversubscribed machine makes every barrier cost a time slice, so a small
// system can run faster on one thread. Not checkpoint state.
#pragma once
#include <cstdint>

namespace rodflow::dem {

// Below this many spheres a step runs on one thread: a parallel region costs more than it saves.
inline constexpr int kParallelMin = 512;
// Steps per parallel region (System::run): the team is chosen, and timed, per run of this many
// steps; the region's start and end are paid once per run, not per step.
inline constexpr int kTeamSteps = 32;
// The pair loop is split statically, as the body loop is: a thread computes the rows of the
// spheres whose bodies it has just moved, which stay in its cache. Handing rows out dynamically
// (64 at a time) made the 2-thread step of a dense 12000-sphere bed no faster than one thread
// (6.4e-4 against 6.6e-4 s per step, the spheres' cache lines moving between the cores); split
// statically it takes 3.1e-4 s (`rodflow bench dem --clumps 4000 --threads 2`, 23 Dec 2026).

class ThreadTeam {
 public:
  // The choice for the next run of steps: 0 one thread, 1 all threads (a trial of the other
  // choice runs now and then).
  int choice() const { return trial_runs_ > 0 ? 1 - best_ : best_; }
  // After a run of steps ending at `step` took `seconds_per_step` with team `choice`.
  void record(int choice, double seconds_per_step, std::int64_t step);

  // A trial is this many runs of the other choice. Its first run is not counted: it pays for
  // moving the bodies' and spheres' cache lines to the cores of the new team (a whole step's
  // data at ~0.2 us per line on the development machine), which a single-run trial measured as
  // the team's pace, so that whichever choice came first tended to keep winning.
  static constexpr int kTrialRuns = 3;

 private:
  int best_ = 1;             // 0: one thread, 1: all threads
  double pace_[2] = {0, 0};  // seconds per step measured with each (0: not yet)
  int trial_runs_ = 0;       // runs of the other choice still to go in the current trial
  double trial_sum_ = 0;     // seconds per step of the trial's counted runs, summed
  std::int64_t next_trial_ = 0, gap_ = 0;
};

}  // namespace rodflow::dem
