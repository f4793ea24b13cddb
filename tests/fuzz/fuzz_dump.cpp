// Fuzz target: the LIGGGHTS dump importer (io/dump_reader + the clump reconstruction of
// io/liggghts_import, writing nothing). Any input must end in a rodflow::Error or a result:
// a crash, a sanitizer report, another exception or a large allocation is a finding.
#include <cstdint>

#include "fuzz_input.h"
#include "rodflow/common/error.h"
#include "rodflow/io/liggghts_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static rodflow::fuzz::InputFile input("dump.txt");
  rodflow::io::ImportOptions options;
  options.inputs = {input.write(data, size)};
  options.dt = 1e-4;
  options.threads = 1;  // one worker beside the reader thread: the pipeline's paths, less thread start-up per input
  options.warn = [](const std::string&) {};
  try {
    rodflow::io::import_liggghts(options);
  } catch (const rodflow::Error&) {
  }
  return 0;
}
