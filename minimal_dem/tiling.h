// A bed repeated along x: the bodies of a run copied `copies` times, copy k shifted by k Lx,
// into a run of the same scene that is `copies` times as long (Lx and the clump count times
// `copies`: the same walls, longer). `rodflow bench dem` times its scaling rows on such beds
// (rodflow/bench/dem_speed.h): a dense sheared bed of 32000 clumps without settling it.
//
// The long run takes the small one's time, step, stage and gravity, every body's velocity,
// orientation and angular momentum, the walls' shift, motion and velocity; periodic images start
// at 0 (the unwrapped positions are the tiled ones). The contacts start afresh
// (System::restart_contacts): the tangential springs build up again in the first steps.
#pragma once
#include "minimal_dem/preparation.h"

namespace rodflow::dem {

// Throws DataError when `large` is not `small`'s scene `copies` times as long along a periodic x.
void tile_along_x(const Run& small, Run& large, int copies);

}  // namespace rodflow::dem
