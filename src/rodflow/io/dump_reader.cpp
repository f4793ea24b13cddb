#include "rodflow/io/dump_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "rodflow/common/error.h"
#include "rodflow/io/dump_columns.h"
#include "rodflow/io/dump_fields.h"

namespace rodflow::io {
namespace {

using namespace dump_fields;
using Slot = ColumnSlot;

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_blank(s[i])) ++i;
    const std::size_t j = i;
    while (i < s.size() && !is_blank(s[i])) ++i;
    if (i > j) out.push_back(s.substr(j, i - j));
  }
  return out;
}

struct Labels {
  std::vector<std::string_view> names;
  int find(std::string_view name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace

DumpReader::DumpReader(const std::filesystem::path& path, WarningSink warn)
    : lines_(path, kHeaderBlock), warn_(std::move(warn)), columns_(std::make_shared<DumpColumns>()) {}

DumpReader::~DumpReader() = default;

std::uint64_t DumpReader::bytes() const { return lines_.bytes(); }
const std::string& DumpReader::path() const { return lines_.path(); }

void DumpReader::fail(const std::string& what) const {
  throw DataError(lines_.path() + ":" + std::to_string(lines_.line_number()) + ": " + what);
}

bool DumpReader::read_line(std::string_view& line) {
  if (pending_) {
    pending_ = false;
    line = pending_line_;
    return true;
  }
  return lines_.next(line);
}

void DumpReader::truncated(const DumpFrame* frame, const std::string& what) {
  ++dropped_;
  const std::string which = frame ? "the last frame (timestep " + std::to_string(frame->step) + ", line " +
                                        std::to_string(frame->line) + ")"
                                  : std::string("the last frame");
  if (warn_)
    warn_(lines_.path() + ":" + std::to_string(lines_.line_number()) + ": warning: " + which + " is truncated (" + what +
          "): dropped");
}

namespace {

// Fills the column layout from the labels after "ITEM: ATOMS". Returns an empty string when
// fine, else what is missing.
std::string layout_columns(const Labels& l, std::vector<Slot>& slots, std::array<bool, 3>& scaled,
                           std::array<bool, 3>& unwrapped) {
  slots.assign(l.names.size(), Slot::kSkip);
  auto take = [&](std::string_view name, Slot s) {
    const int i = l.find(name);
    if (i >= 0 && slots[i] == Slot::kSkip) slots[i] = s;
    return i >= 0;
  };
  if (!take("id", Slot::kId)) return "missing column 'id'";
  if (!take("type", Slot::kType)) return "missing column 'type'";
  if (!take("mol", Slot::kMol)) take("id_multisphere", Slot::kMol);
  const char* axes[3] = {"x", "y", "z"};
  const Slot pos[3] = {Slot::kX, Slot::kY, Slot::kZ};
  for (int a = 0; a < 3; ++a) {
    const std::string base = axes[a];
    // Unwrapped coordinates first (no image flags needed), then wrapped; unscaled first.
    if (take(base + "u", pos[a])) {
      unwrapped[a] = true, scaled[a] = false;
    } else if (take(base + "su", pos[a])) {
      unwrapped[a] = true, scaled[a] = true;
    } else if (take(base, pos[a])) {
      unwrapped[a] = false, scaled[a] = false;
    } else if (take(base + "s", pos[a])) {
      unwrapped[a] = false, scaled[a] = true;
    } else {
      return "missing column '" + base + "' (or " + base + "u, " + base + "s, " + base + "su)";
    }
  }
  take("ix", Slot::kIx), take("iy", Slot::kIy), take("iz", Slot::kIz);
  auto triple = [&](const char* a, const char* b, const char* c, Slot sa) -> std::string {
    const bool ha = l.find(a) >= 0, hb = l.find(b) >= 0, hc = l.find(c) >= 0;
    if (!ha && !hb && !hc) return "";
    if (!ha || !hb || !hc)
      return std::string("missing column '") + (!ha ? a : !hb ? b : c) + "' (the other components are present)";
    take(a, sa), take(b, static_cast<Slot>(static_cast<int>(sa) + 1)), take(c, static_cast<Slot>(static_cast<int>(sa) + 2));
    return "";
  };
  for (const std::string& why : {triple("vx", "vy", "vz", Slot::kVx), triple("omegax", "omegay", "omegaz", Slot::kOx),
                                 triple("fx", "fy", "fz", Slot::kFx)})
    if (!why.empty()) return why;
  take("radius", Slot::kRadius);
  take("mass", Slot::kMass);
  return "";
}

bool has_slot(const std::vector<Slot>& slots, Slot s) {
  for (Slot x : slots)
    if (x == s) return true;
  return false;
}

void size_frame(DumpFrame& f, std::size_t n) {
  f.id.resize(n);
  f.type.resize(n);
  f.mol.resize(f.has_mol ? n : 0);
  f.x.resize(3 * n);
  f.image.assign(3 * n, 0);
  f.v.resize(f.has_velocity ? 3 * n : 0);
  f.omega.resize(f.has_omega ? 3 * n : 0);
  f.f.resize(f.has_force ? 3 * n : 0);
  f.radius.resize(f.has_radius ? n : 0);
  f.mass.resize(f.has_mass ? n : 0);
}

}  // namespace

// Reads the items up to and including "ITEM: ATOMS". Returns false at a clean end of file or
// a truncated header (warned).
bool DumpReader::read_header(DumpFrame& frame) {
  std::string_view line;
  bool seen_timestep = false, seen_box = false;
  std::int64_t natoms = -1;
  std::int64_t natoms_line = 0;
  // A header line always has a newline after it: without one the file was cut short.
  auto need_line = [&](const char* what) {
    if (read_line(line) && lines_.ended_with_newline()) return true;
    truncated(&frame, std::string("end of file inside ") + what);
    return false;
  };
  for (;;) {
    if (!read_line(line)) {
      if (seen_timestep) truncated(&frame, "end of file before ITEM: ATOMS");
      return false;
    }
    if (!lines_.ended_with_newline() && !trim(line).empty()) {
      truncated(seen_timestep ? &frame : nullptr, "end of file inside the frame header");
      return false;
    }
    if (trim(line).empty()) continue;
    if (!line.starts_with("ITEM:")) {
      if (!seen_timestep && frames_ > 0)
        fail("atom count disagrees with the rows: more rows than NUMBER OF ATOMS (" + std::to_string(last_atoms_) +
             ") in the frame of timestep " + std::to_string(last_step_) + " (line " + std::to_string(last_line_) + ")");
      if (!seen_timestep)
        fail("not a LAMMPS dump: expected 'ITEM: TIMESTEP', found '" + std::string(line.substr(0, 60)) + "'");
      fail("unexpected line '" + std::string(line.substr(0, 60)) + "' outside an ITEM block");
    }
    const std::string_view item = trim(line.substr(5));
    if (item == "TIMESTEP") {
      if (seen_timestep) fail("ITEM: TIMESTEP before the ITEM: ATOMS block of the frame at line " + std::to_string(frame.line));
      seen_timestep = true;
      frame.line = lines_.line_number();
      frame.file = lines_.path();
      if (!need_line("ITEM: TIMESTEP")) return false;
      const std::string_view t = trim(line);
      if (!parse_int(t.data(), t.data() + t.size(), frame.step))
        fail("timestep '" + std::string(t.substr(0, 40)) + "' is not an integer");
      continue;
    }
    const bool known = item.starts_with("NUMBER OF ATOMS") || item.starts_with("BOX BOUNDS") || item.starts_with("ATOMS");
    if (!seen_timestep && known) fail("expected 'ITEM: TIMESTEP' before 'ITEM: " + std::string(item) + "'");
    if (item.starts_with("NUMBER OF ATOMS")) {
      if (!need_line("ITEM: NUMBER OF ATOMS")) return false;
      const std::string_view t = trim(line);
      if (!parse_int(t.data(), t.data() + t.size(), natoms) || natoms < 0)
        fail("number of atoms '" + std::string(t.substr(0, 40)) + "' is not a non-negative integer");
      natoms_line = lines_.line_number();
    } else if (item.starts_with("BOX BOUNDS")) {
      const auto flags = split(item.substr(10));
      for (auto fl : flags)
        if (fl == "xy" || fl == "xz" || fl == "yz")
          fail("triclinic box (BOX BOUNDS xy xz yz) is not supported: rodflow needs an orthogonal box");
      for (int a = 0; a < 3; ++a) frame.boundary_flags[a] = a < static_cast<int>(flags.size()) ? std::string(flags[a]) : "ff";
      for (int a = 0; a < 3; ++a) {
        if (!need_line("ITEM: BOX BOUNDS")) return false;
        const auto lohi = split(line);
        if (lohi.size() != 2 || !parse_double(lohi[0].data(), lohi[0].data() + lohi[0].size(), frame.lo[a]) ||
            !parse_double(lohi[1].data(), lohi[1].data() + lohi[1].size(), frame.hi[a]) || !std::isfinite(frame.lo[a]) ||
            !std::isfinite(frame.hi[a]) || !(frame.hi[a] > frame.lo[a]))
          fail("box bounds line '" + std::string(line.substr(0, 60)) + "' is not two finite numbers lo < hi");
      }
      seen_box = true;
    } else if (item.starts_with("ATOMS")) {
      if (natoms < 0) fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
      if (!seen_box) fail("ITEM: ATOMS before ITEM: BOX BOUNDS");
      frame.atoms_line = lines_.line_number();
      const std::string_view labels = trim(item.substr(5));
      if (labels != columns_->header) {  // a new layout; frames in flight keep theirs
        auto fresh = std::make_shared<DumpColumns>();
        Labels l{split(labels)};
        const std::string why = layout_columns(l, fresh->slots, fresh->scaled, fresh->unwrapped);
        if (!why.empty()) {
          columns_ = std::make_shared<DumpColumns>();
          fail(why);
        }
        fresh->body_slots = fresh->slots;
        for (Slot& s : fresh->body_slots)
          if ((s >= Slot::kFx && s <= Slot::kFz) || s == Slot::kRadius || s == Slot::kMass) s = Slot::kSkip;
        fresh->header = std::string(labels);
        fresh->labels.assign(l.names.begin(), l.names.end());
        columns_ = std::move(fresh);
      }
      const DumpColumns& c = *columns_;
      frame.unwrapped = c.unwrapped;
      frame.has_mol = has_slot(c.slots, Slot::kMol);
      frame.has_image = {has_slot(c.slots, Slot::kIx), has_slot(c.slots, Slot::kIy), has_slot(c.slots, Slot::kIz)};
      frame.has_velocity = has_slot(c.slots, Slot::kVx);
      frame.has_omega = has_slot(c.slots, Slot::kOx);
      frame.has_force = has_slot(c.slots, Slot::kFx);
      frame.has_radius = has_slot(c.slots, Slot::kRadius);
      frame.has_mass = has_slot(c.slots, Slot::kMass);
      if (!rows_fit(frame, static_cast<std::uint64_t>(natoms), natoms_line)) return false;
      size_frame(frame, static_cast<std::size_t>(natoms));
      return true;
    } else {
      // An ITEM block this reader does not know: skip its lines up to the next ITEM.
      while (read_line(line)) {
        if (line.starts_with("ITEM:")) {
          pending_ = true;
          pending_line_ = line;
          break;
        }
      }
    }
  }
}

// A row of k fields takes at least 2 k bytes (one character and one blank or newline each), so
// the rest of the file bounds the atom count before anything is allocated for it. A count past
// that bound is refused (DataError at the NUMBER OF ATOMS line) in the first frame, and drops
// the frame as truncated (warned) after complete ones, as a dump cut off while written does.
bool DumpReader::rows_fit(const DumpFrame& frame, std::uint64_t natoms, std::int64_t natoms_line) {
  const std::uint64_t fields = std::max<std::size_t>(1, columns_->slots.size());
  const std::uint64_t remaining = lines_.remaining_bytes_bound();
  if (remaining == UINT64_MAX || natoms <= (remaining / 2 + 1) / fields) return true;
  const std::uint64_t most = (remaining / 2 + 1) / fields;
  const std::string why = "NUMBER OF ATOMS is " + std::to_string(natoms) + " but the rest of the file (" +
                          std::to_string(remaining) + " bytes at most) can hold at most " + std::to_string(most) +
                          " rows of " + std::to_string(fields) + " fields";
  if (frames_ == 0)
    throw DataError(lines_.path() + ":" + std::to_string(natoms_line) + ": " + why + ": truncated or corrupt dump");
  truncated(&frame, why + ", line " + std::to_string(natoms_line));
  return false;
}

bool DumpReader::next_rows(DumpFrame& frame, FrameRows& rows) {
  if (!read_header(frame)) {
    if (frames_ == 0 && dropped_ == 0 && lines_.bytes() == 0) throw DataError(lines_.path() + ":1: empty file");
    if (frames_ == 0 && dropped_ == 0)
      fail("no frame: the file holds no 'ITEM: TIMESTEP'");
    return false;
  }
  rows.text.clear();
  rows.columns = columns_;
  rows.lines = lines_.take_lines(frame.id.size(), rows.text);
  rows.last_without_newline = rows.lines > 0 && !lines_.ended_with_newline();
  rows.end_line = lines_.line_number();
  if (rows.lines == frame.id.size()) {
    ++frames_;
    last_atoms_ = frame.atoms();
    last_step_ = frame.step;
    last_line_ = frame.line;
  }
  return true;
}

bool DumpReader::next(DumpFrame& frame) {
  for (;;) {
    if (!next_rows(frame, rows_)) return false;
    const std::string truncated = parse_rows(rows_, frame);
    if (truncated.empty()) return true;
    ++dropped_;
    if (warn_) warn_(truncated);
    // The file ended inside the frame: nothing follows.
  }
}

bool is_dump_file(const std::filesystem::path& path) {
  try {
    LineReader lines(path, 4096);
    std::string_view line;
    while (lines.next(line) && lines.line_number() < 64)
      if (!trim(line).empty()) return trim(line).starts_with("ITEM:");
  } catch (const DataError&) {
  }
  return false;
}

std::int64_t read_first_timestep(const std::filesystem::path& path) {
  LineReader lines(path, 64 * 1024);
  std::string_view line;
  while (lines.next(line)) {
    if (trim(line) != "ITEM: TIMESTEP") {
      if (!line.starts_with("ITEM:") && !trim(line).empty() && lines.line_number() == 1)
        throw DataError(lines.path() + ":1: not a LAMMPS dump: expected 'ITEM: TIMESTEP', found '" +
                        std::string(line.substr(0, 60)) + "'");
      continue;
    }
    std::int64_t step = 0;
    if (!lines.next(line)) break;
    const std::string_view t = trim(line);
    if (!parse_int(t.data(), t.data() + t.size(), step))
      throw DataError(lines.path() + ":" + std::to_string(lines.line_number()) + ": timestep '" +
                      std::string(t.substr(0, 40)) + "' is not an integer");
    return step;
  }
  if (lines.bytes() == 0) throw DataError(lines.path() + ":1: empty file");
  throw DataError(lines.path() + ":" + std::to_string(lines.line_number()) + ": no complete 'ITEM: TIMESTEP' in the file");
}

}  // namespace rodflow::io
