// `rodflow export`: writes a trajectory (docs/trajectory-schema.md) in a format that viewers and
// other codes read — XDMF for ParaView, GSD for OVITO and HOOMD-blue, a LAMMPS dump for OVITO and
// LIGGGHTS/LAMMPS tools (docs/export.md). One codec per format (xdmf_export.h, gsd_export.h,
// lammps_export.h); this entry point opens the trajectory, selects the frames and dispatches.
#pragma once
#include <filesystem>

#include "rodflow/export/export_job.h"
#include "rodflow/export/export_options.h"

namespace rodflow::exporting {

// Throws UsageError for invalid options (an empty selection, an output that is the trajectory
// itself) and DataError for an unreadable trajectory or a failed write, naming the file.
ExportSummary export_trajectory(const std::filesystem::path& trajectory, const ExportOptions& options);

}  // namespace rodflow::exporting
