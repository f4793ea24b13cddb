// The GSD file of `rodflow export --format gsd` (docs/export.md): HOOMD-blue's binary format,
// read by OVITO, HOOMD-blue and the `gsd` Python package. Written by hand from the GSD file-layer
// 2.0 specification (a 256-byte header, raw data chunks, a name list and a sorted index; Debian
// ships no GSD C library) with the `hoomd` schema's chunks.
//   bodies layout: one particle per rigid body, type = its template ("R2" ...), whose shape in
//     particles/type_shapes is a SphereUnion of the template's spheres along the body x axis,
//     so viewers draw rods; orientation = the body quaternion.
//   spheres layout: one particle per sphere, particles/body = the index of its body, shape Sphere.
// HOOMD's box is centred on the origin: positions are shifted by -(origin + L/2).
#pragma once
#include "rodflow/export/export_job.h"

namespace rodflow::exporting {

// Writes the GSD atomically; throws DataError naming the file.
ExportSummary write_gsd(const ExportJob& job);

}  // namespace rodflow::exporting
