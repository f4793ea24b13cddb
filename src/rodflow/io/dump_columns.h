// The column layout of a LIGGGHTS dump's ATOMS header (dump_reader.h): which frame array
// each column is stored in. Internal to the dump reader: made by DumpReader::read_header
// (dump_reader.cpp), read by parse_rows (dump_rows.cpp), shared by the frames of one layout.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rodflow::io {

// What one ATOMS column is stored as.
enum class ColumnSlot : std::uint8_t {
  kSkip, kId, kType, kMol,
  kX, kY, kZ, kIx, kIy, kIz,
  kVx, kVy, kVz, kOx, kOy, kOz, kFx, kFy, kFz,
  kRadius, kMass,
};

// The column layout of an ATOMS header: where each label goes.
struct DumpColumns {
  std::string header;  // the labels as written, to reuse the layout across frames
  std::vector<ColumnSlot> slots;
  std::vector<ColumnSlot> body_slots;  // slots with fx fy fz, radius and mass skipped (DumpFields::kBodies)
  std::vector<std::string> labels;
  std::array<bool, 3> scaled{false, false, false};
  std::array<bool, 3> unwrapped{false, false, false};
};

}  // namespace rodflow::io
