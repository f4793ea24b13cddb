// Shared test helpers: named tolerances, one relative-error comparison, temporary directories,
// and the location of the shipped datasets and the rodflow binary.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace rodflow::test {

// Named tolerances shared by the tests; a test that needs another names its own with the reason.
inline constexpr double kRoundOff = 1e-12;     // a few operations on O(1) doubles
inline constexpr double kSumRoundOff = 1e-9;   // sums and ratios of sums of O(1e3-1e5) doubles

// |a - b| <= tol * max(1, |b|)
inline ::testing::AssertionResult near_relative(double a, double b, double tol) {
  const double err = std::abs(a - b) / std::max(1.0, std::abs(b));
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << ": relative error " << err << " > " << tol;
}

inline std::filesystem::path data_dir() { return RODFLOW_TEST_DATA; }
inline std::filesystem::path rodflow_binary() { return RODFLOW_BINARY; }

// A fresh directory under the system temp dir, removed at scope exit.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    std::string name = "rodflow-test-";
    name.append(std::to_string(rd())).append(std::to_string(rd()));
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// An environment variable set for a scope (the child processes of run_rodflow inherit it), and
// its earlier value, or its absence, restored at scope exit.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* v = std::getenv(name)) saved_ = v, had_ = true;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had_) setenv(name_, saved_.c_str(), 1);
    else unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::string saved_;
  bool had_ = false;
};

// Runs the rodflow binary with arguments; returns its exit code; stdout+stderr in *output.
inline int run_rodflow(const std::string& args, std::string* output = nullptr) {
  std::string cmd = "'";  // appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on chained +
  cmd.append(rodflow_binary().string()).append("' ").append(args).append(" 2>&1");
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Why LIGGGHTS cannot run on 2 MPI ranks under mpirun here ("" when it can): liggghts or mpirun
// not installed, or mpirun refusing 2 ranks (fewer than 2 cores: rodflow's campaigns do not
// oversubscribe).
inline std::string why_no_liggghts_on_two_ranks() {
  if (std::system("command -v liggghts > /dev/null 2>&1") != 0) return "liggghts is not installed";
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) return "mpirun is not installed (openmpi-bin)";
  if (std::system("mpirun --allow-run-as-root -np 2 true > /dev/null 2>&1") != 0)
    return "mpirun cannot start 2 ranks here (fewer than 2 cores?)";
  return "";
}

}  // namespace rodflow::test
