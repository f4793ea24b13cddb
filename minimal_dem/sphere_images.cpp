// Sphere positions and velocities from their bodies (system.h): each grain sphere is kept at
// the periodic image nearest to its list-build position, so that each pair's periodic shift is
// fixed at the build; the images follow the body wraps (no nearest-image search per step). Wall
// spheres move with their wall's rigid shift. Also the list rebuild and the per-sphere set of
// flat walls within reach until the next build.
#include "minimal_dem/system.h"

#include <cmath>

namespace rodflow::dem {

double System::place_bodies(int first_body, int last_body) {
  const bool predicted = setup_.law.damping_velocity == scene::DampingVelocity::kPredicted;
  const double mu = setup_.mu, h = 0.5 * dt_;
  const bool continued = !nlist_.x_at_build().empty();
  const Vec3* ref = nlist_.x_at_build().data();
  const Vec3* shift = sphere_shift_.data();
  const double* offset = offset_.data();
  Vec3* lever = lever_.data();
  Vec3* x = sx_.data();
  SphereKin* k = kin_.data();
  double d2max = 0;
  bool nan = false;  // a NaN is reported, not missed (kept apart: the max stays branch-free)
  for (int b = first_body; b < last_body; ++b) {
    const Vec3 a = body_x(q_[b]), L = L_[b], v = v_[b], xb = x_[b];
    axis_[b] = a;
    const double ia = inv_ia_[b], ip = inv_ip_[b], im = inv_mass_[b];
    const Vec3 w = dem::angular_velocity(L, a, ia, ip);
    Vec3 vp = v, wp = w;
    if (predicted) {
      vp = v + (h * im) * f_[b];
      wp = dem::angular_velocity(L + h * t_[b], a, ia, ip);
    }
    const int first = first_sphere_[b], last = first + sphere_count_[b];
    for (int s = first; s < last; ++s) {
      if (clumps_) {
        const Vec3 l = offset[s] * a;
        lever[s] = l;
        x[s] = xb + l + shift[s];
        k[s] = SphereKin{v + cross(w, l), w, vp + cross(wp, l), im, mu};
      } else {  // sphere = body
        x[s] = xb + shift[s];
        k[s] = SphereKin{v, w, vp, im, mu};
      }
      if (continued) {
        const Vec3 d = x[s] - ref[s];
        const double d2 = dot(d, d);
        d2max = d2 > d2max ? d2 : d2max;
        nan |= d2 != d2;
      }
    }
  }
  return nan ? std::nan("") : d2max;
}

void System::follow_wrap(int b, const std::array<int, 3>& image_before) {
  const Domain& dom = setup_.domain;
  for (int s = first_sphere_[b]; s < first_sphere_[b] + sphere_count_[b]; ++s)
    for (int a = 0; a < 3; ++a) {
      sphere_image_[s][a] += image_[b][a] - image_before[a];
      sphere_shift_[s][a] = sphere_image_[s][a] * dom.length(a);
    }
}

void System::match_images() {
  const Domain& dom = setup_.domain;
  const std::vector<Vec3>& ref = nlist_.x_at_build();
  for (std::size_t b = 0; b < x_.size(); ++b) {
    const Vec3 a = body_x(q_[b]);
    for (int s = first_sphere_[b]; s < first_sphere_[b] + sphere_count_[b]; ++s) {
      const Vec3 raw = x_[b] + (clumps_ ? offset_[s] * a : Vec3{});
      for (int k = 0; k < 3; ++k) {
        const bool periodic = dom.periodic[k] && !ref.empty();
        sphere_image_[s][k] = periodic ? static_cast<int>(std::nearbyint((ref[s][k] - raw[k]) / dom.length(k))) : 0;
        sphere_shift_[s][k] = sphere_image_[s][k] * dom.length(k);
      }
    }
  }
}

double System::continue_spheres(int first, int last) {
  const Domain& dom = setup_.domain;
  const std::vector<Vec3>& ref = nlist_.x_at_build();
  double d2max = 0;
  for (int s = first; s < last; ++s) {
    sx_[s] = dom.nearest_image(sx_[s], ref[s]);
    const Vec3 d = sx_[s] - ref[s];
    const double d2 = dot(d, d);
    d2max = d2 > d2max || d2 != d2 ? d2 : d2max;  // a NaN wins (it is reported, not missed)
  }
  return d2max;
}

void System::wall_spheres() {
  const Domain& dom = setup_.domain;
  for (const Bumpy& w : bumpy_)
    for (int k = 0; k < w.count; ++k) sx_[w.first + k] = dom.wrap(wall_base_[w.first + k - n_grain_spheres_] + w.shift);
}

void System::wall_velocities() {
  const bool predicted = setup_.law.damping_velocity == scene::DampingVelocity::kPredicted;
  for (Bumpy& w : bumpy_) {
    w.velocity_pred = w.velocity;
    if (predicted && w.spec.motion == WallMotion::kFreeZ)
      w.velocity_pred.z += 0.5 * dt_ * free_wall_acceleration(w);
    for (int k = w.first; k < w.first + w.count; ++k) kin_[k] = {w.velocity, Vec3{}, w.velocity_pred, w.inv_mass, w.spec.mu};
  }
}

void System::expand_spheres() {
  const int nb = static_cast<int>(x_.size()), ns = static_cast<int>(sx_.size());
  // Every sphere continued from its build position (the pair shifts of the list stay valid).
  match_images();
  place_bodies(0, nb);
  wall_spheres();
  if (nlist_.x_at_build().size() == sx_.size()) continue_spheres(static_cast<int>(n_grain_spheres_), ns);
}

void System::rebuild_list() {
  nlist_.build(setup_.domain, sx_, radius_, group_, setup_.skin);
  expand_spheres();  // continued from the new build positions
  mark_plane_candidates();
}

void System::mark_plane_candidates() {
  if (planes_.empty()) return;
  const std::vector<Vec3>& xb = nlist_.x_at_build();
  plane_near_.assign(n_grain_spheres_, 0);
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    Plane& pl = planes_[k];
    for (std::size_t s = 0; s < n_grain_spheres_; ++s) {
      if (plane_height(pl, xb[s]) < radius_[s] + setup_.skin) {
        plane_near_[s] |= std::uint32_t{1} << k;
      } else if (pl.force[s].x != 0 || pl.force[s].y != 0 || pl.force[s].z != 0) {
        pl.history[s] = pl.force[s] = Vec3{};  // out of reach until the next build: open
      }
    }
  }
}

}  // namespace rodflow::dem
