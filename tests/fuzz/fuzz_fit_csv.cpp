// Fuzz target: the fit's CSV profile reader (fit/case_reader: read_case_file on a .csv, which
// parses and validates; docs/fit-csv.md). Any input must end in a rodflow::Error or a profile.
#include <cstdint>

#include "fuzz_input.h"
#include "rodflow/common/error.h"
#include "rodflow/fit/case_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static rodflow::fuzz::InputFile input("case.csv");
  try {
    rodflow::fit::read_case_file(input.write(data, size));
  } catch (const rodflow::Error&) {
  }
  return 0;
}
