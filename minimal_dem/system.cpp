// The engine's bodies, spheres and walls built from a Setup, and the changes a preparation
// makes during a run (a wall's motion, a wall shift); see system.h for the scheme. The pieces of
// a step live in their own files: rigid_rotation.h (free rotor), sphere_images.cpp (sphere
// positions and images), contact_forces.cpp (pair loop, walls, sums), step.cpp (the step),
// thread_team.cpp (team size), observables.cpp (energies, wall reports), system_state.cpp
// (checkpoint state, skin guard, gravity changes).
#include "minimal_dem/system.h"

#include <algorithm>
#include <string>

#include "rodflow/common/error.h"

namespace rodflow::dem {

System::System(const Setup& setup) : setup_(setup), dt_(setup.dt) {
  if (!(dt_ > 0)) throw UsageError("minimal_dem: dt must be > 0");
  if (setup_.templates.empty() && !setup_.bodies.empty()) throw UsageError("minimal_dem: no clump templates");
  const std::size_t nb = setup_.bodies.size();
  for (const auto& t : setup_.templates) clumps_ = clumps_ || t.spheres > 1;
  x_.resize(nb);
  v_.resize(nb);
  L_.resize(nb);
  f_.assign(nb, Vec3{});
  t_.assign(nb, Vec3{});
  q_.resize(nb);
  image_.assign(nb, {0, 0, 0});
  mass_.resize(nb);
  inv_mass_.resize(nb);
  inv_ia_.resize(nb);
  inv_ip_.resize(nb);
  species_.resize(nb);
  first_sphere_.resize(nb);
  sphere_count_.resize(nb);
  axis_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const BodySpec& s = setup_.bodies[b];
    if (s.species < 0 || s.species >= static_cast<int>(setup_.templates.size()))
      throw UsageError("minimal_dem: body " + std::to_string(b) + " has no template " + std::to_string(s.species));
    const auto& t = setup_.templates[s.species];
    species_[b] = s.species;
    const double sc = s.scale, sc3 = sc * sc * sc;
    mass_[b] = t.mass * sc3;
    inv_mass_[b] = 1.0 / mass_[b];
    inv_ia_[b] = 1.0 / (t.inertia[0] * sc3 * sc * sc);
    inv_ip_[b] = 1.0 / (t.inertia[1] * sc3 * sc * sc);
    const double an = norm(s.axis);
    if (!(an > 0)) throw UsageError("minimal_dem: body " + std::to_string(b) + " has a zero axis");
    q_[b] = from_x_axis((1.0 / an) * s.axis);
    axis_[b] = body_x(q_[b]);
    x_[b] = setup_.domain.wrap(s.position, &image_[b]);
    v_[b] = s.velocity;
    // L = I omega for the axisymmetric body.
    const Vec3 a = axis_[b], w = s.angular_velocity;
    L_[b] = (1.0 / inv_ip_[b]) * w + ((1.0 / inv_ia_[b] - 1.0 / inv_ip_[b]) * dot(w, a)) * a;
    first_sphere_[b] = static_cast<int>(radius_.size());
    sphere_count_[b] = t.spheres;
    for (int k = 0; k < t.spheres; ++k) {
      radius_.push_back(t.radii[k] * sc);
      offset_.push_back(t.offsets[k] * sc);
      group_.push_back(static_cast<int>(b));
    }
  }
  n_grain_spheres_ = radius_.size();
  for (std::size_t w = 0; w < setup_.bumpy.size(); ++w) {
    Bumpy wall;
    wall.spec = setup_.bumpy[w];
    wall.first = static_cast<int>(radius_.size());
    wall.count = static_cast<int>(wall.spec.spheres.size());
    wall.velocity = wall.spec.velocity;
    if (wall.spec.motion == WallMotion::kFreeZ) {
      if (!(wall.spec.mass > 0)) throw UsageError("minimal_dem: wall " + wall.spec.name + " free in z needs a mass > 0");
      wall.inv_mass = 1.0 / wall.spec.mass;
      wall.velocity.z = 0;
    }
    if (wall.spec.motion == WallMotion::kFixed) wall.velocity = Vec3{};
    wall.velocity_pred = wall.velocity;
    for (const Vec3& c : wall.spec.spheres) {
      radius_.push_back(wall.spec.radius);
      offset_.push_back(0);
      group_.push_back(-static_cast<int>(w) - 1);
      wall_base_.push_back(c);
    }
    bumpy_.push_back(std::move(wall));
  }
  for (const auto& p : setup_.planes) {
    Plane plane;
    plane.spec = p;
    const double nn = norm(p.normal);
    if (!(nn > 0)) throw UsageError("minimal_dem: wall " + p.name + " has a zero normal");
    plane.spec.normal = (1.0 / nn) * p.normal;
    for (int a = 0; a < 3; ++a) plane.wrap = plane.wrap || (setup_.domain.periodic[a] && plane.spec.normal[a] != 0);
    plane.history.assign(n_grain_spheres_, Vec3{});
    plane.force.assign(n_grain_spheres_, Vec3{});
    planes_.push_back(std::move(plane));
  }
  if (planes_.size() > 32) throw UsageError("minimal_dem: at most 32 flat walls (got " + std::to_string(planes_.size()) + ")");
  const std::size_t ns = radius_.size();
  sx_.resize(ns);
  lever_.assign(ns, Vec3{});
  sphere_image_.assign(n_grain_spheres_, {0, 0, 0});
  sphere_shift_.assign(n_grain_spheres_, Vec3{});
  sf_.assign(ns, Vec3{});
  st_.assign(ns, Vec3{});
  kin_.resize(ns);
  expand_spheres();
  rebuild_list();
  guard_x_ = sx_;  // skin guard reference
  wall_velocities();
  compute_forces();
}

Vec3 System::angular_velocity(std::size_t b) const { return dem::angular_velocity(L_[b], axis_[b], inv_ia_[b], inv_ip_[b]); }

Vec3 System::unwrapped_position(std::size_t b) const {
  Vec3 x = x_[b];
  for (int a = 0; a < 3; ++a)
    if (setup_.domain.periodic[a]) x[a] += image_[b][a] * setup_.domain.length(a);
  return x;
}

void System::set_wall_motion(std::size_t w, WallMotion motion, Vec3 velocity) {
  Bumpy& wall = bumpy_.at(w);
  wall.spec.motion = motion;
  wall.velocity = motion == WallMotion::kFixed ? Vec3{} : velocity;
  if (motion == WallMotion::kFreeZ) {
    if (!(wall.spec.mass > 0)) throw UsageError("minimal_dem: wall " + wall.spec.name + " free in z needs a mass > 0");
    wall.inv_mass = 1.0 / wall.spec.mass;
  } else {
    wall.inv_mass = 0;
  }
}

void System::shift_wall(std::size_t w, Vec3 shift) {
  bumpy_.at(w).shift += shift;
  expand_spheres();
  rebuild_list();
  guard_x_ = sx_;
  wall_velocities();
  compute_forces();
}

void System::restart_contacts() {
  nlist_ = NeighborList{};  // the next build carries no history
  for (Plane& p : planes_) {
    std::fill(p.history.begin(), p.history.end(), Vec3{});
    std::fill(p.force.begin(), p.force.end(), Vec3{});
  }
  std::fill(sphere_image_.begin(), sphere_image_.end(), std::array<int, 3>{0, 0, 0});
  std::fill(sphere_shift_.begin(), sphere_shift_.end(), Vec3{});
  place_bodies(0, static_cast<int>(x_.size()));  // no build yet: not continued
  wall_spheres();
  rebuild_list();
  guard_x_ = sx_;
  wall_velocities();
  compute_forces();
}

}  // namespace rodflow::dem
