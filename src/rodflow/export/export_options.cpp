// Words of the export enums and the option check (export_options.h).
#include "rodflow/export/export_options.h"

namespace rodflow::exporting {

std::string to_string(ExportFormat f) {
  switch (f) {
    case ExportFormat::kXdmf: return "xdmf";
    case ExportFormat::kGsd: return "gsd";
    case ExportFormat::kLammps: return "lammps";
  }
  return "?";
}

bool from_string(std::string_view word, ExportFormat* out) {
  for (ExportFormat f : {ExportFormat::kXdmf, ExportFormat::kGsd, ExportFormat::kLammps})
    if (word == to_string(f)) {
      *out = f;
      return true;
    }
  return false;
}

std::string to_string(ExportLayout l) { return l == ExportLayout::kBodies ? "bodies" : "spheres"; }

bool from_string(std::string_view word, ExportLayout* out) {
  for (ExportLayout l : {ExportLayout::kBodies, ExportLayout::kSpheres})
    if (word == to_string(l)) {
      *out = l;
      return true;
    }
  return false;
}

ExportLayout default_layout(ExportFormat f) {
  return f == ExportFormat::kLammps ? ExportLayout::kSpheres : ExportLayout::kBodies;
}

bool ExportOptions::IsValid(std::string* why) const {
  if (output.empty()) {
    if (why) *why = "output: no output path given (-o)";
    return false;
  }
  if (output.filename().empty() || output.filename() == "." || output.filename() == "..") {
    if (why) *why = "output: " + output.string() + " names a directory, not a file";
    return false;
  }
  return true;
}

}  // namespace rodflow::exporting
