// Scene files: TOML text to a validated Scene and back (scene.h), and --set key=value. The keys
// and their comments are the table of key_table.h; the checks are validation.cpp's.
#include <sstream>

#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/scene/key_table.h"
#include "rodflow/scene/scene.h"

namespace rodflow::scene {
namespace {

using detail::bad;
using detail::format_real;
using detail::format_vec;
using detail::read_real;
using detail::read_vec;

std::array<double, 3> normalised(std::array<double, 3> v, const std::string& where, const std::string& key) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 0) || !std::isfinite(n)) bad(where, key, "must be a non-zero vector");
  for (double& x : v) x /= n;
  return v;
}

void read_walls(Scene& s, const toml::node& node, const std::string& where) {
  auto arr = node.as_array();
  if (!arr) bad(where, "[[wall]]", "expected an array of tables");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    auto t = arr->get(i)->as_table();
    const std::string name = "[[wall]] " + std::to_string(i + 1);
    if (!t) bad(where, name, "expected a table");
    FlatWall w;
    for (auto&& [k, v] : *t) {
      const std::string key(k.str());
      if (key == "point") w.point = read_vec(v, where, name + " point");
      else if (key == "normal") w.normal = read_vec(v, where, name + " normal");
      else if (key == "mu") w.mu = read_real(v, where, name + " mu");
      else bad(where, name + " " + key, "unknown key (known: point, normal, mu)");
    }
    w.normal = normalised(w.normal, where, name + " normal");
    s.walls.push_back(w);
  }
}

void read_bodies(Scene& s, const toml::node& node, const std::string& where) {
  auto arr = node.as_array();
  if (!arr) bad(where, "[[body]]", "expected an array of tables");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    auto t = arr->get(i)->as_table();
    const std::string name = "[[body]] " + std::to_string(i + 1);
    if (!t) bad(where, name, "expected a table");
    Body b;
    for (auto&& [k, v] : *t) {
      const std::string key(k.str());
      if (key == "position") b.position = read_vec(v, where, name + " position");
      else if (key == "velocity") b.velocity = read_vec(v, where, name + " velocity");
      else if (key == "angular_velocity") b.angular_velocity = read_vec(v, where, name + " angular_velocity");
      else if (key == "axis") b.axis = read_vec(v, where, name + " axis");
      else if (key == "aspect_ratio") b.aspect_ratio = read_real(v, where, name + " aspect_ratio");
      else bad(where, name + " " + key, "unknown key (known: position, velocity, angular_velocity, axis, aspect_ratio)");
    }
    b.axis = normalised(b.axis, where, name + " axis");
    s.bodies.push_back(b);
  }
}

}  // namespace

void set(Scene& scene, const std::string& key, const std::string& value) {
  std::string section, name = key;
  if (auto dot = key.find('.'); dot != std::string::npos) {
    section = key.substr(0, dot);
    name = key.substr(dot + 1);
  }
  const detail::Field* f = detail::find_field(section, name);
  if (!f) throw UsageError("--set " + key + ": unknown scene key");
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare word: a string
  }
  try {
    f->assign(scene, *parsed.get("v"), "--set " + key + "=" + value);
  } catch (const DataError& e) {
    throw UsageError(e.what());
  }
}

Scene from_toml(const std::string& text, const std::string& where) {
  toml::table root;
  try {
    root = toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << where << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw DataError(os.str());
  }
  Scene s;
  // kind first: the other defaults depend on it (custom scenes have their own run defaults).
  if (auto sc = root["scene"].as_table(); sc && sc->contains("kind")) {
    s = preset(detail::read_enum(*sc->get("kind"), where, "[scene] kind", kind_from_string));
  }
  for (auto&& [sec_key, sec_node] : root) {
    const std::string sec(sec_key.str());
    if (sec == "wall") {
      read_walls(s, sec_node, where);
      continue;
    }
    if (sec == "body") {
      read_bodies(s, sec_node, where);
      continue;
    }
    if (sec != "scene" && sec != "contact" && sec != "run" && sec != "top_wall" && sec != "box")
      bad(where, "[" + sec + "]", "unknown section (known: scene, contact, run, top_wall, box, wall, body)");
    auto table = sec_node.as_table();
    if (!table) bad(where, "[" + sec + "]", "expected a table");
    for (auto&& [k, v] : *table) {
      const std::string key(k.str());
      const detail::Field* f = detail::find_field(sec, key);
      if (!f) bad(where, "[" + sec + "] " + key, "unknown key");
      f->assign(s, v, where);
    }
  }
  if (s.kind != Kind::kCustom && root.contains("box")) bad(where, "[box]", "only for kind = \"custom\"");
  validate(s, where);
  // An empty file, or one without [scene] (a directory read as text is empty too), would run
  // the default scene: refused (after the values, so that a bad value is named first).
  if (!root.contains("scene"))
    bad(where, "[scene]", root.empty() ? "the file is empty: a scene file starts with a [scene] table (rodflow scene writes one)"
                                       : "missing: a scene file has a [scene] table (rodflow scene writes one)");
  return s;
}

std::string file_text(const std::filesystem::path& path) { return read_input_file(path); }

Scene read(const std::filesystem::path& path) { return from_toml(file_text(path), path.string()); }

Scene load_file(const std::filesystem::path& path) { return resolve(read(path), path.string()); }

std::string to_toml(const Scene& s) {
  std::ostringstream os;
  // This header line is part of every scene text's SHA-256 (campaign reruns reuse trajectories by
  // it): changing it makes every campaign simulate its cases again.
  os << "# rodflow scene (docs/scene-file.md); every key written out, units d, m, sqrt(d/g)\n";
  const char* sections[] = {"scene", "contact", "run", "top_wall", "box"};
  for (const char* sec : sections) {
    if (std::string(sec) == "box" && s.kind != Kind::kCustom) continue;
    // [top_wall] only when it is not the default weight load: the text (and SHA-256) of every
    // scene written before the section existed stays the same.
    if (std::string(sec) == "top_wall" && s.top_wall_load == TopWallLoad::kWeight && !s.top_wall_pressure) continue;
    os << "\n[" << sec << "]\n";
    std::size_t width = 0;
    for (const auto& f : detail::fields())
      if (std::string(f.section) == sec) width = std::max(width, std::string(f.key).size() + 3 + f.render(s).size());
    for (const auto& f : detail::fields()) {
      if (std::string(f.section) != sec) continue;
      const std::string value = f.render(s);
      if (value.empty()) continue;  // unset (derived on resolve)
      std::string line = std::string(f.key) + " = " + value;
      line.resize(std::max(line.size(), width), ' ');
      os << line << "  # " << f.comment << "\n";
    }
  }
  if (s.kind == Kind::kCustom) {
    for (const auto& w : s.walls)
      os << "\n[[wall]]\npoint = " << format_vec(w.point) << "\nnormal = " << format_vec(w.normal)
         << "\nmu = " << format_real(w.mu) << "\n";
    for (const auto& b : s.bodies)
      os << "\n[[body]]\nposition = " << format_vec(b.position) << "\nvelocity = " << format_vec(b.velocity)
         << "\nangular_velocity = " << format_vec(b.angular_velocity) << "\naxis = " << format_vec(b.axis)
         << "\naspect_ratio = " << format_real(b.aspect_ratio) << "\n";
  }
  return os.str();
}

}  // namespace rodflow::scene
