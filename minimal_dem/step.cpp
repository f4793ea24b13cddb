// Steps n -> n+1 of the engine (system.h: velocity Verlet for translation, kick - free rotor -
// kick for rotation), a run of steps in one OpenMP parallel region: walls moved; per body the
// half-kick, drift, free rotation (rigid_rotation.h) and sphere positions (sphere_images.cpp);
// the Verlet list rebuilt when a sphere moved more than skin/2; the pair forces per row of a
// grain sphere (contact_forces.cpp); per body the sums, gravity and the second half-kick.
//
// Synchronisation: two barriers per step, after the positions and after the pair forces (plus
// the rebuild's, when there is one); a team of one thread skips them (libgomp's barrier makes a
// futex call even then: about 1 us, 4% of a 1500-sphere step). Everything else needs none: a
// thread kicks, moves and sums the same bodies every step (the same static split), and the
// walls are moved and summed by the primary thread alone. The largest displacement and overlap
// are reduced through one slot per thread, read by every thread after the barrier, so that
// every thread takes the same decisions.
// The team size (one thread or all) is chosen per run of steps by timing them (thread_team.h).
#include "minimal_dem/system.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include "minimal_dem/rigid_rotation.h"
#include "minimal_dem/thread_team.h"
#include "rodflow/common/error.h"

namespace rodflow::dem {
namespace {

// A thread's share of a step's reductions, on a cache line of its own.
struct alignas(64) ThreadMax {
  double moved2 = 0, overlap = 0;
};

constexpr int kBodyBlock = kRotorBlock;
constexpr double kRowCost = 4;  // a row's own work in pair-equivalents (split_rows)

// Thread t's contiguous share [first, second) of n items split into `threads` parts.
std::pair<int, int> thread_share(int n, int t, int threads) {
  const auto at = [&](int k) { return static_cast<int>(static_cast<std::int64_t>(n) * k / threads); };
  return {at(t), at(t + 1)};
}

double finite_or_huge(double x) { return x == x ? x : HUGE_VAL; }  // a NaN is reported, not missed

}  // namespace

void System::step() { run(1); }

void System::split_rows(int threads) {
  const int ng = static_cast<int>(n_grain_spheres_);
  const std::vector<int>& start = nlist_.row_start();
  // Work of rows [0, i): their pairs plus kRowCost pair-equivalents per row (its sphere's
  // data, the flat walls, the sums).
  auto work = [&](int i) { return static_cast<double>(start[i] - start[0]) + kRowCost * i; };
  row_split_.assign(threads + 1, ng);
  row_split_[0] = 0;
  if (static_cast<int>(start.size()) < ng + 1) return;  // no list yet: one share
  const double total = work(ng);
  int i = 0;
  for (int t = 1; t < threads; ++t) {
    const double target = total * t / threads;
    while (i < ng && work(i) < target) ++i;
    row_split_[t] = i;
  }
}

void System::run(std::int64_t steps) {
  const int ns = static_cast<int>(radius_.size());
  const int max_threads = omp_get_max_threads();
  const bool team_choice = ns > kParallelMin && max_threads > 1;
  while (steps > 0) {
    const std::int64_t count = std::min<std::int64_t>(steps, kTeamSteps);
    const int choice = team_.choice();
    const int threads = team_choice && choice == 1 ? max_threads : 1;
    const auto start = std::chrono::steady_clock::now();
    const std::int64_t done = run_team(count, threads);
    if (threads > 1) parallel_steps_ += done;
    if (team_choice)
      team_.record(choice, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / count, step_);
    steps -= count;
  }
}

std::int64_t System::run_team(std::int64_t count, int threads) {
  const int nb = static_cast<int>(x_.size()), ng = static_cast<int>(n_grain_spheres_);
  const int ns = static_cast<int>(radius_.size());
  const double h = 0.5 * dt_, dt = dt_;
  const Domain& dom = setup_.domain;
  const double limit2 = 0.25 * setup_.skin * setup_.skin;
  const std::int64_t first_step = step_;
  std::vector<ThreadMax> slot(threads);
  double wall_moved2 = 0;
  std::int64_t done = 0;
  bool bad_position = false;
  std::exception_ptr rebuild_error;
  split_rows(threads);  // for this team and the current list
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const int me = omp_get_thread_num();
    // This thread's bodies, the same in every loop over bodies: it kicks and moves the bodies
    // whose sums it made at the end of the last step.
    const std::pair<int, int> bodies = thread_share(nb, me, threads);
    for (std::int64_t k = 0; k < count; ++k) {
      const std::int64_t step = first_step + k + 1;
      const bool check = check_every_ == 1 || step % check_every_ == 0;
      // Walls (the primary thread, which also summed their forces at the end of the last step):
      // first half-kick of a free wall, rigid motion, sphere positions and velocities.
#pragma omp master
      {
        time_ += dt;
        ++step_;
        for (Bumpy& w : bumpy_) {
          if (w.spec.motion == WallMotion::kFreeZ) w.velocity.z += h * free_wall_acceleration(w);
          if (w.spec.motion != WallMotion::kFixed) w.shift += dt * w.velocity;
        }
        wall_spheres();
        wall_moved2 = finite_or_huge(continue_spheres(ng, ns));
        wall_velocities();
      }
      // Bodies: half-kick, drift, free rotation, sphere positions, velocities for the forces;
      // in blocks of kBodyBlock bodies, one stage at a time over the block: a stage's
      // iterations are independent and short, so the core overlaps several bodies' chains of
      // dependent operations (one body's whole update is longer than the core's window).
      double moved2 = 0;
      for (int b0 = bodies.first; b0 < bodies.second; b0 += kBodyBlock) {
        const int b1 = std::min(b0 + kBodyBlock, bodies.second);
        for (int b = b0; b < b1; ++b) {
          v_[b] += (h * inv_mass_[b]) * f_[b];
          L_[b] += h * t_[b];
          const std::array<int, 3> image_before = image_[b];
          x_[b] = dom.wrap(x_[b] + dt * v_[b], &image_[b]);
          const std::array<int, 3>& image = image_[b];  // compared by component: no memcmp call per body
          if (image[0] != image_before[0] || image[1] != image_before[1] || image[2] != image_before[2]) follow_wrap(b, image_before);
        }
        free_rotor_block(&q_[b0], &L_[b0], &inv_ia_[b0], &inv_ip_[b0], b1 - b0, dt);
        moved2 = std::max(moved2, finite_or_huge(place_bodies(b0, b1)));
      }
      slot[me].moved2 = moved2;
      if (threads > 1) {
#pragma omp barrier
      }
      // Every thread takes the same decisions from the same values.
      double moved = wall_moved2;
      for (const ThreadMax& t : slot) moved = std::max(moved, t.moved2);
      if (!(moved < HUGE_VAL)) {
        if (me == 0) bad_position = true;
        break;
      }
      const bool fresh = check && moved > limit2;
      if (fresh) {
#pragma omp single
        {
          try {
            guard_rebuild_check();  // skin guard (checkpoint block)
            rebuild_list();
            guard_x_ = sx_;
            jside_.resize(nlist_.pair_count());
            split_rows(threads);
          } catch (...) {
            rebuild_error = std::current_exception();
          }
        }
        if (rebuild_error) break;
      }
      // Pair forces: the rows of the grain spheres (a wall sphere's row is empty: its
      // neighbours of higher index are wall spheres, which do not touch).
      // Each thread takes a contiguous range of rows with an equal share of the work
      // (split_rows): rows of low index hold more pairs (the half list keeps j > i).
      double overlap = pair_rows(row_split_[me], row_split_[me + 1], fresh);
      slot[me].overlap = overlap;
      if (threads > 1) {
#pragma omp barrier
      }
      overlap = 0;
      for (const ThreadMax& t : slot) overlap = std::max(overlap, t.overlap);
      // Per-body sums, gravity and the second half-kick.
      sum_bodies(bodies.first, bodies.second, true);
#pragma omp master
      {
        sum_walls();
        for (Bumpy& w : bumpy_) {
          if (w.spec.motion == WallMotion::kFreeZ) w.velocity.z += h * free_wall_acceleration(w);
          // Power delivered to the grains by the wall: -(force on the wall) . v_wall.
          if (w.spec.motion != WallMotion::kFixed) wall_work_ -= dt * dot(w.force, w.velocity);
        }
        max_overlap_ = overlap;
        done = k + 1;
      }
      if (!std::isfinite(overlap)) break;
    }
  }
  if (rebuild_error) std::rethrow_exception(rebuild_error);
  if (bad_position) throw DataError("minimal_dem: non-finite sphere position at step " + std::to_string(step_));
  if (!std::isfinite(max_overlap_)) throw DataError("minimal_dem: non-finite overlap at step " + std::to_string(step_));
  return done;
}

}  // namespace rodflow::dem
