// The engine's step: integration, sphere expansion, neighbour lists, contact forces (system.h).
#include "minimal_dem/system.h"

#include <algorithm>
#include <cmath>

#include "rodflow/common/error.h"

namespace rodflow::dem {
namespace {

// Below this many items a loop runs on one thread: a parallel region costs more than it saves.
constexpr int kParallelMin = 512;

// Free rotation of an axisymmetric rigid body over dt, exact: with L fixed in space and axis a,
// omega = L/I_p + (1/I_a - 1/I_p)(L.a) a, i.e. a rotation at |L|/I_p about L (space frame)
// composed with a spin (1/I_a - 1/I_p)(L.a) about the body axis. Both factors are unit
// quaternions, so |q| = 1 is kept (renormalised against round-off).
Quat free_rotor(Quat q, Vec3 L, double inv_ia, double inv_ip, double dt) {
  const double l = norm(L);
  if (l == 0) return q;
  const Vec3 a = body_x(q);
  const Quat space = axis_angle((1.0 / l) * L, l * inv_ip * dt);
  const Quat spin = axis_angle({1, 0, 0}, (inv_ia - inv_ip) * dot(L, a) * dt);
  return normalised(space * q * spin);
}

}  // namespace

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
  w_half_.resize(nb);
  v_pred_.resize(nb);
  w_pred_.resize(nb);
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
    plane.history.assign(n_grain_spheres_, Vec3{});
    plane.force.assign(n_grain_spheres_, Vec3{});
    planes_.push_back(std::move(plane));
  }
  const std::size_t ns = radius_.size();
  sx_.resize(ns);
  lever_.assign(ns, Vec3{});
  sf_.assign(ns, Vec3{});
  st_.assign(ns, Vec3{});
  expand_spheres();
  nlist_.build(setup_.domain, sx_, radius_, group_, setup_.skin);
  compute_velocities();
  compute_forces();
}

Vec3 System::angular_velocity(std::size_t b) const { return dem::angular_velocity(L_[b], axis_[b], inv_ia_[b], inv_ip_[b]); }

Vec3 System::unwrapped_position(std::size_t b) const {
  Vec3 x = x_[b];
  for (int a = 0; a < 3; ++a)
    if (setup_.domain.periodic[a]) x[a] += image_[b][a] * setup_.domain.length(a);
  return x;
}

void System::expand_spheres() {
  const int nb = static_cast<int>(x_.size());
  const Domain& dom = setup_.domain;
  if (clumps_) {
#pragma omp parallel for schedule(static) if (nb > kParallelMin)
    for (int b = 0; b < nb; ++b) {
      const Vec3 a = body_x(q_[b]);
      axis_[b] = a;
      for (int s = first_sphere_[b]; s < first_sphere_[b] + sphere_count_[b]; ++s) {
        lever_[s] = offset_[s] * a;
        sx_[s] = dom.wrap(x_[b] + lever_[s]);
      }
    }
  } else {
    for (int b = 0; b < nb; ++b) {
      axis_[b] = body_x(q_[b]);
      sx_[b] = x_[b];  // sphere = body, already wrapped
    }
  }
  for (const Bumpy& w : bumpy_)
    for (int k = 0; k < w.count; ++k) sx_[w.first + k] = dom.wrap(wall_base_[w.first + k - n_grain_spheres_] + w.shift);
}

void System::compute_velocities() {
  const int nb = static_cast<int>(x_.size());
  const bool predicted = setup_.law.damping_velocity == scene::DampingVelocity::kPredicted;
#pragma omp parallel for schedule(static) if (nb > kParallelMin)
  for (int b = 0; b < nb; ++b) {
    w_half_[b] = dem::angular_velocity(L_[b], axis_[b], inv_ia_[b], inv_ip_[b]);
    if (predicted) {
      v_pred_[b] = v_[b] + (0.5 * dt_ * inv_mass_[b]) * f_[b];
      w_pred_[b] = dem::angular_velocity(L_[b] + (0.5 * dt_) * t_[b], axis_[b], inv_ia_[b], inv_ip_[b]);
    } else {
      v_pred_[b] = v_[b];
      w_pred_[b] = w_half_[b];
    }
  }
  for (Bumpy& w : bumpy_) {
    w.velocity_pred = w.velocity;
    if (predicted && w.spec.motion == WallMotion::kFreeZ)
      w.velocity_pred.z += 0.5 * dt_ * (w.force.z * w.inv_mass + setup_.gravity.z);
  }
}

void System::compute_forces() {
  const Domain& dom = setup_.domain;
  const ContactLaw& law = setup_.law;
  const bool point_mass = law.effective_mass == scene::EffectiveMass::kContactPoint;
  const double dt = dt_, mu = setup_.mu;
  const int ns = static_cast<int>(radius_.size());
  const auto& rows = nlist_.row_start();
  const auto& col = nlist_.col();
  auto& hist = nlist_.history();
  const std::size_t np = col.size();
  pf_.resize(np);
  pti_.resize(np);
  ptj_.resize(np);
  pdelta_.resize(np);
  double maxd = 0;

  // Velocity of sphere s's material at r (from the body centre, or the wall's velocity).
  struct Kin {
    Vec3 vh, vp;
    double inv_m, rot;  // inverse mass and rotational inverse mass (contact-point rule)
    double mu;
  };
  auto kin = [&](int s, Vec3 r, Vec3 n) {
    Kin k;
    const int g = group_[s];
    if (g >= 0) {
      k.vh = v_[g] + cross(w_half_[g], r);
      k.vp = v_pred_[g] + cross(w_pred_[g], r);
      k.inv_m = inv_mass_[g];
      k.rot = point_mass ? rotational_inverse_mass(r, n, axis_[g], inv_ia_[g], inv_ip_[g]) : 0.0;
      k.mu = mu;
    } else {
      const Bumpy& w = bumpy_[-g - 1];
      k.vh = w.velocity;
      k.vp = w.velocity_pred;
      k.inv_m = w.inv_mass;
      k.rot = 0;
      k.mu = w.spec.mu;
    }
    return k;
  };

#pragma omp parallel for schedule(dynamic, 128) reduction(max : maxd) if (ns > kParallelMin)
  for (int i = 0; i < ns; ++i) {
    for (int p = rows[i]; p < rows[i + 1]; ++p) {
      const int j = col[p];
      const Vec3 d = dom.min_image(sx_[i] - sx_[j]);
      const double cut = radius_[i] + radius_[j], d2 = dot(d, d);
      if (d2 >= cut * cut) {
        pf_[p] = pti_[p] = ptj_[p] = Vec3{};
        pdelta_[p] = 0;
        hist[p] = Vec3{};  // the contact opened: history reset
        continue;
      }
      const double dist = std::sqrt(d2), delta = cut - dist;
      const Vec3 n = (1.0 / dist) * d;  // from j to i
      const double ai = radius_[i] - 0.5 * delta, aj = radius_[j] - 0.5 * delta;
      const Kin ki = kin(i, lever_[i] - ai * n, n), kj = kin(j, lever_[j] + aj * n, n);
      const double m_eff = 1.0 / (ki.inv_m + kj.inv_m + ki.rot + kj.rot);
      const double fn = law.normal.force(delta, dot(ki.vp - kj.vp, n), m_eff);
      const Vec3 vh = ki.vh - kj.vh;
      const Vec3 vt = vh - dot(vh, n) * n;
      const Vec3 ft = law.tangential.update(hist[p], n, vt, dt, std::min(ki.mu, kj.mu), std::abs(fn));
      const Vec3 F = fn * n + ft;
      pf_[p] = F;
      pti_[p] = cross((-ai) * n, F);
      ptj_[p] = cross(aj * n, -F);
      pdelta_[p] = delta;
      maxd = std::max(maxd, delta);
    }
  }

  // Per-sphere sums in a fixed order: own rows, then the pairs where the sphere is j, then planes.
  const auto& trs = nlist_.tr_start();
  const auto& trp = nlist_.tr_pair();
  const int ng = static_cast<int>(n_grain_spheres_);
  const bool any_planes = !planes_.empty();
#pragma omp parallel for schedule(static) reduction(max : maxd) if (ns > kParallelMin)
  for (int s = 0; s < ns; ++s) {
    Vec3 F, T;
    for (int p = rows[s]; p < rows[s + 1]; ++p) {
      F += pf_[p];
      T += pti_[p];
    }
    for (int k = trs[s]; k < trs[s + 1]; ++k) {
      const int p = trp[k];
      F -= pf_[p];
      T += ptj_[p];
    }
    if (any_planes && s < ng) {
      for (Plane& pl : planes_) {
        const double h = dot(sx_[s] - pl.spec.point, pl.spec.normal), delta = radius_[s] - h;
        if (delta <= 0) {
          pl.history[s] = Vec3{};
          pl.force[s] = Vec3{};
          continue;
        }
        const Vec3 n = pl.spec.normal;  // from the wall to the sphere
        const Kin k = kin(s, lever_[s] - h * n, n);
        const double m_eff = 1.0 / (k.inv_m + k.rot);
        const double fn = law.normal.force(delta, dot(k.vp, n), m_eff);
        const Vec3 vt = k.vh - dot(k.vh, n) * n;
        const Vec3 ft = law.tangential.update(pl.history[s], n, vt, dt, pl.spec.mu, std::abs(fn));
        const Vec3 Fp = fn * n + ft;
        pl.force[s] = Fp;
        F += Fp;
        T += cross((-h) * n, Fp);
        maxd = std::max(maxd, delta);
      }
    }
    sf_[s] = F;
    st_[s] = T;
  }
  max_overlap_ = maxd;

  // Per-body sums, gravity.
  const int nb = static_cast<int>(x_.size());
  const Vec3 g = setup_.gravity;
  if (clumps_) {
#pragma omp parallel for schedule(static) if (nb > kParallelMin)
    for (int b = 0; b < nb; ++b) {
      Vec3 F = mass_[b] * g, T;
      for (int s = first_sphere_[b]; s < first_sphere_[b] + sphere_count_[b]; ++s) {
        F += sf_[s];
        T += cross(lever_[s], sf_[s]) + st_[s];
      }
      f_[b] = F;
      t_[b] = T;
    }
  } else {
#pragma omp parallel for schedule(static) if (nb > kParallelMin)
    for (int b = 0; b < nb; ++b) {
      f_[b] = mass_[b] * g + sf_[b];
      t_[b] = st_[b];
    }
  }
  for (Bumpy& w : bumpy_) {
    Vec3 F;
    for (int k = 0; k < w.count; ++k) F += sf_[w.first + k];
    w.force = F;
  }
}

void System::step() {
  const int nb = static_cast<int>(x_.size());
  const double h = 0.5 * dt_;
  const Domain& dom = setup_.domain;
#pragma omp parallel for schedule(static) if (nb > kParallelMin)
  for (int b = 0; b < nb; ++b) {
    v_[b] += (h * inv_mass_[b]) * f_[b];
    L_[b] += h * t_[b];
    x_[b] = dom.wrap(x_[b] + dt_ * v_[b], &image_[b]);
    q_[b] = free_rotor(q_[b], L_[b], inv_ia_[b], inv_ip_[b], dt_);
  }
  for (Bumpy& w : bumpy_) {
    if (w.spec.motion == WallMotion::kFreeZ) w.velocity.z += h * (w.force.z * w.inv_mass + setup_.gravity.z);
    if (w.spec.motion != WallMotion::kFixed) w.shift += dt_ * w.velocity;
  }
  time_ += dt_;
  ++step_;
  expand_spheres();
  if (nlist_.needs_rebuild(dom, sx_)) nlist_.build(dom, sx_, radius_, group_, setup_.skin);
  compute_velocities();
  compute_forces();
  if (!std::isfinite(max_overlap_)) throw DataError("minimal_dem: non-finite overlap at step " + std::to_string(step_));
#pragma omp parallel for schedule(static) if (nb > kParallelMin)
  for (int b = 0; b < nb; ++b) {
    v_[b] += (h * inv_mass_[b]) * f_[b];
    L_[b] += h * t_[b];
  }
  for (Bumpy& w : bumpy_) {
    if (w.spec.motion == WallMotion::kFreeZ) w.velocity.z += h * (w.force.z * w.inv_mass + setup_.gravity.z);
    // Power delivered to the grains by the wall: -(force on the wall) . v_wall.
    if (w.spec.motion != WallMotion::kFixed) wall_work_ -= dt_ * dot(w.force, w.velocity);
  }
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
  nlist_.build(setup_.domain, sx_, radius_, group_, setup_.skin);
  compute_velocities();
  compute_forces();
}

double System::kinetic_energy() const {
  double e = 0;
  for (std::size_t b = 0; b < x_.size(); ++b) e += 0.5 * mass_[b] * dot(v_[b], v_[b]);
  return e;
}

double System::rotational_energy() const {
  double e = 0;
  for (std::size_t b = 0; b < x_.size(); ++b) e += 0.5 * dot(L_[b], angular_velocity(b));
  return e;
}

double System::potential_energy() const {
  double e = 0;
  for (std::size_t b = 0; b < x_.size(); ++b) e -= mass_[b] * dot(setup_.gravity, unwrapped_position(b));
  return e;
}

double System::elastic_energy() const {
  const double kn = setup_.law.normal.kn, kt = setup_.law.tangential.kt;
  double e = 0;
  const auto& hist = nlist_.history();
  for (std::size_t p = 0; p < pdelta_.size(); ++p)
    if (pdelta_[p] > 0) e += 0.5 * kn * pdelta_[p] * pdelta_[p] + 0.5 * kt * dot(hist[p], hist[p]);
  for (const Plane& pl : planes_)
    for (std::size_t s = 0; s < n_grain_spheres_; ++s) {
      const double delta = radius_[s] - dot(sx_[s] - pl.spec.point, pl.spec.normal);
      if (delta > 0) e += 0.5 * kn * delta * delta + 0.5 * kt * dot(pl.history[s], pl.history[s]);
    }
  return e;
}

double System::max_overlap() const { return max_overlap_; }

std::int64_t System::contacts() const {
  std::int64_t c = 0;
  for (double d : pdelta_) c += d > 0;
  for (const Plane& pl : planes_)
    for (std::size_t s = 0; s < n_grain_spheres_; ++s) c += radius_[s] > dot(sx_[s] - pl.spec.point, pl.spec.normal);
  return c;
}

Vec3 System::total_momentum() const {
  Vec3 p;
  for (std::size_t b = 0; b < x_.size(); ++b) p += mass_[b] * v_[b];
  return p;
}

WallReport System::plane_report(std::size_t p) const {
  const Plane& pl = planes_.at(p);
  WallReport r;
  r.position = pl.spec.point;
  for (std::size_t s = 0; s < n_grain_spheres_; ++s) r.force -= pl.force[s];
  return r;
}

WallReport System::bumpy_report(std::size_t w) const {
  const Bumpy& b = bumpy_.at(w);
  WallReport r;
  Vec3 mean;
  for (const Vec3& c : b.spec.spheres) mean += c;
  if (b.count) mean = (1.0 / b.count) * mean;
  r.position = mean + b.shift;
  r.velocity = b.velocity;
  r.force = b.force;
  return r;
}

}  // namespace rodflow::dem
