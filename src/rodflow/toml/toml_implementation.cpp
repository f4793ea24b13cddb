// toml++ (the distribution's headers, libtomlplusplus-dev) compiled here, once, instead of loading
// its shared library: with it gone, no C++ shared library is left for a rodflow process to load
// (libstdc++ is linked statically with RODFLOW_STATIC_DEPS, see the top CMakeLists.txt). Every
// other file includes toml++ with TOML_HEADER_ONLY=0 (rodflow_toml's interface) and uses these
// definitions.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
