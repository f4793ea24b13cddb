// Fuzz target: the campaign manifest reader (campaign/manifest.h; docs/campaign.md). The data
// directory is the manifest's own, holding one (empty) dump.txt: dumps = ["dump.txt"] names an
// existing file, any other name a missing one. Any input must end in a rodflow::Error or a
// manifest.
#include <cstdint>
#include <fstream>

#include "fuzz_input.h"
#include "rodflow/campaign/manifest.h"
#include "rodflow/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static rodflow::fuzz::InputFile input("campaign.toml");
  static const bool dump = std::ofstream(input.directory() / "dump.txt").good();
  (void)dump;
  try {
    const auto& path = input.write(data, size);
    const rodflow::campaign::Manifest m = rodflow::campaign::read_manifest(path, input.directory());
    for (const auto& c : m.cases) rodflow::campaign::to_arguments(c.analysis);
  } catch (const rodflow::Error&) {
  }
  return 0;
}
