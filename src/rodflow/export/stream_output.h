// A stdio stream on an atomic output's temporary file for the exports that write as they go
// (lammps_export.cpp, gsd_export.cpp): every failed write or close is a DataError naming the
// user's output path and the errno text.
#pragma once
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "rodflow/common/atomic_output.h"

namespace rodflow::exporting {

class StreamOutput {
 public:
  // Opens out.temporary_path() for binary writing.
  explicit StreamOutput(const AtomicOutput& out);
  ~StreamOutput();
  StreamOutput(const StreamOutput&) = delete;
  StreamOutput& operator=(const StreamOutput&) = delete;

  void write(const void* data, std::size_t bytes);
  void text(const std::string& s) { write(s.data(), s.size()); }
  // The current offset, and moving to an absolute one (to rewrite a header).
  std::uint64_t tell();
  void seek(std::uint64_t offset);
  // Flushes and closes; the AtomicOutput may then be committed.
  void close();

 private:
  [[noreturn]] void fail(const std::string& what) const;
  std::string name_;
  std::FILE* file_ = nullptr;
};

}  // namespace rodflow::exporting
