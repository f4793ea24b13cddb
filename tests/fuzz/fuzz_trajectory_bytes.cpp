// Fuzz target: the trajectory reader (schema/h5md_file.h) on corrupted HDF5 files: the input is
// the file's bytes; its header and up to three frames are read. Any input must end in a
// rodflow::Error or frames. Mutated bytes mostly exercise libhdf5's own decoders (its object
// headers, messages and B-trees), which rodflow cannot check first: findings inside libhdf5 are
// kept apart (regressions/trajectory_bytes/libhdf5/, README.md). What rodflow's reader does with
// what HDF5 decodes is fuzz_trajectory_schema's job.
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
