// Scene -> engine Setup (see setup.h).
#include "minimal_dem/setup.h"

#include <cmath>
#include <map>

#include "rodflow/common/error.h"
#include "rodflow/geometry/bump_lattice.h"
#include "rodflow/geometry/clump_template.h"

namespace rodflow::dem {

std::vector<Vec3> bump_lattice(double lx, double ly, double z0, bool periodic_y) {
  const geometry::BumpLattice lattice = geometry::make_bump_lattice(lx, ly, periodic_y);
  std::vector<Vec3> out;
  out.reserve(lattice.x.size());
  for (std::size_t i = 0; i < lattice.x.size(); ++i) out.push_back({lattice.x[i], lattice.y[i], z0});
  return out;
}

void apply_common(const scene::Scene& s, Setup& setup) {
  setup.law = ContactLaw::from_scene(s);
  setup.mu = s.mu_p;
  const double psi = s.psi_deg * geometry::kPi / 180.0;
  setup.gravity = s.gravity ? Vec3{std::sin(psi), 0, -std::cos(psi)} : Vec3{};
  if (!(s.dt > 0)) throw UsageError("scene: [run] dt is not resolved (call scene::resolve first)");
  const double limit = scene::max_stable_dt(s);
  if (s.dt > limit)
    throw UsageError("scene: [run] dt = " + std::to_string(s.dt) + " is above the stable limit t_c/10 = " + std::to_string(limit) +
                     " for the smallest effective contact mass " + std::to_string(scene::smallest_effective_mass(s)));
  setup.dt = s.dt;
  setup.skin = s.skin;
}

Setup custom_setup(const scene::Scene& s) {
  if (s.kind != scene::Kind::kCustom) throw UsageError("custom_setup: scene kind is " + scene::to_string(s.kind));
  Setup setup;
  apply_common(s, setup);
  for (int a = 0; a < 3; ++a) {
    setup.domain.lo[a] = s.box.lo[a];
    setup.domain.hi[a] = s.box.hi[a];
    setup.domain.periodic[a] = s.box.periodic[a];
  }
  std::map<double, int> species;  // one template per aspect ratio
  for (const auto& b : s.bodies) {
    const double R = b.aspect_ratio > 0 ? b.aspect_ratio : s.aspect_ratio;
    auto it = species.find(R);
    if (it == species.end()) {
      it = species.emplace(R, static_cast<int>(setup.templates.size())).first;
      setup.templates.push_back(geometry::make_clump_template(R, R == s.aspect_ratio ? s.spheres_per_clump : 0));
    }
    BodySpec spec;
    spec.species = it->second;
    spec.position = {b.position[0], b.position[1], b.position[2]};
    spec.velocity = {b.velocity[0], b.velocity[1], b.velocity[2]};
    spec.angular_velocity = {b.angular_velocity[0], b.angular_velocity[1], b.angular_velocity[2]};
    spec.axis = {b.axis[0], b.axis[1], b.axis[2]};
    setup.bodies.push_back(spec);
  }
  for (std::size_t i = 0; i < s.walls.size(); ++i) {
    const auto& w = s.walls[i];
    setup.planes.push_back({"wall" + std::to_string(i + 1), {w.point[0], w.point[1], w.point[2]},
                            {w.normal[0], w.normal[1], w.normal[2]}, w.mu});
  }
  return setup;
}

}  // namespace rodflow::dem
