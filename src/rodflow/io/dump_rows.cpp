// parse_rows (dump_reader.h): the rows of one frame, taken as text by DumpReader::next_rows,
// parsed field by field (dump_fields.h) into the frame's arrays by the column layout
// (dump_columns.h). Runs on the import's worker threads: it reads the shared layout only.
#include <array>
#include <string>
#include <string_view>

#include "rodflow/common/error.h"
#include "rodflow/io/dump_columns.h"
#include "rodflow/io/dump_fields.h"
#include "rodflow/io/dump_reader.h"

namespace rodflow::io {

using namespace dump_fields;
using Slot = ColumnSlot;

namespace {

// A number into its column of the frame (scaled coordinates converted with the box).
inline void store_double(DumpFrame& frame, Slot s, std::size_t row, double value, const std::array<double, 3>& scale,
                         const std::array<double, 3>& offset) {
  const int k = static_cast<int>(s);
  if (s <= Slot::kZ) {
    const int a = k - static_cast<int>(Slot::kX);
    frame.x[3 * row + a] = offset[a] + scale[a] * value;
  } else if (s <= Slot::kVz) {
    frame.v[3 * row + (k - static_cast<int>(Slot::kVx))] = value;
  } else if (s <= Slot::kOz) {
    frame.omega[3 * row + (k - static_cast<int>(Slot::kOx))] = value;
  } else if (s <= Slot::kFz) {
    frame.f[3 * row + (k - static_cast<int>(Slot::kFx))] = value;
  } else if (s == Slot::kRadius) {
    frame.radius[row] = value;
  } else {
    frame.mass[row] = value;
  }
}

// "FILE:LINE: warning: the last frame (...) is truncated (WHAT): dropped".
std::string truncation_warning(const DumpFrame& frame, std::int64_t line, const std::string& what) {
  return frame.file + ":" + std::to_string(line) + ": warning: the last frame (timestep " + std::to_string(frame.step) +
         ", line " + std::to_string(frame.line) + ") is truncated (" + what + "): dropped";
}

}  // namespace

std::string parse_rows(const FrameRows& rows, DumpFrame& frame, DumpFields fields) {
  const DumpColumns& c = *rows.columns;
  const std::size_t ncol = c.slots.size();
  const bool bodies = fields == DumpFields::kBodies;
  const Slot* slots = bodies ? c.body_slots.data() : c.slots.data();
  if (bodies) frame.has_force = frame.has_radius = frame.has_mass = false;
  const std::size_t n = frame.id.size();
  std::array<double, 3> scale{}, offset{};
  for (int a = 0; a < 3; ++a) {
    scale[a] = c.scaled[a] ? frame.hi[a] - frame.lo[a] : 1.0;
    offset[a] = c.scaled[a] ? frame.lo[a] : 0.0;
  }
  const char* text = rows.text.data();
  const char* text_end = text + rows.text.size();
  std::int64_t line_number = frame.atoms_line;
  auto fail = [&](const std::string& what) {
    throw DataError(frame.file + ":" + std::to_string(line_number) + ": " + what);
  };
  for (std::size_t row = 0; row < rows.lines; ++row) {
    ++line_number;
    const char* p = text;
    const char* nl = static_cast<const char*>(std::memchr(text, '\n', static_cast<std::size_t>(text_end - text)));
    const char* e = nl ? nl : text_end;
    text = nl ? nl + 1 : text_end;
    if (nl && e > p && e[-1] == '\r') --e;  // as LineReader::next hands out lines
    const bool cut = row + 1 == rows.lines && rows.last_without_newline;  // the file ends inside this row
    if (std::string_view(p, static_cast<std::size_t>(e - p)).starts_with("ITEM:"))
      fail("atom count disagrees with the rows: NUMBER OF ATOMS is " + std::to_string(n) + " but the ATOMS block has " +
           std::to_string(row) + " rows");
    for (std::size_t col = 0; col < ncol; ++col) {
      while (p < e && is_blank(*p)) ++p;
      if (p == e) {
        if (cut) return truncation_warning(frame, line_number, "the last row is cut short");
        fail("row has " + std::to_string(col) + " fields, the ATOMS header names " + std::to_string(ncol));
      }
      const Slot s = slots[col];
      double value = 0.0;
      const char* fast = nullptr;
      switch (s) {
        case Slot::kSkip:
          break;
        case Slot::kId:
          fast = scan_int(p, e, frame.id[row]);
          break;
        case Slot::kType:
          fast = scan_int(p, e, frame.type[row]);
          break;
        case Slot::kMol:
          fast = scan_int(p, e, frame.mol[row]);
          break;
        case Slot::kIx:
        case Slot::kIy:
        case Slot::kIz:
          fast = scan_int(p, e, frame.image[3 * row + (static_cast<int>(s) - static_cast<int>(Slot::kIx))]);
          break;
        default:
          fast = scan_decimal(p, e, value);
          if (fast) store_double(frame, s, row, value, scale, offset);
      }
      if (fast) {
        p = fast;
        continue;
      }
      const char* q = p;
      while (q < e && !is_blank(*q)) ++q;
      bool ok = true;
      switch (s) {
        case Slot::kSkip:
          break;
        case Slot::kId:
          ok = parse_int(p, q, frame.id[row]);
          break;
        case Slot::kType:
          ok = parse_int(p, q, frame.type[row]);
          break;
        case Slot::kMol:
          ok = parse_int(p, q, frame.mol[row]);
          break;
        case Slot::kIx:
        case Slot::kIy:
        case Slot::kIz:
          ok = parse_int(p, q, frame.image[3 * row + (static_cast<int>(s) - static_cast<int>(Slot::kIx))]);
          break;
        default: {
          ok = parse_double(p, q, value);
          if (ok && !std::isfinite(value))
            fail("field " + std::to_string(col + 1) + " (" + c.labels[col] + ") is " + std::string(p, q) +
                 ": not a finite number");
          store_double(frame, s, row, value, scale, offset);
        }
      }
      if (!ok) {
        if (q == e && cut) return truncation_warning(frame, line_number, "the last row is cut short");
        fail("field " + std::to_string(col + 1) + " (" + c.labels[col] + ") '" + std::string(p, q).substr(0, 40) +
             "' is not a number of the expected kind");
      }
      p = q;
    }
    while (p < e && is_blank(*p)) ++p;
    if (p != e) fail("row has more fields than the " + std::to_string(ncol) + " the ATOMS header names");
  }
  if (rows.lines < n)
    return truncation_warning(frame, rows.end_line, std::to_string(rows.lines) + " of " + std::to_string(n) + " rows");
  return "";
}

}  // namespace rodflow::io
