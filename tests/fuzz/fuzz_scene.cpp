// Fuzz target: the scene reader (scene::from_toml, then resolve for the derived values, and the
// text written back read again). Any input must end in a rodflow::Error or a scene.
#include <cstdint>
#include <string>

#include "rodflow/common/error.h"
#include "rodflow/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rodflow::scene::Scene s = rodflow::scene::from_toml(text, "fuzz.toml");
    rodflow::scene::resolve(rodflow::scene::from_toml(rodflow::scene::to_toml(s), "fuzz.toml (written back)"));
  } catch (const rodflow::Error&) {
  }
  return 0;
}
