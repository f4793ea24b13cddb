// The values a scene derives from its keys (scene.h): N_p from the paper's area load (Table 1),
// Lx and Ly rounded to the bump lattice, the smallest effective contact mass, the contact time
// and dt = t_c/50 (paper Sec. II; the damping itself is physics/linear_contact.h's), and the top
// wall's load: its weight, or a pressure P that defaults to the gravity case's stress on the top
// of the bed, M_w g/(Lx Ly) (App. B: the top pressure is set by M~).
#include <algorithm>
#include <cmath>
#include <limits>

#include "rodflow/geometry/bump_lattice.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/physics/linear_contact.h"
#include "rodflow/scene/scene.h"

namespace rodflow::scene {
namespace {

constexpr double kAreaLoad = 25.0;  // M_g / (Lx Ly), m/d^2

}  // namespace

double contact_time(const Scene& s, double m_eff) {
  const double gamma = physics::normal_damping(m_eff, s.kn, physics::damping_ratio(s.restitution), s.gamman_rate);
  return physics::contact_time(m_eff, s.kn, gamma);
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
  return std::max(1.0, std::round(lx0 / geometry::kBumpSpacing)) * geometry::kBumpSpacing;
}

double nominal_top_wall_mass(const Scene& s) {
  if (!s.has_top_wall()) return 0.0;
  return s.m_tilde * static_cast<double>(s.n_particles) * geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump).mass;
}

double top_wall_load_force(const Scene& s) {
  if (!s.has_top_wall()) return 0.0;
  if (s.pressure_loaded()) return s.top_wall_pressure.value_or(0.0) * s.lx * s.ly;
  return s.gravity ? nominal_top_wall_mass(s) * std::cos(s.psi_deg * geometry::kPi / 180.0) : 0.0;
}

Scene resolve(Scene s, const std::string& where) {
  validate(s, where);
  if (s.kind != Kind::kCustom) {
    if (s.n_particles == 0) s.n_particles = particle_count_rule(s);
    s.lx = rounded_lx(s);
    if (s.periodic_y()) s.ly = std::max(2.0, 2.0 * std::round(s.ly / (2.0 * geometry::kBumpRowSpacing))) * geometry::kBumpRowSpacing;
  }
  // The gravity case's stress on the top of the bed: the wall's weight over the cell's area.
  if (s.pressure_loaded() && !s.top_wall_pressure) s.top_wall_pressure = nominal_top_wall_mass(s) / (s.lx * s.ly);
  if (s.dt == 0) s.dt = contact_time(s, smallest_effective_mass(s)) / 50.0;
  validate(s, where);
  return s;
}

}  // namespace rodflow::scene
