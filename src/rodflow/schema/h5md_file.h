// H5MD 1.1 based trajectory files (docs/trajectory-schema.md): writer and streaming reader. The
// codec is split by job: h5md_layout.h (names), h5md_header (time-independent part), h5md_series
// (time series), h5md_writer.cpp and h5md_reader.cpp.
//
// Layout:
//   /h5md                         version [1,1]; author/ (name), creator/ (rodflow, version)
//   /h5md/modules/rodflow         version [major, minor] of this schema; frames_committed
//   /h5md/modules/units           version [1,0], system "rodflow reduced", symbols (reduced_units.h)
//   /particles/clumps/box         dimension 3 (scalar), boundary [3]; origin; edges/{step,time,value (T,3,3)}
//   /particles/clumps/<element>   {step (T), time (T), value (T,N,k)} for position, velocity,
//                                 orientation (w,x,y,z), angular_velocity, image (periodic only);
//                                 every element's step and time are hard links to position's
//   /particles/clumps/{id, species, mass, inertia}   time-independent
//   /templates/<k>                attributes + offsets, radii
//   /walls/<name>                 kind, description, geometry; {position, velocity, force}/{step,time,value}
//   /observables/<name>           {step, time, value (T)}
//   /parameters/scene             numbers and strings as attributes, toml text
//   /parameters/provenance        source, inputs (path, sha256, bytes), command line, version, notes
// Time-dependent values are chunked one frame per chunk, shuffled and gzip-compressed. Every
// dataset with a physical dimension has a `unit` attribute in the reduced units.
//
// Crash safety: each append writes every dataset of the frame, then bumps frames_committed and
// flushes the file. A writer killed at any point leaves a file whose committed frames read back;
// readers take frames = frames_committed.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "rodflow/schema/trajectory.h"

namespace rodflow::schema {

struct WriteOptions {
  int gzip_level = 1;        // 0 disables compression
  std::string display_name;  // the file name errors give (the user's, when writing a temporary); "" = the path
};

// A frame's compressed rows packed ahead of its write (TrajectoryWriter::pack), so that the
// compression can run on other threads than the writer's (io/async_appender.h).
struct PackedFrame {
  std::vector<std::vector<unsigned char>> rows;  // position, velocity, orientation, angular velocity[, image]
  bool packed = false;                           // false: append compresses as usual
};

class TrajectoryWriter {
 public:
  // Creates (or truncates) path and writes the header.
  TrajectoryWriter(const std::filesystem::path& path, const TrajectoryHeader& header, WriteOptions options = {});
  // Opens an existing trajectory to go on appending after its first keep_frames frames (used
  // by restarts); later frames, if any, are overwritten. Checks the header is compatible.
  static TrajectoryWriter reopen(const std::filesystem::path& path, std::size_t keep_frames);
  ~TrajectoryWriter();
  TrajectoryWriter(TrajectoryWriter&&) noexcept;
  TrajectoryWriter& operator=(TrajectoryWriter&&) noexcept;

  // Validates, writes and flushes one frame.
  void append(const Frame& frame);
  // The same with its compressed rows packed by pack() with gzip_level() (not packed: as append).
  void append(const Frame& frame, const PackedFrame& packed);
  // The gzip level of the frames' arrays (0: uncompressed, or not known after reopen).
  int gzip_level() const;
  // Packs the compressed rows of frame as append stores them with that level (none for 0).
  // Thread-safe: no HDF5 call, the writer is not needed.
  static void pack(const Frame& frame, int gzip, PackedFrame& out);
  std::size_t frames() const;
  const TrajectoryHeader& header() const;
  // Rewrites /parameters/provenance (for what is known only after the last frame, such as an
  // importer's checks and input hashes) and flushes.
  void update_provenance(const Provenance& provenance);
  // Flushes and closes; called by the destructor too.
  void close();

 private:
  struct Impl;
  explicit TrajectoryWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct SchemaVersion {
  int major = 0;
  int minor = 0;
};

class TrajectoryReader {
 public:
  // Opens and checks the file: H5MD root, rodflow module, schema major version (files of schema
  // 1.0 read as well). An H5MD file without the rodflow module (another program's) is read
  // through h5md_foreign.h when it carries what rodflow needs, else refused naming what is
  // missing; its version() is 0.0.
  explicit TrajectoryReader(const std::filesystem::path& path);
  ~TrajectoryReader();
  TrajectoryReader(TrajectoryReader&&) noexcept;
  TrajectoryReader& operator=(TrajectoryReader&&) noexcept;

  const TrajectoryHeader& header() const;
  SchemaVersion version() const;
  std::size_t frames() const;
  const std::vector<double>& times() const;
  const std::vector<std::int64_t>& steps() const;
  // Reads frame i (0-based) into frame (buffers are reused).
  void read(std::size_t i, Frame& frame) const;
  Frame read(std::size_t i) const;
  // Streams frames [first, last) one at a time.
  void for_each(std::size_t first, std::size_t last, const std::function<void(const Frame&)>& visit) const;
  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rodflow::schema
