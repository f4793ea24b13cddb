// A bed repeated along x (see tiling.h).
#include "minimal_dem/tiling.h"

#include <cmath>
#include <string>

#include "rodflow/common/error.h"

namespace rodflow::dem {

void tile_along_x(const Run& small, Run& large, int copies) {
  const System& from = small.system();
  System& to = large.system();
  const std::size_t nb = from.bodies();
  const double lx = from.domain().length(0);
  const bool fits = copies >= 1 && to.bodies() == nb * static_cast<std::size_t>(copies) &&
                    to.bumpy_walls() == from.bumpy_walls() && to.planes() == from.planes() &&
                    from.domain().periodic[0] && to.domain().periodic[0] &&
                    std::abs(to.domain().length(0) - copies * lx) <= 1e-9 * copies * lx;
  if (!fits)
    throw DataError("minimal_dem: a bed of " + std::to_string(to.bodies()) + " bodies is not " + std::to_string(copies) +
                    " copies along a periodic x of one of " + std::to_string(nb));
  const Run::State a = small.state();
  Run::State b = large.state();  // the long run's sizes (spheres, pairs, walls) for restore()
  b.next_change = a.next_change;
  b.stage = a.stage;
  b.settle_ke = copies * a.settle_ke;
  const System::State& x = a.system;
  System::State& y = b.system;
  y.time = x.time;
  y.step = x.step;
  y.gravity = x.gravity;
  y.wall_work = copies * x.wall_work;
  y.gravity_work = copies * x.gravity_work;
  y.guard = x.guard;
  for (int k = 0; k < copies; ++k)
    for (std::size_t i = 0; i < nb; ++i) {
      const std::size_t j = k * nb + i;
      y.x[j] = x.x[i] + Vec3{k * lx, 0, 0};
      y.v[j] = x.v[i];
      y.L[j] = x.L[i];
      y.q[j] = x.q[i];
      y.f[j] = x.f[i];
      y.t[j] = x.t[i];
      y.image[j] = {0, 0, 0};
    }
  y.wall_shift = x.wall_shift;
  y.wall_velocity = x.wall_velocity;
  y.wall_velocity_pred = x.wall_velocity_pred;
  large.restore(b);
  // The motion again, through the engine: a wall free in z takes the long run's own mass.
  for (std::size_t w = 0; w < to.bumpy_walls(); ++w)
    to.set_wall_motion(w, static_cast<WallMotion>(x.wall_motion[w]), x.wall_velocity[w]);
  to.restart_contacts();
}

}  // namespace rodflow::dem
