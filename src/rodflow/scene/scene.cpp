// Scene file: presets, derived values, validation, TOML reading and writing (see scene.h).
#include "rodflow/scene/scene.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <toml++/toml.h>

#include "rodflow/common/error.h"
#include "rodflow/geometry/clump_template.h"

namespace rodflow::scene {
namespace {

constexpr double kBumpSpacing = 1.5;                              // d, the paper's lattice
constexpr double kBumpRow = 1.5 * 0.86602540378443864676;         // row spacing of that lattice
constexpr double kAreaLoad = 25.0;                                // M_g / (Lx Ly), m/d^2

// ---- value formatting (shortest round-trip doubles; strings and bools through toml++) ----
std::string format_real(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}
std::string format_string(const std::string& s) {
  std::ostringstream os;
  os << toml::value<std::string>(s);
  return os.str();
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
std::string format_bools(const std::array<bool, 3>& v) {
  std::string out("[");
  for (int i = 0; i < 3; ++i) {
    if (i) out.append(", ");
    out.append(v[i] ? "true" : "false");
  }
  out.push_back(']');
  return out;
}

// ---- typed reading from toml nodes ----
[[noreturn]] void bad(const std::string& where, const std::string& key, const std::string& why) {
  throw DataError(where + ": " + key + ": " + why);
}
// Guards of validate() added by the stability matrix (rodflow bench stability, README):
// A top wall free in z (cs, ss) resting on the grains oscillates with period 2 pi sqrt(M_w/k_eff);
// k_eff = (number of top bumps) kn is the stiffest case (every bump in contact). Verlet needs
// omega dt < 2; like the t_c/10 rule for dt, the period must span at least 10 dt. A single
// grain-wall contact sees the reduced mass of M_w and the grain: it must last >= 10 dt too.
// Checked once n_particles and lx are known (after resolve).
void check_top_wall(const Scene& s, const std::string& where) {
  if (!s.has_top_wall() || s.n_particles <= 0 || !(s.lx > 0)) return;
  const auto t = geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump);
  const double scale = 1.0 - s.polydispersity;
  const double M = t.mass * scale * scale * scale;  // the lightest grain
  const double Mw = s.m_tilde * static_cast<double>(s.n_particles) * t.mass;
  const double per_row = std::max(1.0, std::round(s.lx / kBumpSpacing));
  const double rows = std::max(1.0, std::floor(s.ly / kBumpRow));
  const double period = 2.0 * geometry::kPi * std::sqrt(Mw / (per_row * rows * s.kn));
  if (period < 10.0 * s.dt) {
    std::ostringstream os;
    os << "the top wall (M_w = " << Mw << ") oscillates on its " << per_row * rows << " bumps with period "
       << period << " < 10 dt = " << 10.0 * s.dt << "; raise m_tilde or lower dt below " << period / 10.0;
    bad(where, "[scene] m_tilde", os.str());
  }
  const double tc = contact_time(s, Mw * M / (Mw + M));
  if (s.dt > tc / 10.0) {
    std::ostringstream os;
    os << "a grain-top wall contact (reduced mass " << Mw * M / (Mw + M) << ") lasts t_c = " << tc
       << " < 10 dt = " << 10.0 * s.dt << "; raise m_tilde or lower dt below " << tc / 10.0;
    bad(where, "[scene] m_tilde", os.str());
  }
}

// Custom scenes: bodies inserted overlapping each other or a flat wall by more than
// overlap_limit would start with an elastic energy the run cannot take (the run stops at that
// overlap anyway): refused at setup, naming the bodies.
void check_insertion(const Scene& s, const std::string& where) {
  struct Sphere {
    std::array<double, 3> x;
    double r;
  };
  std::vector<std::vector<Sphere>> bodies;
  std::vector<double> reach;  // largest centre distance + radius
  for (const auto& b : s.bodies) {
    const auto t = geometry::make_clump_template(b.aspect_ratio > 0 ? b.aspect_ratio : s.aspect_ratio,
                                                 b.aspect_ratio > 0 && b.aspect_ratio != s.aspect_ratio ? 0 : s.spheres_per_clump);
    const double n = std::sqrt(b.axis[0] * b.axis[0] + b.axis[1] * b.axis[1] + b.axis[2] * b.axis[2]);
    std::vector<Sphere> sp;
    double r = 0;
    for (std::size_t k = 0; k < t.offsets.size(); ++k) {
      Sphere q;
      for (int a = 0; a < 3; ++a) q.x[a] = b.position[a] + (n > 0 ? t.offsets[k] * b.axis[a] / n : 0.0);
      q.r = t.radii[k];
      r = std::max(r, std::abs(t.offsets[k]) + q.r);
      sp.push_back(q);
    }
    bodies.push_back(std::move(sp));
    reach.push_back(r);
  }
  auto separation = [&](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      double d = a[k] - b[k];
      const double L = s.box.hi[k] - s.box.lo[k];
      // Nearest image only between positions inside the box (a verification scene may list
      // unwrapped positions that its test maps onto another box).
      const bool inside = a[k] >= s.box.lo[k] && a[k] <= s.box.hi[k] && b[k] >= s.box.lo[k] && b[k] <= s.box.hi[k];
      if (s.box.periodic[k] && L > 0 && inside) d -= L * std::round(d / L);
      d2 += d * d;
    }
    return std::sqrt(d2);
  };
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    for (const auto& w : s.walls) {
      const double n = std::sqrt(w.normal[0] * w.normal[0] + w.normal[1] * w.normal[1] + w.normal[2] * w.normal[2]);
      if (!(n > 0)) continue;
      for (const auto& q : bodies[i]) {
        double h = 0;
        for (int k = 0; k < 3; ++k) h += (q.x[k] - w.point[k]) * w.normal[k] / n;
        if (q.r - h > s.overlap_limit) {
          std::ostringstream os;
          os << "body " << i + 1 << " starts " << q.r - h << " d inside a wall, above overlap_limit = " << s.overlap_limit;
          bad(where, "[[body]] position", os.str());
        }
      }
    }
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      if (separation(s.bodies[i].position, s.bodies[j].position) > reach[i] + reach[j]) continue;
      for (const auto& p : bodies[i])
        for (const auto& q : bodies[j]) {
          const double delta = p.r + q.r - separation(p.x, q.x);
          if (delta > s.overlap_limit) {
            std::ostringstream os;
            os << "bodies " << i + 1 << " and " << j + 1 << " overlap by " << delta << " d at insertion, above overlap_limit = "
               << s.overlap_limit << "; place them further apart";
            bad(where, "[[body]] position", os.str());
          }
        }
    }
  }
}

double read_real(const toml::node& n, const std::string& where, const std::string& key) {
  if (auto v = n.as_floating_point()) return v->get();
  if (auto v = n.as_integer()) return static_cast<double>(v->get());
  bad(where, key, "expected a number");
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
std::array<bool, 3> read_bools(const toml::node& n, const std::string& where, const std::string& key) {
  auto a = n.as_array();
  if (!a || a->size() != 3) bad(where, key, "expected an array of 3 booleans");
  std::array<bool, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = read_bool(*a->get(i), where, key);
  return out;
}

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

// ---- the key table: one entry per scalar key of [scene], [contact], [run], [box] ----
struct Field {
  const char* section;
  const char* key;
  const char* comment;
  std::function<std::string(const Scene&)> render;
  std::function<void(Scene&, const toml::node&, const std::string&)> assign;
};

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

// ---- enum strings ----
std::string to_string(Kind k) {
  switch (k) {
    case Kind::kCs: return "cs";
    case Kind::kSs: return "ss";
    case Kind::kSsh: return "ssh";
    case Kind::kCustom: return "custom";
  }
  return "?";
}
Kind kind_from_string(const std::string& s) {
  if (s == "cs") return Kind::kCs;
  if (s == "ss") return Kind::kSs;
  if (s == "ssh") return Kind::kSsh;
  if (s == "custom") return Kind::kCustom;
  throw UsageError("unknown scene kind '" + s + "' (cs | ss | ssh | custom)");
}
std::string to_string(EffectiveMass m) { return m == EffectiveMass::kTranslational ? "translational" : "contact_point"; }
EffectiveMass effective_mass_from_string(const std::string& s) {
  if (s == "translational") return EffectiveMass::kTranslational;
  if (s == "contact_point") return EffectiveMass::kContactPoint;
  throw UsageError("unknown effective mass '" + s + "' (translational | contact_point)");
}
std::string to_string(DampingVelocity v) { return v == DampingVelocity::kPredicted ? "predicted" : "half_step"; }
DampingVelocity damping_velocity_from_string(const std::string& s) {
  if (s == "predicted") return DampingVelocity::kPredicted;
  if (s == "half_step") return DampingVelocity::kHalfStep;
  throw UsageError("unknown damping velocity '" + s + "' (predicted | half_step)");
}
std::string to_string(Alignment a) { return a == Alignment::kRandom ? "random" : "aligned"; }
Alignment alignment_from_string(const std::string& s) {
  if (s == "random") return Alignment::kRandom;
  if (s == "aligned") return Alignment::kAligned;
  throw UsageError("unknown initial alignment '" + s + "' (random | aligned)");
}

std::string Scene::drive() const {
  switch (kind) {
    case Kind::kCs: return "bottom";
    case Kind::kSs: return "top";
    case Kind::kSsh: return "top";  // gravity-driven, v_x grows towards the free surface as in ss
    case Kind::kCustom: return "none";
  }
  return "none";
}

Scene preset(Kind kind) {
  Scene s;
  s.kind = kind;
  switch (kind) {
    case Kind::kCs: break;  // the struct defaults are the paper's CS base case
    case Kind::kSs:         // App. B: Lx = 40d, Ly = 10d, periodic x and y, top driven, M~ = 1.2
      s.lx = 40.0;
      break;
    case Kind::kSsh:  // App. B: Lx = 20d, Ly = 10d, 6000 particles, psi = 42, 47, 52 deg
      s.lx = 20.0;
      s.n_particles = 6000;
      s.psi_deg = 42.0;
      s.prep_time = 50.0;
      s.initial_alignment = Alignment::kAligned;
      break;
    case Kind::kCustom:
      s.settle_time = 0.0;
      s.run_time = 1.0;
      s.output_interval = 0.1;
      break;
  }
  return s;
}

void set(Scene& scene, const std::string& key, const std::string& value) {
  std::string section, name = key;
  if (auto dot = key.find('.'); dot != std::string::npos) {
    section = key.substr(0, dot);
    name = key.substr(dot + 1);
  }
  const Field* f = find_field(section, name);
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

double damping_ratio(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(geometry::kPi * geometry::kPi + l * l);
}

double contact_time(const Scene& s, double m_eff) {
  double gamma = 0.0;  // damping coefficient (force per velocity)
  if (s.gamman_rate > 0) gamma = m_eff * s.gamman_rate;
  else gamma = 2.0 * damping_ratio(s.restitution) * std::sqrt(m_eff * s.kn);
  const double w2 = s.kn / m_eff - std::pow(gamma / (2.0 * m_eff), 2);
  if (!(w2 > 0)) throw DataError("scene: the contact is overdamped (no rebound) at effective mass " + std::to_string(m_eff));
  return geometry::kPi / std::sqrt(w2);
}

double smallest_effective_mass(const Scene& s) {
  // Per body: the smallest mass a contact can see. Translational: the body mass. Contact point:
  // a tip contact with the normal across the axis, 1/(1/M + o^2/I_perp), o = largest offset.
  auto body_min = [&](double R) {
    const auto t = geometry::make_clump_template(R, R == s.aspect_ratio ? s.spheres_per_clump : 0);
    const double scale = 1.0 - s.polydispersity;  // smallest clump: all lengths scaled by (1-p)
    const double M = t.mass * scale * scale * scale;
    if (s.effective_mass == EffectiveMass::kTranslational || t.spheres == 1) return M;
    double o = 0;
    for (double x : t.offsets) o = std::max(o, std::abs(x) * scale);
    const double I = t.inertia[1] * std::pow(scale, 5);
    return 1.0 / (1.0 / M + o * o / I);
  };
  double m = std::numeric_limits<double>::infinity();
  if (s.kind == Kind::kCustom) {
    for (const auto& b : s.bodies) m = std::min(m, body_min(b.aspect_ratio > 0 ? b.aspect_ratio : s.aspect_ratio));
    if (s.bodies.empty()) m = body_min(s.aspect_ratio);
    // Two bodies can meet: the pair's reduced mass is at least half the smallest body's.
    if (s.bodies.size() > 1) m *= 0.5;
    return m;
  }
  return 0.5 * body_min(s.aspect_ratio);
}

double max_stable_dt(const Scene& s) { return contact_time(s, smallest_effective_mass(s)) / 10.0; }

std::int64_t particle_count_rule(const Scene& s) {
  const auto t = geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump);
  const double lx0 = s.lx > 0 ? s.lx : 20.0 * s.aspect_ratio;
  return std::llround(kAreaLoad * lx0 * s.ly / t.mass_ratio);
}

double rounded_lx(const Scene& s) {
  const double lx0 = s.lx > 0 ? s.lx : 20.0 * s.aspect_ratio;
  return std::max(1.0, std::round(lx0 / kBumpSpacing)) * kBumpSpacing;
}

Scene resolve(Scene s) {
  validate(s, "scene");
  if (s.kind != Kind::kCustom) {
    if (s.n_particles == 0) s.n_particles = particle_count_rule(s);
    s.lx = rounded_lx(s);
    if (s.periodic_y()) s.ly = std::max(2.0, 2.0 * std::round(s.ly / (2.0 * kBumpRow))) * kBumpRow;
  }
  if (s.dt == 0) s.dt = contact_time(s, smallest_effective_mass(s)) / 50.0;
  validate(s, "scene");
  return s;
}

void validate(const Scene& s, const std::string& where) {
  auto need = [&](bool ok, const char* key, const std::string& why) {
    if (!ok) bad(where, key, why);
  };
  auto finite = [](double x) { return std::isfinite(x); };
  need(finite(s.aspect_ratio) && s.aspect_ratio >= 1.0, "[scene] aspect_ratio", "must be >= 1");
  try {
    (void)geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump);
  } catch (const Error& e) {
    bad(where, "[scene] spheres_per_clump", e.what());
  }
  need(s.n_particles >= 0, "[scene] n_particles", "must be >= 0");
  need(finite(s.lx) && s.lx >= 0, "[scene] lx", "must be >= 0");
  need(finite(s.ly) && s.ly > 0, "[scene] ly", "must be > 0");
  need(finite(s.m_tilde) && s.m_tilde > 0, "[scene] m_tilde", "must be > 0");
  need(finite(s.v_tilde), "[scene] v_tilde", "must be finite");
  need(finite(s.mu_p) && s.mu_p >= 0, "[scene] mu_p", "must be >= 0");
  need(finite(s.mu_w) && s.mu_w >= 0, "[scene] mu_w", "must be >= 0");
  need(finite(s.psi_deg) && std::abs(s.psi_deg) < 90, "[scene] psi_deg", "must be in (-90, 90)");
  need(finite(s.psi_prep_deg) && std::abs(s.psi_prep_deg) < 90, "[scene] psi_prep_deg", "must be in (-90, 90)");
  need(finite(s.polydispersity) && s.polydispersity >= 0 && s.polydispersity < 0.5, "[scene] polydispersity",
       "must be in [0, 0.5)");
  need(finite(s.kn) && s.kn > 0, "[contact] kn", "must be > 0");
  need(finite(s.kt_over_kn) && s.kt_over_kn >= 0, "[contact] kt_over_kn", "must be >= 0");
  need(finite(s.restitution) && s.restitution > 0 && s.restitution <= 1, "[contact] restitution",
       "must be in (0, 1]");
  need(finite(s.gamman_rate) && s.gamman_rate >= 0, "[contact] gamman_rate", "must be >= 0");
  need(finite(s.dt) && s.dt >= 0, "[run] dt", "must be >= 0");
  need(finite(s.settle_time) && s.settle_time >= 0, "[run] settle_time", "must be >= 0");
  need(finite(s.prep_time) && s.prep_time >= 0, "[run] prep_time", "must be >= 0");
  need(finite(s.run_time) && s.run_time >= 0, "[run] run_time", "must be >= 0");
  need(finite(s.output_interval) && s.output_interval > 0, "[run] output_interval", "must be > 0");
  need(s.threads >= 0, "[run] threads", "must be >= 0");
  need(finite(s.skin) && s.skin > 0, "[run] skin", "must be > 0");
  need(finite(s.overlap_limit) && s.overlap_limit > 0, "[run] overlap_limit", "must be > 0");
  if (s.kind == Kind::kCustom) {
    for (int a = 0; a < 3; ++a)
      need(finite(s.box.lo[a]) && finite(s.box.hi[a]) && s.box.hi[a] > s.box.lo[a], "[box] hi", "must exceed lo on every axis");
    for (std::size_t i = 0; i < s.walls.size(); ++i)
      need(finite(s.walls[i].mu) && s.walls[i].mu >= 0, "[[wall]] mu", "must be >= 0 (wall " + std::to_string(i + 1) + ")");
    for (std::size_t i = 0; i < s.bodies.size(); ++i) {
      const double R = s.bodies[i].aspect_ratio;
      need(R == 0 || R >= 1, "[[body]] aspect_ratio", "must be 0 (the scene's) or >= 1 (body " + std::to_string(i + 1) + ")");
    }
  } else {
    need(s.walls.empty(), "[[wall]]", "only for kind = \"custom\"");
    need(s.bodies.empty(), "[[body]]", "only for kind = \"custom\"");
  }
  if (s.dt > 0) {
    const double limit = max_stable_dt(s);
    if (s.dt > limit) {
      std::ostringstream os;
      os << "dt = " << s.dt << " is above the stable limit t_c/10 = " << limit << " (t_c = " << 10 * limit
         << " at the smallest effective contact mass " << smallest_effective_mass(s) << ")";
      bad(where, "[run] dt", os.str());
    }
  }
  if (s.dt > 0) check_top_wall(s, where);
  if (s.kind == Kind::kCustom) check_insertion(s, where);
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
    s = preset(read_enum(*sc->get("kind"), where, "[scene] kind", kind_from_string));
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
    if (sec != "scene" && sec != "contact" && sec != "run" && sec != "box")
      bad(where, "[" + sec + "]", "unknown section (known: scene, contact, run, box, wall, body)");
    auto table = sec_node.as_table();
    if (!table) bad(where, "[" + sec + "]", "expected a table");
    for (auto&& [k, v] : *table) {
      const std::string key(k.str());
      const Field* f = find_field(sec, key);
      if (!f) bad(where, "[" + sec + "] " + key, "unknown key");
      f->assign(s, v, where);
    }
  }
  if (s.kind != Kind::kCustom && root.contains("box")) bad(where, "[box]", "only for kind = \"custom\"");
  validate(s, where);
  return s;
}

Scene read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string() + ": cannot open scene file");
  std::ostringstream os;
  os << in.rdbuf();
  return from_toml(os.str(), path.string());
}

std::string to_toml(const Scene& s) {
  std::ostringstream os;
  os << "# rodflow scene (DESIGN.md section 8); every key written out, units d, m, sqrt(d/g)\n";
  const char* sections[] = {"scene", "contact", "run", "box"};
  for (const char* sec : sections) {
    if (std::string(sec) == "box" && s.kind != Kind::kCustom) continue;
    os << "\n[" << sec << "]\n";
    std::size_t width = 0;
    for (const auto& f : fields())
      if (std::string(f.section) == sec) width = std::max(width, std::string(f.key).size() + 3 + f.render(s).size());
    for (const auto& f : fields()) {
      if (std::string(f.section) != sec) continue;
      std::string line = std::string(f.key) + " = " + f.render(s);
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
