// Validation of a scene (scene.h): each value in its range, the limits of limits.h (with their
// reasons in docs/limits.md), and the checks that follow from the physics: dt against the contact
// time (paper Sec. II), the top wall's oscillation and load, bodies inserted overlapping. Every message
// names the key ("[run] dt") and the file.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "rodflow/geometry/bump_lattice.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/scene/key_table.h"
#include "rodflow/scene/limits.h"
#include "rodflow/scene/scene.h"

namespace rodflow::scene {
namespace {

using detail::bad;

std::string format_limit(double x) {
  if (x == std::floor(x)) return std::to_string(static_cast<std::int64_t>(x));
  std::ostringstream os;
  os << x;
  return os.str();
}
std::string at_most(double limit, const std::string& what = "") {
  return "must be at most " + format_limit(limit) + (what.empty() ? "" : " " + what) + " (docs/limits.md)";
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
  const double per_row = std::max(1.0, std::round(s.lx / geometry::kBumpSpacing));
  const double rows = std::max(1.0, std::floor(s.ly / geometry::kBumpRowSpacing));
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

// [top_wall]: a pressure load needs a top wall; a pressure is positive, finite and soft enough
// for rigid grains (its mean overlap P d / kn at most kMaxPressureOverlap d: the paper's
// P = 30 m g/d^2 on kn = 5e6 gives 6e-6); without gravity the weight loads nothing.
constexpr double kMaxPressureOverlap = 1e-3;  // d
void check_top_wall_load(const Scene& s, const std::string& where) {
  const bool pressure = s.top_wall_load == TopWallLoad::kPressure;
  if (pressure && !s.has_top_wall())
    bad(where, "[top_wall] load", "\"pressure\" needs a top wall (kind cs or ss; this scene is " + to_string(s.kind) + ")");
  if (!pressure && s.top_wall_pressure)
    bad(where, "[top_wall] pressure", "is only used with load = \"pressure\" (the load is \"weight\")");
  if (s.has_top_wall() && !pressure && !s.gravity)
    bad(where, "[top_wall] load",
        "\"weight\" loads the top wall with nothing when gravity = false; set load = \"pressure\" "
        "(default pressure M_w g/(Lx Ly), the gravity case's stress on the top of the bed)");
  if (!s.top_wall_pressure) return;
  const double p = *s.top_wall_pressure;
  if (!(std::isfinite(p) && p > 0)) bad(where, "[top_wall] pressure", "must be > 0 and finite (m g/d^2)");
  if (p / s.kn > kMaxPressureOverlap) {
    std::ostringstream os;
    os << "P d/kn = " << p / s.kn << " d: contacts under this pressure overlap by more than " << kMaxPressureOverlap
       << " d (rigid grains); lower the pressure below " << kMaxPressureOverlap * s.kn << " or raise kn";
    bad(where, "[top_wall] pressure", os.str());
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

}  // namespace

void validate(const Scene& s, const std::string& where) {
  auto need = [&](bool ok, const char* key, const std::string& why) {
    if (!ok) bad(where, key, why);
  };
  auto finite = [](double x) { return std::isfinite(x); };
  using namespace limits;
  // The limits (limits.h, docs/limits.md) come first: nothing is built from a value beyond them.
  need(finite(s.aspect_ratio) && s.aspect_ratio >= 1.0, "[scene] aspect_ratio", "must be >= 1");
  need(s.aspect_ratio <= kMaxAspectRatio, "[scene] aspect_ratio", at_most(kMaxAspectRatio));
  need(s.spheres_per_clump <= kMaxSpheresPerClump, "[scene] spheres_per_clump", at_most(kMaxSpheresPerClump));
  need(s.n_particles >= 0, "[scene] n_particles", "must be >= 0");
  need(s.n_particles <= kMaxParticles, "[scene] n_particles", at_most(static_cast<double>(kMaxParticles)));
  need(finite(s.lx) && s.lx >= 0, "[scene] lx", "must be >= 0");
  need(s.lx <= kMaxCellLength, "[scene] lx", at_most(kMaxCellLength));
  need(finite(s.ly) && s.ly > 0, "[scene] ly", "must be > 0");
  need(s.ly <= kMaxCellLength, "[scene] ly", at_most(kMaxCellLength));
  int spheres = 0;
  try {
    spheres = geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump).spheres;
  } catch (const Error& e) {
    bad(where, "[scene] spheres_per_clump", e.what());
  }
  need(s.n_particles * spheres <= kMaxGrainSpheres, "[scene] n_particles",
       "times " + std::to_string(spheres) + " spheres per clump " + at_most(static_cast<double>(kMaxGrainSpheres), "grain spheres"));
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
  need(s.skin <= kMaxSkin, "[run] skin", at_most(kMaxSkin));
  need(finite(s.overlap_limit) && s.overlap_limit > 0, "[run] overlap_limit", "must be > 0");
  if (s.kind == Kind::kCustom) {
    for (int a = 0; a < 3; ++a)
      need(finite(s.box.lo[a]) && finite(s.box.hi[a]) && s.box.hi[a] > s.box.lo[a], "[box] hi", "must exceed lo on every axis");
    for (int a = 0; a < 3; ++a)
      need(s.box.hi[a] - s.box.lo[a] <= kMaxCellLength, "[box] hi", "hi - lo " + at_most(kMaxCellLength, "d on every axis"));
    need(s.walls.size() <= kMaxFlatWalls, "[[wall]]", at_most(static_cast<double>(kMaxFlatWalls), "walls"));
    need(static_cast<std::int64_t>(s.bodies.size()) <= kMaxCustomBodies, "[[body]]",
         at_most(static_cast<double>(kMaxCustomBodies), "bodies"));
    for (std::size_t i = 0; i < s.walls.size(); ++i)
      need(finite(s.walls[i].mu) && s.walls[i].mu >= 0, "[[wall]] mu", "must be >= 0 (wall " + std::to_string(i + 1) + ")");
    for (std::size_t i = 0; i < s.bodies.size(); ++i) {
      const double R = s.bodies[i].aspect_ratio;
      need(R == 0 || (R >= 1 && R <= kMaxAspectRatio), "[[body]] aspect_ratio",
           "must be 0 (the scene's) or in [1, " + format_limit(kMaxAspectRatio) + "] (body " + std::to_string(i + 1) + "; docs/limits.md)");
    }
  } else {
    need(s.walls.empty(), "[[wall]]", "only for kind = \"custom\"");
    need(s.bodies.empty(), "[[body]]", "only for kind = \"custom\"");
  }
  check_top_wall_load(s, where);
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

}  // namespace rodflow::scene
