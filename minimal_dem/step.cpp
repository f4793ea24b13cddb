// One step n -> n+1 of the engine (system.h: velocity Verlet for translation, kick - free
// rotor - kick for rotation), in one OpenMP parallel region: walls moved; per body the half-kick,
// drift, free rotation (rigid_rotation.h) and sphere positions (sphere_images.cpp); the Verlet
// list rebuilt when a sphere moved more than skin/2; the pair forces per row
// (contact_forces.cpp); per body the sums, gravity and the second half-kick. Its
// synchronisation points are the ends of the worksharing loops; the team size (one thread or
// all) is chosen by timing the steps (thread_team.h).
#include "minimal_dem/system.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "minimal_dem/rigid_rotation.h"
#include "minimal_dem/thread_team.h"
#include "rodflow/common/error.h"

namespace rodflow::dem {

void System::step() {
  const int nb = static_cast<int>(x_.size()), ns = static_cast<int>(radius_.size());
  const double h = 0.5 * dt_, dt = dt_;
  const Domain& dom = setup_.domain;
  time_ += dt_;
  ++step_;
  const bool check = check_every_ == 1 || step_ % check_every_ == 0;
  const double limit2 = 0.25 * setup_.skin * setup_.skin;
  double moved2 = 0, wall_moved2 = 0, maxd = 0;
  bool bad = false, rebuilt = false;
  // One parallel region per step; its synchronisation points are the ends of the three
  // worksharing loops (positions complete, pair forces complete) and of the region.
  const int max_threads = omp_get_max_threads();
  const bool team_choice = ns > kParallelMin && max_threads > 1;
  const int choice = team_.choice();
  const int threads = team_choice && choice == 1 ? max_threads : 1;
  const auto start = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    // Walls: first half-kick of a free wall, rigid motion, sphere positions and velocities.
#pragma omp single nowait
    {
      for (Bumpy& w : bumpy_) {
        if (w.spec.motion == WallMotion::kFreeZ) w.velocity.z += h * free_wall_acceleration(w);
        if (w.spec.motion != WallMotion::kFixed) w.shift += dt * w.velocity;
      }
      wall_spheres();
      wall_moved2 = continue_spheres(static_cast<int>(n_grain_spheres_), ns);
      wall_velocities();
    }
    // Bodies: half-kick, drift, free rotation, sphere positions, velocities for the forces.
#pragma omp for schedule(static) reduction(max : moved2)
    for (int b = 0; b < nb; ++b) {
      v_[b] += (h * inv_mass_[b]) * f_[b];
      L_[b] += h * t_[b];
      const std::array<int, 3> image_before = image_[b];
      x_[b] = dom.wrap(x_[b] + dt * v_[b], &image_[b]);
      const std::array<int, 3>& image = image_[b];  // compared by component: no memcmp call per body
      if (image[0] != image_before[0] || image[1] != image_before[1] || image[2] != image_before[2]) follow_wrap(b, image_before);
      q_[b] = free_rotor(q_[b], L_[b], inv_ia_[b], inv_ip_[b], dt);
      const double d2 = place_body(b);
      moved2 = d2 == d2 ? std::max(moved2, d2) : HUGE_VAL;
    }
    // Every thread takes the same decision from the reduced values.
    const double moved = std::max(moved2, wall_moved2 == wall_moved2 ? wall_moved2 : HUGE_VAL);
    const bool finite = moved < HUGE_VAL;
    if (finite && check && moved > limit2) {
#pragma omp single
      {
        rebuilt = true;
        guard_rebuild_check();  // skin guard (checkpoint block)
        rebuild_list();
        guard_x_ = sx_;
        jside_.resize(nlist_.col().size());
        pdelta_.resize(nlist_.col().size());
      }
    }
    if (finite) {
      const bool fresh = check && moved > limit2;
#pragma omp for schedule(static) reduction(max : maxd)
      for (int i = 0; i < ns; ++i) maxd = std::max(maxd, pair_row(i, fresh));
      // Per-body sums, gravity and the second half-kick.
#pragma omp for schedule(static) nowait
      for (int b = 0; b < nb; ++b) {
        sum_body(b);
        v_[b] += (h * inv_mass_[b]) * f_[b];
        L_[b] += h * t_[b];
      }
#pragma omp single nowait
      {
        sum_walls();
        for (Bumpy& w : bumpy_) {
          if (w.spec.motion == WallMotion::kFreeZ) w.velocity.z += h * free_wall_acceleration(w);
          // Power delivered to the grains by the wall: -(force on the wall) . v_wall.
          if (w.spec.motion != WallMotion::kFixed) wall_work_ -= dt * dot(w.force, w.velocity);
        }
      }
    } else {
#pragma omp single nowait
      bad = true;
    }
  }
  if (bad) throw DataError("minimal_dem: non-finite sphere position at step " + std::to_string(step_));
  if (threads > 1) ++parallel_steps_;
  if (team_choice && !rebuilt) team_.record(choice, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), step_);
  max_overlap_ = maxd;
  if (!std::isfinite(max_overlap_)) throw DataError("minimal_dem: non-finite overlap at step " + std::to_string(step_));
}

}  // namespace rodflow::dem
