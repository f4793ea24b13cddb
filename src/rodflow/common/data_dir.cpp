// Shipped-data lookup (see data_dir.h, docs/install.md "Data lookup").
#include "rodflow/common/data_dir.h"

#include <cstdlib>
#include <system_error>

#include "rodflow/common/error.h"

namespace rodflow {

namespace fs = std::filesystem;

namespace {

bool directory_exists(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// <exe>/../share/rodflow: P/bin/rodflow -> P/share/rodflow, <build>/tools/rodflow -> <build>/share/rodflow.
fs::path installed_share(const fs::path& executable) {
  return executable.parent_path().parent_path() / "share" / "rodflow";
}

}  // namespace

std::optional<fs::path> datasets_in(const fs::path& dir) {
  if (directory_exists(dir / "datasets")) return dir / "datasets";
  if (directory_exists(dir / "campaigns")) return dir;
  return std::nullopt;
}

fs::path find_data_directory(const DataSearch& search) {
  if (search.given) {
    if (auto d = datasets_in(*search.given)) return *d;
    throw DataError(search.given_source + "=" + search.given->string() +
                    ": no shipped data there (expected a datasets directory holding campaigns/, or a "
                    "directory holding datasets/)");
  }
  std::string searched;
  if (search.executable) {
    const fs::path share = installed_share(*search.executable);
    if (auto d = datasets_in(share)) return *d;
    searched = share.string();
  } else {
    searched = "(the executable's path could not be read)";
  }
  throw DataError("no shipped data found: RODFLOW_DATA is unset and " + searched +
                  " holds no datasets/; set RODFLOW_DATA to the datasets directory (see docs/install.md)");
}

std::optional<fs::path> executable_path() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return std::nullopt;
  return exe;
}

fs::path data_directory(const fs::path& given) {
  DataSearch search;
  if (!given.empty()) {
    search.given = given;
    search.given_source = "--data";
  } else if (const char* env = std::getenv("RODFLOW_DATA"); env && *env) {
    search.given = fs::path(env);
    search.given_source = "RODFLOW_DATA";
  }
  search.executable = executable_path();
  // Links resolved: the build tree's share/rodflow/datasets names the source datasets it links to.
  std::error_code ec;
  const fs::path found = find_data_directory(search);
  const fs::path resolved = fs::canonical(found, ec);
  return ec ? found : resolved;
}

}  // namespace rodflow
