// Fuzz target: the trajectory reader (schema/h5md_file.h) on corrupted HDF5 files: the input is
// the file's bytes; its header and up to three frames are read. Any input must end in a
// rodflow::Error or frames. (A crash inside libhdf5 itself is reported as such.)
#include <algorithm>
#include <cstdint>

#include "fuzz_input.h"
#include "rodflow/common/error.h"
#include "rodflow/schema/h5md_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static rodflow::fuzz::InputFile input("trajectory.h5");
  try {
    const rodflow::schema::TrajectoryReader r(input.write(data, size));
    rodflow::schema::Frame frame;
    for (std::size_t i = 0; i < std::min<std::size_t>(r.frames(), 3); ++i) r.read(i, frame);
  } catch (const rodflow::Error&) {
  }
  return 0;
}
