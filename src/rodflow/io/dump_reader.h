// DumpReader: a streaming parser of LAMMPS/LIGGGHTS `dump custom` text files (plain or gzip),
// one frame at a time. A frame is
//   ITEM: TIMESTEP / ITEM: NUMBER OF ATOMS / ITEM: BOX BOUNDS <flags> (3 lines lo hi) /
//   ITEM: ATOMS <labels> followed by one row per atom.
// Columns are found by label, in any order (as LAMMPS's reader_native does): id, type,
// mol | id_multisphere, x|xu|xs|xsu (and y.., z..), ix iy iz, vx vy vz, omegax omegay omegaz,
// fx fy fz, radius, mass; other columns are skipped. Scaled coordinates are converted with the
// box; unwrapped ones (xu, xsu) are flagged so that image flags are not applied twice. Rows may
// come in any order. ITEM blocks it does not know (UNITS, TIME, anything else) are skipped.
// Triclinic boxes (BOX BOUNDS xy xz yz) are refused.
//
// Errors: DataError with one line "FILE:LINE: what is wrong" (missing column, non-numeric or
// non-finite field, wrong field count, rows disagreeing with NUMBER OF ATOMS, not a dump).
// A frame cut off by the end of the file is dropped with a warning (truncated last frame).
// An atom count larger than the rest of the file could hold is refused before allocating for it
// (an error in the first frame, a truncated last frame after complete ones).
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rodflow/io/line_reader.h"

namespace rodflow::io {

// Receives warnings (one line each, no trailing newline).
using WarningSink = std::function<void(const std::string&)>;

// One frame as a structure of arrays, row order as in the file. Vectors of 3 are x,y,z-interleaved.
struct DumpFrame {
  std::string file;
  std::int64_t line = 0;        // line of "ITEM: TIMESTEP"
  std::int64_t atoms_line = 0;  // line of "ITEM: ATOMS ..."; row i is on line atoms_line + 1 + i
  std::int64_t step = 0;
  std::array<double, 3> lo{}, hi{};
  std::array<std::string, 3> boundary_flags{"ff", "ff", "ff"};  // e.g. "pp", "ff", "fm"

  bool has_mol = false;
  std::array<bool, 3> has_image{false, false, false};
  std::array<bool, 3> unwrapped{false, false, false};  // xu / xsu: coordinates already unwrapped
  bool has_velocity = false;
  bool has_omega = false;
  bool has_force = false;
  bool has_radius = false;
  bool has_mass = false;

  std::vector<std::int64_t> id;
  std::vector<std::int32_t> type;
  std::vector<std::int64_t> mol;      // when has_mol
  std::vector<double> x;              // 3 per atom (scaled coordinates already converted)
  std::vector<std::int32_t> image;    // 3 per atom, 0 where the column is absent
  std::vector<double> v, omega, f;    // 3 per atom when present
  std::vector<double> radius, mass;   // when present

  std::size_t atoms() const { return id.size(); }
  bool periodic(int axis) const { return boundary_flags[axis] == "pp"; }
  double length(int axis) const { return hi[axis] - lo[axis]; }
  std::int64_t row_line(std::size_t row) const { return atoms_line + 1 + static_cast<std::int64_t>(row); }
  // "FILE:LINE" of a row, for messages.
  std::string where(std::size_t row) const { return file + ":" + std::to_string(row_line(row)); }
};

// The column layout of an ATOMS header (which label goes where); shared by the frames that use it.
struct DumpColumns;

// The rows of one frame as text, taken from the file by DumpReader::next_rows, to be parsed by
// parse_rows (on another thread: the layout is shared, never changed).
struct FrameRows {
  TextBuffer text;                     // the rows, each with its '\n' (the last one may lack it)
  std::size_t lines = 0;               // rows taken: fewer than the frame's atoms when the file ended
  bool last_without_newline = false;   // the file ended inside the last row taken
  std::int64_t end_line = 0;           // line number of the last row taken
  std::shared_ptr<const DumpColumns> columns;
};

// Which columns parse_rows reads. kBodies leaves out what bodies and walls in motion do not need:
// fx fy fz, radius and mass are stepped over, not parsed (a value there that is not a number
// goes unnoticed) and the frame says it has none of them. For an analysis that writes no
// trajectory, after the first frame (which gives the template's diameter and mass).
enum class DumpFields { kAll, kBodies };

// How parse_rows reads the rows. kAuto: the vector row parser where the CPU has it (x86-64 with
// AVX-512 VBMI2; dump_rows.cpp), the portable one for the rows it leaves and everywhere else.
// kPortable: the portable parser only. Both give the same frame bit for bit and the same messages.
enum class RowParser { kAuto, kPortable };
// Whether kAuto takes the vector row parser on this CPU.
bool vector_rows_available();

// Parses the rows taken for frame (sized by next_rows) into it. Returns an empty string when every
// row was read, else the warning that the frame is truncated (it is to be dropped). Throws
// DataError "FILE:LINE: ..." for a bad row, as DumpReader::next does.
std::string parse_rows(const FrameRows& rows, DumpFrame& frame, DumpFields fields = DumpFields::kAll,
                       RowParser parser = RowParser::kAuto);

class DumpReader {
 public:
  DumpReader(const std::filesystem::path& path, WarningSink warn);
  ~DumpReader();
  DumpReader(const DumpReader&) = delete;
  DumpReader& operator=(const DumpReader&) = delete;

  // Reads the next complete frame into frame (buffers reused). Returns false at end of file
  // (a truncated last frame is dropped with a warning). Throws DataError on bad input.
  bool next(DumpFrame& frame);
  // next() in two halves: the header parsed into frame (sized for its atoms) and the rows taken
  // as text, not parsed (parse_rows does that, possibly on another thread). Returns false at end
  // of file; a frame truncated inside its rows comes out with fewer rows (parse_rows tells).
  bool next_rows(DumpFrame& frame, FrameRows& rows);
  // Decompressed bytes consumed so far.
  std::uint64_t bytes() const;
  std::size_t frames_read() const { return frames_; }
  std::size_t frames_dropped() const { return dropped_; }
  const std::string& path() const;

 private:
  // The line reader's block: the header lines are read in blocks this small, a frame's rows
  // straight into its text (LineReader::take_lines), so that the first frame comes without a
  // 1 MB read and copy first.
  static constexpr std::size_t kHeaderBlock = std::size_t{1} << 16;
  bool read_line(std::string_view& line);
  bool read_header(DumpFrame& frame);
  bool rows_fit(const DumpFrame& frame, std::uint64_t natoms, std::int64_t natoms_line);
  void truncated(const DumpFrame* frame, const std::string& what);  // frame: null before its TIMESTEP
  [[noreturn]] void fail(const std::string& what) const;

  LineReader lines_;
  WarningSink warn_;
  std::shared_ptr<const DumpColumns> columns_;
  FrameRows rows_;  // next()'s
  bool pending_ = false;  // the current line of lines_ has not been consumed yet
  std::string_view pending_line_;
  std::size_t frames_ = 0;
  std::size_t dropped_ = 0;
  std::size_t last_atoms_ = 0;  // of the last complete frame, for messages
  std::int64_t last_step_ = 0;
  std::int64_t last_line_ = 0;
};

// The timestep of the first frame of a dump file (reads only its first lines). Throws
// DataError for an unreadable or empty file or one that does not start like a dump.
std::int64_t read_first_timestep(const std::filesystem::path& path);

// True when path reads (plain or gzip) as a dump: its first line that is not blank starts with
// "ITEM:", as read_first_timestep requires. False for anything else (an HDF5 trajectory, a file
// that cannot be read).
bool is_dump_file(const std::filesystem::path& path);

}  // namespace rodflow::io
