// StreamOutput (stream_output.h).
#include "rodflow/export/stream_output.h"

#include <cerrno>
#include <cstring>

#include "rodflow/common/error.h"

namespace rodflow::exporting {

StreamOutput::StreamOutput(const AtomicOutput& out) : name_(out.final_path().string()) {
  file_ = std::fopen(out.temporary_path().c_str(), "wb");
  if (!file_) fail("cannot open for writing");
}

StreamOutput::~StreamOutput() {
  if (file_) std::fclose(file_);
}

void StreamOutput::fail(const std::string& what) const {
  throw DataError(name_ + ": " + what + " (" + std::strerror(errno) + ")");
}

void StreamOutput::write(const void* data, std::size_t bytes) {
  if (bytes && std::fwrite(data, 1, bytes, file_) != bytes) fail("write failed");
}

std::uint64_t StreamOutput::tell() {
  const long offset = std::ftell(file_);
  if (offset < 0) fail("ftell failed");
  return static_cast<std::uint64_t>(offset);
}

void StreamOutput::seek(std::uint64_t offset) {
  if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0) fail("seek failed");
}

void StreamOutput::close() {
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fflush(f) != 0 || std::ferror(f)) {
    std::fclose(f);
    fail("write failed");
  }
  if (std::fclose(f) != 0) fail("close failed");
}

}  // namespace rodflow::exporting
