// The LIGGGHTS/LAMMPS dump import (`rodflow import liggghts`): dump files -> one rodflow
// trajectory (docs/trajectory-schema.md), streamed frame by frame (the whole dump is never in memory).
//
// - Several files at once, each with one or many frames (or a quoted wildcard pattern that rodflow
//   expands itself, expand_inputs). Files are taken in the order of their
//   first timestep (so `dump.*.txt` sets come in numeric order whatever the shell's sort), ties
//   in command-line order. A repeated timestep keeps the later frame, with a warning; when the
//   timestep goes back (a restarted run appending to its dump, overlapping files), the later
//   frames replace the ones written from that timestep on (the output is reopened there), with
//   a warning. A truncated last frame of a file is dropped with a warning.
// - Bodies from clump_builder.h; the template from geometry::make_clump_template with R from
//   the scene's aspect_ratio, else from the first frame's mean sphere spacing s,
//   R = 1 + (n-1) s rounded to 0.001. Mass and inertia are the template's exact values
//   (LIGGGHTS's Monte Carlo mass from the mass column goes to the provenance notes).
// - Boundary per axis from the BOX BOUNDS flags (pp -> periodic); scene number sidewalls = 1
//   when y is not periodic. time = step * dt with --dt (or the scene's [run] dt), else step.
// - Units (dump_units.h): a reduced dump's grain spheres must have d = 1; an SI dump (--units si)
//   is converted frame by frame with --diameter, --gravity and the sphere mass (--density, else
//   the mass column), --dt is then in seconds, and the scale goes to the file's units module and
//   the provenance notes. A dump whose spheres are far from d = 1 without --units si is refused,
//   saying which diameter it has and which options would read it.
// - The output is written to a temporary name and renamed at the end: a failed import leaves
//   no file and an existing file at the output path untouched.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/io/clump_builder.h"
#include "rodflow/io/dump_reader.h"
#include "rodflow/io/dump_units.h"
#include "rodflow/io/frame_order.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::io {

struct ImportOptions {
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path output;  // empty: parse and build the bodies only, write nothing (benchmarks)
  std::optional<double> dt;  // in the dump's units: reduced, or seconds with units = kSi
  std::optional<std::filesystem::path> scene;
  DumpUnits units = DumpUnits::kReduced;
  std::optional<double> diameter;  // kSi: the grain sphere diameter, m (required)
  std::optional<double> gravity;   // kSi: m/s^2 (default kStandardGravity)
  std::optional<double> density;   // kSi: grain density, kg/m^3 (default: the mass from the dump's mass column)
  std::string author;              // the file's H5MD author (empty: schema::author_from_environment())
  ClumpOptions clumps;
  schema::WriteOptions write;
  std::string command_line;  // for the provenance
  WarningSink warn;          // warnings and notices, one line each; empty: standard error
  int threads = 0;           // workers parsing frames and building their bodies (0: the machine's
                             // cores; without an output one fewer, as this thread parses too)
  // kBodies (only without an output: an analysis in memory): after the first frame, the walls'
  // forces and the spheres' radii and masses are not parsed (dump_reader.h), nor kept.
  DumpFields fields = DumpFields::kAll;
  FrameSink* sink = nullptr;  // also receives the header and every frame kept (output empty: only it)
  // Called after each frame with the frames parsed and the dump text bytes read so far.
  std::function<void(std::size_t frames, std::uint64_t bytes)> progress;
  bool IsValid(std::string* why) const;
};

// What ImportOptions::warn stands for: warn itself, or each line to standard error when empty.
WarningSink warnings_or_stderr(const WarningSink& warn);

struct ImportSummary {
  std::size_t frames = 0;         // in the trajectory
  std::size_t frames_parsed = 0;  // read from the dumps (repeated timesteps included)
  std::size_t bodies = 0;
  int spheres_per_clump = 1;
  double aspect_ratio = 1.0;
  double template_mass = 1.0;
  std::optional<double> mass_column;  // LIGGGHTS's value (Monte Carlo), when the dump has it
  std::string membership;
  std::vector<std::string> walls;  // names
  double worst_rigidity = 0.0;     // d
  double rigidity_tolerance = 0.0;
  double worst_omega_disagreement = 0.0;
  std::size_t duplicates = 0;       // frames replaced by a later one with the same timestep
  std::size_t dropped = 0;          // truncated frames
  std::int64_t first_step = 0, last_step = 0;
  std::uint64_t text_bytes = 0;     // decompressed dump text parsed
  std::uint64_t file_bytes = 0;     // on disk
  double seconds = 0.0;
  std::vector<std::string> notes;   // as written to the provenance
  DumpUnits units = DumpUnits::kReduced;
  schema::PhysicalScale scale;      // kSi: the SI size of d, sqrt(d/g) and m (0 when unknown)

  double megabytes_per_second() const { return seconds > 0 ? text_bytes / seconds / 1e6 : 0.0; }
  std::string one_line() const;
};

// Runs the import. Throws DataError "FILE:LINE: ..." for bad input, UsageError for bad options.
ImportSummary import_liggghts(const ImportOptions& options);

// The files of pattern's folder whose names match its last component (shell wildcards *, ? and
// [...], fnmatch(3)), in name order; none when the folder cannot be read.
std::vector<std::filesystem::path> match_files(const std::filesystem::path& pattern);

// The command line's dump inputs: an existing file is kept; a name that is not a file and holds a
// wildcard in its last component (`run/dump.cs.*.txt`, quoted so that the shell leaves it alone)
// is replaced by the files it matches (match_files). Throws DataError naming a pattern that
// matches nothing.
std::vector<std::filesystem::path> expand_inputs(const std::vector<std::filesystem::path>& inputs);

// The inputs in import order: by first timestep, ties in the given order.
std::vector<std::filesystem::path> order_by_first_timestep(const std::vector<std::filesystem::path>& inputs);

}  // namespace rodflow::io
