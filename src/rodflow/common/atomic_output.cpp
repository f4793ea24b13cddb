#include "rodflow/common/atomic_output.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <random>

#include "rodflow/common/error.h"

namespace rodflow {

namespace fs = std::filesystem;

namespace {

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0 || buf[0] == 0) return "host";
  std::string h(buf);
  for (char& c : h)
    if (c == '.' || c == '/') c = '_';  // the name's fields are separated by dots
  return h;
}

}  // namespace

std::vector<fs::path> remove_stale_temporaries(const fs::path& final_path) {
  std::vector<fs::path> removed;
  const fs::path dir = final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
  const std::string prefix = final_path.filename().string() + ".tmp." + host_name() + ".";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    // <prefix><pid>.<random>: the process must be gone (kill(pid, 0) fails with ESRCH).
    const std::string rest = name.substr(prefix.size());
    const std::size_t dot = rest.find('.');
    if (dot == 0 || dot > 9 || dot == std::string::npos || rest.find_first_not_of("0123456789") != dot) continue;
    const long pid = std::stol(rest.substr(0, dot));
    if (pid <= 0 || pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code rm;
    if (fs::remove(it->path(), rm)) removed.push_back(it->path());
  }
  return removed;
}

AtomicOutput::AtomicOutput(fs::path final_path) : final_(std::move(final_path)) {
  fs::path dir = final_.parent_path();
  if (!dir.empty() && !fs::exists(dir)) fs::create_directories(dir);
  remove_stale_temporaries(final_);
  std::random_device rd;
  temporary_ = final_;
  temporary_ += ".tmp." + host_name() + "." + std::to_string(::getpid()) + "." + std::to_string(rd() % 1000000);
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
