// What every export codec (xdmf_export.h, gsd_export.h, lammps_export.h) is given and returns:
// the opened trajectory, the selected frames, the layout and the output path.
#pragma once
#include <cstddef>
#include <filesystem>
#include <vector>

#include "rodflow/export/export_options.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::exporting {

struct ExportJob {
  const schema::TrajectoryReader& reader;
  std::filesystem::path trajectory;  // as the user named it
  std::vector<std::size_t> frames;   // selected, increasing
  ExportLayout layout = ExportLayout::kBodies;
  std::filesystem::path output;
};

struct ExportSummary {
  ExportFormat format = ExportFormat::kXdmf;
  ExportLayout layout = ExportLayout::kBodies;
  std::vector<std::filesystem::path> files;  // every file written, the main output first
  std::size_t frames = 0;
  std::size_t bodies = 0;
  std::size_t spheres = 0;  // spheres per frame (0 when only bodies are written)
};

}  // namespace rodflow::exporting
