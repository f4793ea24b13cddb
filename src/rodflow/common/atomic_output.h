// Atomic outputs: a file is written under a temporary name in the same directory and renamed
// over the final path only when commit() is called. If the object is destroyed without commit
// (an exception, an early return), the temporary is removed and any existing file at the final
// path is left untouched.
// A process killed with SIGKILL cannot remove its temporary: temporaries are named
// <final>.tmp.<host>.<pid>.<random>, and a new AtomicOutput for the same final path removes those
// of this host whose process no longer exists (those of live processes and other hosts stay).
// One writer per output: an AtomicOutput holds an OutputLock on its final path while it lives
// (an advisory flock on <final>.lock, beside the output, holding the writer's pid and host), and
// a second process asking for the same output is refused with a DataError naming the first.
// The kernel drops the lock when its process dies, even by SIGKILL: a lock file left behind
// does not stop the next run. Failures name the user's path and the errno text.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace rodflow {

// An advisory lock on an output path: an exclusive flock on <output>.lock, which holds
// "<pid> <host>" of its holder and is removed when the lock is released. Within one process
// the lock is re-entrant (a process holding it may ask again, e.g. for each checkpoint it
// rewrites). Throws DataError "<output>: ... being written by another process (pid N on HOST)"
// when another process holds it, or naming the lock file and the errno text when it cannot be
// created. On file systems without flock (ENOLCK, EOPNOTSUPP) no lock is taken.
class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& output);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  const std::filesystem::path& lock_path() const { return lock_path_; }

 private:
  std::filesystem::path lock_path_;
  std::string key_;  // the lock file's absolute path, this process's registry key
};

// The lock file of an output: <output>.lock.
std::filesystem::path lock_path_of(const std::filesystem::path& output);

class AtomicOutput {
 public:
  // Locks final_path (OutputLock), creates its parent directories and an empty temporary.
  // Throws DataError naming final_path with the errno text when any of it fails.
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
  OutputLock lock_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

// Removes the temporaries of final_path left by dead processes of this host; returns them.
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& final_path);

// Writes text to path atomically.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace rodflow
