// The scene file's key table and typed TOML values (key_table.h).
#include "rodflow/scene/key_table.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace rodflow::scene::detail {
namespace {

std::string format_string(const std::string& s) {
  std::ostringstream os;
  os << toml::value<std::string>(s);
  return os.str();
}
std::string format_bools(const std::array<bool, 3>& v) {
  std::string out("[");
  for (int i = 0; i < 3; ++i) {
    if (i) out.append(", ");
    out.append(v[i] ? "true" : "false");
  }
  out.push_back(']');
  return out;
}
std::int64_t read_int(const toml::node& n, const std::string& where, const std::string& key) {
  if (auto v = n.as_integer()) return v->get();
  if (auto v = n.as_floating_point()) {
    if (std::floor(v->get()) == v->get() && std::abs(v->get()) < 9e15) return static_cast<std::int64_t>(v->get());
  }
  bad(where, key, "expected an integer");
}
bool read_bool(const toml::node& n, const std::string& where, const std::string& key) {
  if (auto v = n.as_boolean()) return v->get();
  bad(where, key, "expected true or false");
}
std::array<bool, 3> read_bools(const toml::node& n, const std::string& where, const std::string& key) {
  auto a = n.as_array();
  if (!a || a->size() != 3) bad(where, key, "expected an array of 3 booleans");
  std::array<bool, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = read_bool(*a->get(i), where, key);
  return out;
}

template <class T>
Field real(const char* s, const char* k, T Scene::*m, const char* c) {
  return {s, k, c, [m](const Scene& sc) { return format_real(sc.*m); },
          [m, s, k](Scene& sc, const toml::node& n, const std::string& w) {
            sc.*m = read_real(n, w, std::string("[") + s + "] " + k);
          }};
}
template <class T>
Field integer(const char* s, const char* k, T Scene::*m, const char* c) {
  return {s, k, c, [m](const Scene& sc) { return std::to_string(sc.*m); },
          [m, s, k](Scene& sc, const toml::node& n, const std::string& w) {
            const std::string name = std::string("[") + s + "] " + k;
            const std::int64_t v = read_int(n, w, name);
            if (v < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
                v > static_cast<std::int64_t>(std::numeric_limits<T>::max()))
              bad(w, name, "out of range");
            sc.*m = static_cast<T>(v);
          }};
}
Field boolean(const char* s, const char* k, bool Scene::*m, const char* c) {
  return {s, k, c, [m](const Scene& sc) { return std::string(sc.*m ? "true" : "false"); },
          [m, s, k](Scene& sc, const toml::node& n, const std::string& w) {
            sc.*m = read_bool(n, w, std::string("[") + s + "] " + k);
          }};
}
template <class E, class From>
Field enumerated(const char* s, const char* k, E Scene::*m, From from, const char* c) {
  return {s, k, c, [m](const Scene& sc) { return format_string(to_string(sc.*m)); },
          [m, s, k, from](Scene& sc, const toml::node& n, const std::string& w) {
            sc.*m = read_enum(n, w, std::string("[") + s + "] " + k, from);
          }};
}

}  // namespace

void bad(const std::string& where, const std::string& key, const std::string& why) {
  throw DataError(where + ": " + key + ": " + why);
}

std::string format_real(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}
std::string format_vec(const std::array<double, 3>& v) {
  std::string out("[");
  for (int i = 0; i < 3; ++i) {
    if (i) out.append(", ");
    out.append(format_real(v[i]));
  }
  out.push_back(']');
  return out;
}

double read_real(const toml::node& n, const std::string& where, const std::string& key) {
  if (auto v = n.as_floating_point()) return v->get();
  if (auto v = n.as_integer()) return static_cast<double>(v->get());
  bad(where, key, "expected a number");
}
std::string read_text(const toml::node& n, const std::string& where, const std::string& key) {
  if (auto v = n.as_string()) return v->get();
  bad(where, key, "expected a string");
}
std::array<double, 3> read_vec(const toml::node& n, const std::string& where, const std::string& key) {
  auto a = n.as_array();
  if (!a || a->size() != 3) bad(where, key, "expected an array of 3 numbers");
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = read_real(*a->get(i), where, key);
  return out;
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      enumerated("scene", "kind", &Scene::kind, kind_from_string, "cs | ss | ssh | custom"),
      real("scene", "aspect_ratio", &Scene::aspect_ratio, "R = a/d; 1 = spheres"),
      integer("scene", "spheres_per_clump", &Scene::spheres_per_clump, "0: the rule that reproduces the paper's Table 1"),
      integer("scene", "n_particles", &Scene::n_particles, "0: the paper's rule M_g/(Lx0 Ly) = 25 m/d^2"),
      real("scene", "lx", &Scene::lx, "0: 20 a (rounded to whole 1.5 d bump periods)"),
      real("scene", "ly", &Scene::ly, "cell width (rounded to an even number of bump rows when y is periodic)"),
      real("scene", "m_tilde", &Scene::m_tilde, "top wall mass / grain mass (cs, ss)"),
      real("scene", "v_tilde", &Scene::v_tilde, "driving wall velocity / sqrt(g d)"),
      real("scene", "mu_p", &Scene::mu_p, "grain-grain (and grain-bump) friction"),
      real("scene", "mu_w", &Scene::mu_w, "sidewalls (cs, ssh)"),
      real("scene", "psi_deg", &Scene::psi_deg, "slope: gravity g (sin psi, 0, -cos psi) (ssh, custom)"),
      real("scene", "psi_prep_deg", &Scene::psi_prep_deg, "ssh: slope of the preliminary flow (App. B)"),
      boolean("scene", "gravity", &Scene::gravity, "false: no gravity"),
      real("scene", "polydispersity", &Scene::polydispersity, "+-, in d (each clump scaled uniformly)"),
      enumerated("scene", "initial_alignment", &Scene::initial_alignment, alignment_from_string,
                 "random | aligned (theta = 0; the ssh preset)"),
      real("contact", "kn", &Scene::kn, "normal stiffness, m g/d"),
      real("contact", "kt_over_kn", &Scene::kt_over_kn, "tangential stiffness / kn"),
      real("contact", "restitution", &Scene::restitution, "normal restitution e, 0 < e <= 1"),
      real("contact", "gamman_rate", &Scene::gamman_rate,
           "> 0: damping meff * gamman_rate (LIGGGHTS hooke/stiffness) instead of e"),
      enumerated("contact", "effective_mass", &Scene::effective_mass, effective_mass_from_string,
                 "translational (bodies' reduced mass, as LIGGGHTS) | contact_point (rotation included)"),
      enumerated("contact", "damping_velocity", &Scene::damping_velocity, damping_velocity_from_string,
                 "predicted (e within 0.1% at t_c/50) | half_step (as LIGGGHTS)"),
      real("run", "dt", &Scene::dt, "0: t_c / 50 from the smallest effective contact mass"),
      real("run", "settle_time", &Scene::settle_time, "deposition time with no drive"),
      real("run", "prep_time", &Scene::prep_time, "ssh: flow time at psi_prep_deg before psi_deg"),
      real("run", "run_time", &Scene::run_time, "driven time after settling"),
      real("run", "output_interval", &Scene::output_interval, "time between frames"),
      integer("run", "seed", &Scene::seed, "random seed of the insertion"),
      integer("run", "threads", &Scene::threads, "0: all cores"),
      real("run", "skin", &Scene::skin, "Verlet list skin, d"),
      real("run", "overlap_limit", &Scene::overlap_limit, "stop when an overlap exceeds this, d"),
      enumerated("top_wall", "load", &Scene::top_wall_load, top_wall_load_from_string,
                 "weight (M_w g) | pressure (P Lx Ly instead of the weight; cs, ss)"),
      {"top_wall", "pressure", "m g/d^2, load = \"pressure\"; unset: M_w g/(Lx Ly), the gravity case's top stress",
       [](const Scene& s) { return s.top_wall_pressure ? format_real(*s.top_wall_pressure) : std::string(); },
       [](Scene& s, const toml::node& n, const std::string& w) { s.top_wall_pressure = read_real(n, w, "[top_wall] pressure"); }},
      {"box", "lo", "custom: lower corner",
       [](const Scene& s) { return format_vec(s.box.lo); },
       [](Scene& s, const toml::node& n, const std::string& w) { s.box.lo = read_vec(n, w, "[box] lo"); }},
      {"box", "hi", "custom: upper corner",
       [](const Scene& s) { return format_vec(s.box.hi); },
       [](Scene& s, const toml::node& n, const std::string& w) { s.box.hi = read_vec(n, w, "[box] hi"); }},
      {"box", "periodic", "custom: periodic axes x, y, z",
       [](const Scene& s) { return format_bools(s.box.periodic); },
       [](Scene& s, const toml::node& n, const std::string& w) { s.box.periodic = read_bools(n, w, "[box] periodic"); }},
  };
  return table;
}

const Field* find_field(const std::string& section, const std::string& key) {
  for (const auto& f : fields())
    if (key == f.key && (section.empty() || section == f.section)) return &f;
  return nullptr;
}


}  // namespace rodflow::scene::detail
