// The team size of the engine's steps: one thread or all of omp_get_max_threads(), whichever
// the timing of recent steps found faster. Results do not depend on it (every sum runs in a
// fixed order); an oversubscribed machine makes every barrier cost a time slice, so a small
// system can run faster on one thread. Not checkpoint state.
#pragma once
#include <cstdint>

namespace rodflow::dem {

// Below this many spheres a step runs on one thread: a parallel region costs more than it saves.
inline constexpr int kParallelMin = 512;
// Rows of the pair loop handed out at a time (dynamic: a thread held up by the OS is helped).
inline constexpr int kRowChunk = 64;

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
