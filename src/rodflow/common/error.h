// rodflow::Error and its two kinds: the one exception family thrown at module boundaries.
// The CLI maps UsageError to exit code 2 and every other Error to exit code 1 (data/runtime),
// printing what() as one line on stderr.
#pragma once
#include <stdexcept>
#include <string>

namespace rodflow {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad command-line or option values (exit code 2).
class UsageError : public Error {
 public:
  using Error::Error;
};

// Bad input data or a failed computation (exit code 1). Message names the file and place.
class DataError : public Error {
 public:
  using Error::Error;
};

}  // namespace rodflow
