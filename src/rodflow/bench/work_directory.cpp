// The work directory of a benchmark (see work_directory.h).
#include "rodflow/bench/work_directory.h"

#include <random>

#include "rodflow/common/error.h"

namespace rodflow::bench {

namespace fs = std::filesystem;

WorkDirectory::WorkDirectory(const fs::path& given, const std::string& prefix, bool keep_temporary) {
  if (!given.empty()) {
    fs::create_directories(given);
    path_ = fs::absolute(given);
    return;
  }
  temporary_ = true;
  std::random_device rd;
  for (int attempt = 0; attempt < 100 && path_.empty(); ++attempt) {
    const fs::path p = fs::temp_directory_path() / (prefix + "-" + std::to_string(rd() % 1000000000u));
    if (fs::create_directory(p)) path_ = p;
  }
  if (path_.empty()) throw DataError(prefix + ": cannot create a work directory in " + fs::temp_directory_path().string());
  remove_ = !keep_temporary;
}

WorkDirectory::~WorkDirectory() {
  std::error_code ec;
  if (remove_) fs::remove_all(path_, ec);
}

}  // namespace rodflow::bench
