// The work directory of a benchmark (scenes, trajectories, engine logs): a directory the user
// named (created when missing, always kept), or a fresh temporary one under the system's
// temporary directory, removed when the object goes out of scope unless it is to be kept.
#pragma once
#include <filesystem>
#include <string>

namespace rodflow::bench {

class WorkDirectory {
 public:
  // given empty: a temporary "<prefix>-<random>" directory. Throws DataError when none can be made.
  WorkDirectory(const std::filesystem::path& given, const std::string& prefix, bool keep_temporary);
  ~WorkDirectory();
  WorkDirectory(const WorkDirectory&) = delete;
  WorkDirectory& operator=(const WorkDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  bool temporary() const { return temporary_; }
  bool kept() const { return !remove_; }  // still there after this object is gone

 private:
  std::filesystem::path path_;
  bool temporary_ = false;
  bool remove_ = false;
};

}  // namespace rodflow::bench
