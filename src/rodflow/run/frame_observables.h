// One trajectory frame of a minimal_dem run (docs/trajectory-schema.md): the bodies' positions,
// velocities, orientations and periodic images, the walls (position, velocity, force by the
// grains) and the observables named by observable_names() (trajectory_header.h): energies, the
// energy ledger, the largest overlap, the contact count, the top wall's height and force.
// Energy ledger: dissipated = E0 + wall_work + gravity_work - (kinetic + rotational + potential
// + elastic), gravity_work being the jumps of -M g . x when g changes (ssh stages), so that the
// ledger closes across slope changes.
#pragma once
#include "minimal_dem/preparation.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::run {

// E0 of the energy ledger: the grains' total energy (kinetic, rotational, potential, elastic).
double total_energy(const dem::System& sys);

// Fills frame (sized for the run's header with Frame::resize) with the run's current state.
void fill_frame(const dem::Run& run, double initial_energy, schema::Frame& frame);

}  // namespace rodflow::run
