// Checks on the files a user names on the command line (input_file.h).
#include "rodflow/common/input_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "rodflow/common/error.h"

namespace rodflow {
namespace fs = std::filesystem;

void require_input_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) throw DataError(path.string() + ": " + ec.message());
  if (fs::is_directory(st)) throw DataError(path.string() + ": is a directory, not a file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw DataError(path.string() + ": " + std::strerror(errno));
  ::close(fd);
}

std::string read_input_file(const fs::path& path) {
  require_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string() + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw DataError(path.string() + ": read failed");
  return text.str();
}

void prepare_output_directory(const fs::path& output, const std::function<void(const std::string&)>& notice) {
  const fs::path dir = output.parent_path();
  if (dir.empty()) return;
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::is_directory(st)) return;
  if (fs::exists(st)) throw DataError(dir.string() + ": not a directory (the folder of output " + output.string() + ")");
  fs::create_directories(dir, ec);
  if (ec) throw DataError(dir.string() + ": cannot create directory for output " + output.string() + ": " + ec.message());
  if (notice) notice("created directory " + dir.string() + " for " + output.string());
}

}  // namespace rodflow
