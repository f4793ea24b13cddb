#include "rodflow/report/directory_output.h"

#include <random>
#include <string>

#include "rodflow/common/error.h"

namespace rodflow::report {
namespace fs = std::filesystem;

namespace {
fs::path sibling(const fs::path& final_path, const std::string& tag) {
  std::random_device rd;
  return final_path.parent_path() / ("." + final_path.filename().string() + "." + tag + "-" + std::to_string(rd()) +
                                     std::to_string(rd()));
}
}  // namespace

DirectoryOutput::DirectoryOutput(fs::path final_path) : final_(std::move(final_path)) {
  if (final_.filename().empty() && final_.has_parent_path()) final_ = final_.parent_path();  // "reports/x/"
  const fs::path parent = final_.parent_path();
  for (fs::path p = parent; !p.empty() && !fs::exists(p); p = p.parent_path()) {
    created_ = p;
    if (p == p.parent_path()) break;
  }
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  temporary_ = sibling(final_, "tmp");
  if (!ec) fs::create_directories(temporary_, ec);
  if (ec) {
    const std::string reason = ec.message();  // before the clean-up below reuses ec
    if (!created_.empty()) fs::remove_all(created_, ec);
    throw DataError(final_.string() + ": cannot create the output directory: " + reason);
  }
}

DirectoryOutput::~DirectoryOutput() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temporary_, ec);
  if (!created_.empty()) fs::remove_all(created_, ec);
}

void DirectoryOutput::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(final_)) {
    old = sibling(final_, "old");
    fs::rename(final_, old, ec);
    if (ec) throw DataError(final_.string() + ": cannot move the existing directory aside: " + ec.message());
  }
  fs::rename(temporary_, final_, ec);
  if (ec) {
    std::error_code back;
    if (!old.empty()) fs::rename(old, final_, back);
    throw DataError(final_.string() + ": cannot rename the new directory into place: " + ec.message());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

std::string DirectoryOutput::in_user_terms(std::string message) const {
  const std::string from = temporary_.string(), to = final_.string();
  for (auto at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size()))
    message.replace(at, from.size(), to);
  return message;
}

}  // namespace rodflow::report
