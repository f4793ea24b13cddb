// The fuzz targets' shared helpers: the readers under test take a path, so each input is
// written to one file per process under $TMPDIR (a tmpfs such as /dev/shm keeps that cheap),
// overwritten at each execution and removed at exit; and Choices, the input read as a stream of
// decisions by a structure-aware target.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace rodflow::fuzz {

class InputFile {
 public:
  explicit InputFile(const std::string& name) {
    const char* tmp = std::getenv("TMPDIR");
    dir_ = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("rodflow-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    path_ = dir_ / name;
  }
  ~InputFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  // Writes the input's bytes to the file; returns its path.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) std::abort();  // the fuzzing machine, not the input: stop
    if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path_;
  }
  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& directory() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path path_;
};

// The input as a stream of decisions: each call takes the next byte(s); past the end every
// decision is 0, so that a structure-aware target's defaults (all zeros) build the valid case
// and a mutated byte changes one decision.
class Choices {
 public:
  Choices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint64_t word() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | byte();
    return v;
  }
  // A value in [0, n) (0 for n = 0).
  std::size_t below(std::size_t n) { return n == 0 ? 0 : byte() % n; }
  // An entry of a table: the first one by default.
  template <class T, std::size_t N>
  const T& pick(const T (&table)[N]) {
    return table[below(N)];
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace rodflow::fuzz
