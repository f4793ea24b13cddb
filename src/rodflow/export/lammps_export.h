// The LAMMPS dump of `rodflow export --format lammps` (docs/export.md): `dump custom` text, one
// block per selected frame (ITEM: TIMESTEP, NUMBER OF ATOMS, BOX BOUNDS, ATOMS), read by OVITO,
// LAMMPS/LIGGGHTS `read_dump`/`rerun`, Pizza.py and MDAnalysis.
//   spheres layout (default): one atom per sphere: id mol type x y z vx vy vz quatw quati quatj
//     quatk radius omegax omegay omegaz, with mol the body id, type the template index + 1 and
//     the body's quaternion and angular velocity on each of its spheres.
//   bodies layout: one atom per body (id = mol = body id) with the body's values and its extent
//     as an ellipsoid shape (shapex = R d along the rod axis, shapey = shapez = d).
#pragma once
#include "rodflow/export/export_job.h"

namespace rodflow::exporting {

// Writes the dump atomically; throws DataError naming the file.
ExportSummary write_lammps_dump(const ExportJob& job);

}  // namespace rodflow::exporting
