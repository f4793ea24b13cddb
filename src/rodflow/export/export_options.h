// The options of `rodflow export` (export.h): the output format, whether rigid bodies or their
// spheres are written, the frame selection and the output path, with one pair of string
// conversions per enum (the words of the command line; docs/export.md).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "rodflow/export/frame_selection.h"

namespace rodflow::exporting {

// xdmf: an XDMF 3 sidecar pointing into the trajectory (ParaView); gsd: HOOMD-blue's GSD
// (OVITO, HOOMD); lammps: a LAMMPS `dump custom` text (OVITO, ParaView, LIGGGHTS tools).
enum class ExportFormat { kXdmf, kGsd, kLammps };
std::string to_string(ExportFormat f);  // xdmf | gsd | lammps
bool from_string(std::string_view word, ExportFormat* out);

// bodies: one point / particle per rigid body (centre of mass, orientation); spheres: one per
// sphere of each body's clump template (xdmf: the spheres beside the bodies).
enum class ExportLayout { kBodies, kSpheres };
std::string to_string(ExportLayout l);  // bodies | spheres
bool from_string(std::string_view word, ExportLayout* out);

// The layout a format writes when none is asked for: lammps writes spheres (a dump of atoms),
// xdmf and gsd write bodies.
ExportLayout default_layout(ExportFormat f);

struct ExportOptions {
  ExportFormat format = ExportFormat::kXdmf;
  std::optional<ExportLayout> layout;  // unset: default_layout(format)
  FrameSlice frames;                   // default: every frame
  std::filesystem::path output;

  ExportLayout resolved_layout() const { return layout.value_or(default_layout(format)); }
  // False (with the offending field named in *why) for an empty output path.
  bool IsValid(std::string* why) const;
};

}  // namespace rodflow::exporting
