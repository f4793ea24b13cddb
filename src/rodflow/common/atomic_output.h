// Atomic outputs: a file is written under a temporary name in the same directory and renamed
// over the final path only when commit() is called. If the object is destroyed without commit
// (an exception, an early return), the temporary is removed and any existing file at the final
// path is left untouched.
// A process killed with SIGKILL cannot remove its temporary: temporaries are named
// <final>.tmp.<host>.<pid>.<random>, and a new AtomicOutput for the same final path removes those
// of this host whose process no longer exists (those of live processes and other hosts stay).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace rodflow {

class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path final_path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  // Where to write now.
  const std::filesystem::path& temporary_path() const { return temporary_; }
  const std::filesystem::path& final_path() const { return final_; }
  // Renames the temporary over the final path (creating parent directories as needed).
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

// Removes the temporaries of final_path left by dead processes of this host; returns them.
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& final_path);

// Writes text to path atomically.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace rodflow
