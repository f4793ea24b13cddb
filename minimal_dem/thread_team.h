// The team size of the engine's steps: one thread or all of omp_get_max_threads(), whichever
// the timing of recent steps found faster. Results do not depend on it (every sum runs in a
// fixed order); an oversubscribed machine makes every barrier cost a time slice, so a small
// system can run faster on one thread. Not checkpoint state.
#pragma once
#include <cstdint>

namespace rodflow::dem {

// Below this many spheres a step runs on one thread: a parallel region costs more than it saves.
inline constexpr int kParallelMin = 512;
// The pair loop is split statically, as the body loop is: a thread computes the rows of the
// spheres whose bodies it has just moved, which stay in its cache. Handing rows out dynamically
// (64 at a time) made the 2-thread step of a dense 12000-sphere bed no faster than one thread
// (6.4e-4 against 6.6e-4 s per step, the spheres' cache lines moving between the cores); split
// statically it takes 3.1e-4 s (`rodflow bench dem --clumps 4000 --threads 2`, 23 Dec 2026).

class ThreadTeam {
 public:
  // The choice for the next step: 0 one thread, 1 all threads (a trial of the other choice
  // runs now and then).
  int choice() const { return probe_left_ > 0 ? 1 - best_ : best_; }
  // After step `step` took `seconds` with team `choice` (steps with a list rebuild are left out).
  void record(int choice, double seconds, std::int64_t step);

 private:
  int best_ = 1;                 // 0: one thread, 1: all threads
  double pace_[2] = {0, 0};      // seconds per step measured with each (0: not yet)
  int probe_left_ = 0;           // steps left in a trial of the other choice
  double probe_seconds_ = 0;
  std::int64_t next_probe_ = 0, gap_ = 0;
};

}  // namespace rodflow::dem
