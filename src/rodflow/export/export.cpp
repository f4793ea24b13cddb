// The export entry point (export.h): checks, frame selection, dispatch to the codec.
#include "rodflow/export/export.h"

#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/export/gsd_export.h"
#include "rodflow/export/lammps_export.h"
#include "rodflow/export/xdmf_export.h"

namespace rodflow::exporting {
namespace {

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  return std::filesystem::exists(b, ec) && std::filesystem::equivalent(a, b, ec);
}

}  // namespace

ExportSummary export_trajectory(const std::filesystem::path& trajectory, const ExportOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw UsageError(why);
  require_input_file(trajectory);
  std::vector<std::filesystem::path> outputs{options.output};
  if (options.format == ExportFormat::kXdmf) outputs.push_back(xdmf_derived_path(options.output));
  for (const auto& out : outputs)
    if (same_file(trajectory, out))
      throw UsageError("-o " + options.output.string() + ": the export would overwrite the trajectory " +
                       trajectory.string() + " (" + out.string() + ")");
  const schema::TrajectoryReader reader(trajectory);
  if (reader.frames() == 0) throw DataError(trajectory.string() + ": the trajectory has no committed frame");
  const ExportJob job{reader, trajectory, select_frames(options.frames, reader.frames(), trajectory.string()),
                      options.resolved_layout(), options.output};
  switch (options.format) {
    case ExportFormat::kXdmf: return write_xdmf(job);
    case ExportFormat::kGsd: return write_gsd(job);
    case ExportFormat::kLammps: return write_lammps_dump(job);
  }
  throw UsageError("unknown export format");
}

}  // namespace rodflow::exporting
