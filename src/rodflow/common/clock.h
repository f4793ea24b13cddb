// Wall-clock helpers: ISO 8601 UTC timestamps for provenance and a monotonic stopwatch for
// the run-time columns that accompany every reported number.
#pragma once
#include <chrono>
#include <string>

namespace rodflow {

std::string utc_timestamp();

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rodflow
