// The scene file's key table and typed TOML values (internal to scene/): one entry per scalar
// key of [scene], [contact], [run], [top_wall], [box] with its comment, how it is written (to_toml;
// an empty text: the key is unset and not written) and how it is read (from_toml, set). Every
// reading error is a DataError "WHERE: KEY: why".
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "rodflow/common/error.h"
#include "rodflow/scene/scene.h"

namespace rodflow::scene::detail {

[[noreturn]] void bad(const std::string& where, const std::string& key, const std::string& why);

// Shortest round-trip doubles (always a TOML float), [x, y, z] arrays.
std::string format_real(double x);
std::string format_vec(const std::array<double, 3>& v);

double read_real(const toml::node& n, const std::string& where, const std::string& key);
std::string read_text(const toml::node& n, const std::string& where, const std::string& key);
std::array<double, 3> read_vec(const toml::node& n, const std::string& where, const std::string& key);

// Enum text conversions wrapped so that a bad value becomes a DataError naming the key.
template <class F>
auto read_enum(const toml::node& n, const std::string& where, const std::string& key, F from) {
  const std::string s = read_text(n, where, key);
  try {
    return from(s);
  } catch (const UsageError& e) {
    bad(where, key, e.what());
  }
}

// One scalar key: its section, name, comment, writer and reader.
struct Field {
  const char* section;
  const char* key;
  const char* comment;
  std::function<std::string(const Scene&)> render;
  std::function<void(Scene&, const toml::node&, const std::string&)> assign;
};

// The table, in the order to_toml writes the keys; find_field: the entry for key in section
// (any section when section is empty: keys are unique), nullptr when there is none.
const std::vector<Field>& fields();
const Field* find_field(const std::string& section, const std::string& key);

}  // namespace rodflow::scene::detail
