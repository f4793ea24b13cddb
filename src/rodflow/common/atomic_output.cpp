#include "rodflow/common/atomic_output.h"

#include <unistd.h>

#include <fstream>
#include <random>

#include "rodflow/common/error.h"

namespace rodflow {

namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(fs::path final_path) : final_(std::move(final_path)) {
  fs::path dir = final_.parent_path();
  if (!dir.empty() && !fs::exists(dir)) fs::create_directories(dir);
  std::random_device rd;
  temporary_ = final_;
  temporary_ += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(rd() % 1000000);
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
}

void AtomicOutput::commit() {
  std::error_code ec;
  fs::rename(temporary_, final_, ec);
  if (ec) throw DataError(final_.string() + ": cannot rename temporary output into place: " + ec.message());
  committed_ = true;
}

void write_text_atomically(const fs::path& path, const std::string& text) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temporary_path(), std::ios::binary);
    if (!f) throw DataError(path.string() + ": cannot open for writing");
    f << text;
    f.flush();
    if (!f) throw DataError(path.string() + ": write failed");
  }
  out.commit();
}

}  // namespace rodflow
