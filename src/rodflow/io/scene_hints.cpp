#include "rodflow/io/scene_hints.h"

#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "rodflow/common/error.h"

namespace rodflow::io {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string() + ": cannot open the scene file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::optional<double> number(const toml::table& t, const char* section, const char* key, const std::string& file) {
  const toml::node* n = t.at_path(std::string(section) + "." + key).node();
  if (!n) return std::nullopt;
  if (auto v = n->value<double>()) return *v;
  throw DataError(file + ":" + std::to_string(n->source().begin.line) + ": [" + section + "] " + key +
                  " must be a number");
}

}  // namespace

SceneHints read_scene_hints(const std::filesystem::path& path) {
  SceneHints hints;
  hints.toml = read_text(path);
  const std::string file = path.string();
  toml::table t;
  try {
    t = toml::parse(hints.toml, file);
  } catch (const toml::parse_error& e) {
    throw DataError(file + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  hints.aspect_ratio = number(t, "scene", "aspect_ratio", file);
  if (const auto n = number(t, "scene", "spheres_per_clump", file)) {
    if (*n < 0 || *n != static_cast<int>(*n))
      throw DataError(file + ": [scene] spheres_per_clump must be a whole number >= 0");
    hints.spheres_per_clump = static_cast<int>(*n);
  }
  if (const auto dt = number(t, "run", "dt", file); dt && *dt > 0.0) hints.dt = dt;
  return hints;
}

void apply_scene_file(const std::filesystem::path& path, schema::SceneParameters& scene) {
  toml::table t;
  try {
    t = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw DataError(path.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  auto set = [&](const char* section, const char* key, const char* as) {
    if (scene.numbers.count(as)) return;
    if (auto v = t[section][key].value<double>()) scene.numbers[as] = *v;
  };
  set("run", "settle_time", "shear_start");
  set("scene", "aspect_ratio", "aspect_ratio");
  set("scene", "ly", "ly");
  set("scene", "v_tilde", "v_tilde");
  set("scene", "mu_p", "mu_p");
  set("scene", "mu_w", "mu_w");
  set("scene", "m_tilde", "m_tilde");
  set("scene", "psi_deg", "psi_deg");
  set("run", "seed", "seed");
  if (auto lx = t["scene"]["lx"].value<double>(); lx && *lx > 0 && !scene.numbers.count("lx")) scene.numbers["lx"] = *lx;
  if (!scene.strings.count("kind"))
    if (auto k = t["scene"]["kind"].value<std::string>()) scene.strings["kind"] = *k;
}


}  // namespace rodflow::io
