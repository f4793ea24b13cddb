#include "rodflow/common/atomic_output.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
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

std::string errno_text(int code) { return std::strerror(code); }

// The locks this process holds: lock file -> (descriptor, holders). A descriptor of -1 stands
// for a lock the file system could not give (taken as held).
struct HeldLock {
  int fd = -1;
  int holders = 0;
  pid_t owner = 0;  // a child forked without exec inherits the table, not the lock's ownership
};
std::mutex held_mutex;
std::map<std::string, HeldLock> held_locks;

// "<pid> <host>" of the holder, from the lock file (empty when not written yet).
std::string holder_of(int fd) {
  char buf[128] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string text = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

std::string describe_holder(const std::string& holder) {
  const std::size_t space = holder.find(' ');
  if (holder.empty() || space == 0 || space == std::string::npos) return "another process";
  return "another process (pid " + holder.substr(0, space) + " on " + holder.substr(space + 1) + ")";
}

// Takes the flock on lock (creating the file). Returns the descriptor, or -1 when the file system
// has no flock. The file is checked to be the one at the path after locking: a holder removes
// it when done, and a lock on a removed file would lock nothing.
int acquire(const fs::path& output, const fs::path& lock) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) {
      const int e = errno;
      throw DataError(output.string() + ": cannot create file: " + errno_text(e) + " (lock file " + lock.filename().string() + ")");
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      if (e == ENOLCK || e == EOPNOTSUPP || e == ENOSYS) {
        ::close(fd);
        return -1;
      }
      const std::string holder = holder_of(fd);
      ::close(fd);
      if (e == EWOULDBLOCK || e == EAGAIN)
        throw DataError(output.string() + ": being written by " + describe_holder(holder) + " (lock file " + lock.filename().string() +
                        "): refusing a second writer");
      throw DataError(output.string() + ": cannot lock " + lock.string() + ": " + errno_text(e));
    }
    struct stat locked {}, at_path {};
    if (::fstat(fd, &locked) == 0 && ::stat(lock.c_str(), &at_path) == 0 && locked.st_ino == at_path.st_ino &&
        locked.st_dev == at_path.st_dev) {
      const std::string me = std::to_string(::getpid()) + " " + host_name() + "\n";
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
        // The lock holds without its text (a full disk): other writers are still refused.
      }
      return fd;
    }
    ::close(fd);  // removed or replaced by its last holder meanwhile: lock the new one
  }
  throw DataError(output.string() + ": cannot lock " + lock.string() + ": it keeps being replaced");
}

}  // namespace

fs::path lock_path_of(const fs::path& output) {
  fs::path lock = output;
  lock += ".lock";
  return lock;
}

OutputLock::OutputLock(const fs::path& output) : lock_path_(lock_path_of(output)) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(lock_path_, ec);
  key_ = (ec ? lock_path_ : absolute.lexically_normal()).string();
  std::lock_guard<std::mutex> guard(held_mutex);
  auto it = held_locks.find(key_);
  if (it != held_locks.end() && it->second.owner == ::getpid()) {
    ++it->second.holders;
    return;
  }
  const int fd = acquire(output, lock_path_);
  held_locks[key_] = HeldLock{fd, 1, ::getpid()};
}

OutputLock::~OutputLock() {
  std::lock_guard<std::mutex> guard(held_mutex);
  auto it = held_locks.find(key_);
  if (it == held_locks.end() || it->second.owner != ::getpid() || --it->second.holders > 0) return;
  if (it->second.fd >= 0) {
    ::unlink(lock_path_.c_str());  // while still locked: a waiting writer then sees a new file
    ::close(it->second.fd);
  }
  held_locks.erase(it);
}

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

namespace {

// Creates the parent directories of an output (DataError naming the output when it cannot).
const fs::path& with_parent_directories(const fs::path& output) {
  const fs::path dir = output.parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw DataError(output.string() + ": cannot create its directory " + dir.string() + ": " + ec.message());
  }
  return output;
}

}  // namespace

AtomicOutput::AtomicOutput(fs::path final_path)
    : final_(std::move(final_path)), lock_(with_parent_directories(final_)) {
  remove_stale_temporaries(final_);
  std::random_device rd;
  temporary_ = final_;
  temporary_ += ".tmp." + host_name() + "." + std::to_string(::getpid()) + "." + std::to_string(rd() % 1000000);
  // Created here, so that a failure names the user's path and the reason.
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int e = errno;
    throw DataError(final_.string() + ": cannot create file: " + errno_text(e) + " (temporary " +
                    temporary_.filename().string() + ")");
  }
  ::close(fd);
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
    if (!f) {
      const int e = errno;
      throw DataError(path.string() + ": cannot open for writing: " + errno_text(e));
    }
    f << text;
    f.flush();
    if (!f) {
      const int e = errno;
      throw DataError(path.string() + ": write failed: " + errno_text(e));
    }
  }
  out.commit();
}

}  // namespace rodflow
