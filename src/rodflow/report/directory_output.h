// A directory written as a whole (docs/report.md: a report directory is replaced only by
// a complete one): files go into a temporary sibling ".<name>.tmp-<random>"; commit() moves an
// existing <name> aside, renames the temporary into place and removes the old one. Without
// commit (an exception, an early return) the destructor removes the temporary, and the parent
// directories it had to create, and an existing directory at the final path is left untouched.
// The two renames are each atomic on POSIX; between them the final path is briefly absent.
#pragma once
#include <filesystem>
#include <string>

namespace rodflow::report {

class DirectoryOutput {
 public:
  explicit DirectoryOutput(std::filesystem::path final_path);
  ~DirectoryOutput();
  DirectoryOutput(const DirectoryOutput&) = delete;
  DirectoryOutput& operator=(const DirectoryOutput&) = delete;

  // Where to write now.
  const std::filesystem::path& path() const { return temporary_; }
  const std::filesystem::path& final_path() const { return final_; }
  // message with the temporary directory's path replaced by the final one (errors of writes
  // into path() name the user's output).
  std::string in_user_terms(std::string message) const;
  // Throws DataError naming the final path when a rename fails (the old directory is restored).
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path temporary_;
  std::filesystem::path created_;  // outermost parent created here; "" when the parent existed
  bool committed_ = false;
};

}  // namespace rodflow::report
