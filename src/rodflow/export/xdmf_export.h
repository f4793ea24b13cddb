// The XDMF 3 sidecar of `rodflow export --format xdmf` (docs/export.md): an XML file that
// ParaView (and VisIt) open as a time series, whose arrays are HyperSlab views into the
// trajectory's own datasets (no copy) — body centres as points, with velocity, the orientation
// quaternion, angular velocity, id and template index as attributes. What the trajectory does
// not store goes into a sibling HDF5 file <output stem>.derived.h5 that the XDMF points into as
// well: the rod axis of every body and, with the spheres layout, the sphere centres, velocities,
// radii and body ids (sphere_layout.h), one row per selected frame.
#pragma once
#include <filesystem>

#include "rodflow/export/export_job.h"

namespace rodflow::exporting {

// The sibling file of an XDMF output: OUT with its extension replaced by ".derived.h5".
std::filesystem::path xdmf_derived_path(const std::filesystem::path& output);

// Writes the sibling file, then the XDMF (each atomically). Throws DataError naming the file.
ExportSummary write_xdmf(const ExportJob& job);

}  // namespace rodflow::exporting
