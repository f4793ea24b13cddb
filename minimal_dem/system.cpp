// The engine's step: integration, sphere expansion, neighbour lists, contact forces (system.h).
// Layout of a step (one OpenMP parallel region): per body, the half-kick, drift, free rotation,
// sphere positions (kept at the image nearest to their list-build position, so that each pair's
// periodic shift is fixed at the build) and the velocities the contacts need, packed per sphere;
// per row of the half list, the pair forces (a squared-distance test first), summed at once for
// the row's sphere i and stored for j in the list's transposed order; per body, the sums over its spheres' transposed pairs,
// gravity and the second half-kick. Every sum runs in a fixed order: results are bit-identical
// for any thread count, and the team size (one thread or all) is chosen by timing the steps.
#include "minimal_dem/system.h"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>

#include "rodflow/common/error.h"

namespace rodflow::dem {
namespace {

// Below this many spheres a step runs on one thread: a parallel region costs more than it saves.
constexpr int kParallelMin = 512;
// Rows of the pair loop handed out at a time (dynamic: a thread held up by the OS is helped).
constexpr int kRowChunk = 64;
// Team choice: the other team size is tried for kTrialSteps steps after kFirstGap steps, then
// again after a gap that doubles (up to kMaxGap) each time the trial loses.
constexpr int kTrialSteps = 16;
constexpr std::int64_t kFirstGap = 256, kMaxGap = 65536;

// sin(h)/h and cos(h) from h^2, by their Taylor series, for h^2 < 1e-4 (every step of a run:
// omega dt ~ 1e-4): the first omitted terms, h^8/9! < 3e-22 and h^10/10! < 3e-27, are far below one
// ulp, and the series costs a fraction of a libm sincos (and needs no sqrt for h).
constexpr double kSeriesMaxH2 = 1e-4;
inline double sinc_series(double h2) { return 1 - h2 * (1.0 / 6) * (1 - h2 * (1.0 / 20) * (1 - h2 * (1.0 / 42))); }
inline double cos_series(double h2) {
  return 1 - h2 * 0.5 * (1 - h2 * (1.0 / 12) * (1 - h2 * (1.0 / 30) * (1 - h2 * (1.0 / 56))));
}

// q times the rotation by angle about the body x axis, (cos h, sin h, 0, 0) with h = angle/2:
// the quaternion product with the zero terms left out.
inline Quat times_x_rotation(Quat q, double angle) {
  const double h = 0.5 * angle, h2 = h * h;
  double s, c;
  if (h2 < kSeriesMaxH2) {
    s = h * sinc_series(h2);
    c = cos_series(h2);
  } else {
    s = std::sin(h);
    c = std::cos(h);
  }
  return {q.w * c - q.x * s, q.w * s + q.x * c, q.y * c + q.z * s, q.z * c - q.y * s};
}

// Unit quaternion q(1 + eps), renormalised: one Newton step for 1/sqrt(|q|^2) while |eps| is
// at round-off level (error O(eps^2)), the exact division otherwise.
inline Quat renormalised(Quat q) {
  const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  const double f = std::abs(n2 - 1) < 1e-8 ? 1.5 - 0.5 * n2 : 1.0 / std::sqrt(n2);
  return {q.w * f, q.x * f, q.y * f, q.z * f};
}

// Free rotation of an axisymmetric rigid body over dt, exact: with L fixed in space and axis a,
// omega = L/I_p + (1/I_a - 1/I_p)(L.a) a, i.e. a rotation at |L|/I_p about L (space frame)
// composed with a spin (1/I_a - 1/I_p)(L.a) about the body axis. Both factors are unit
// quaternions, so |q| = 1 is kept (renormalised against round-off). The space factor is
// (cos h, sin(h) L/|L|) with h = |L| dt / (2 I_p): for small h, sin(h)/|L| = dt/(2 I_p) sinc(h),
// so neither |L| nor a division is needed.
Quat free_rotor(Quat q, Vec3 L, double inv_ia, double inv_ip, double dt) {
  const double l2 = dot(L, L);
  if (l2 == 0) return q;
  const double hdt = 0.5 * inv_ip * dt, h2 = l2 * hdt * hdt;
  double s_over_l, c;
  if (h2 < kSeriesMaxH2) {
    s_over_l = hdt * sinc_series(h2);
    c = cos_series(h2);
  } else {
    const double l = std::sqrt(l2), h = l * hdt;
    s_over_l = std::sin(h) / l;
    c = std::cos(h);
  }
  const Quat space{c, s_over_l * L.x, s_over_l * L.y, s_over_l * L.z};
  const Vec3 a = body_x(q);
  return renormalised(times_x_rotation(space * q, (inv_ia - inv_ip) * dot(L, a) * dt));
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

// ---- sphere positions and velocities ----

double System::place_body(int b) {
  const bool predicted = setup_.law.damping_velocity == scene::DampingVelocity::kPredicted;
  const Vec3 a = body_x(q_[b]), L = L_[b], v = v_[b], xb = x_[b];
  axis_[b] = a;
  const double ia = inv_ia_[b], ip = inv_ip_[b], im = inv_mass_[b], h = 0.5 * dt_;
  const Vec3 w = dem::angular_velocity(L, a, ia, ip);
  Vec3 vp = v, wp = w;
  if (predicted) {
    vp = v + (h * im) * f_[b];
    wp = dem::angular_velocity(L + h * t_[b], a, ia, ip);
  }
  const double mu = setup_.mu;
  const int first = first_sphere_[b], last = first + sphere_count_[b];
  const bool continued = !nlist_.x_at_build().empty();
  const Vec3* ref = nlist_.x_at_build().data();
  const Vec3* shift = sphere_shift_.data();
  const double* offset = offset_.data();
  Vec3* lever = lever_.data();
  Vec3* x = sx_.data();
  SphereKin* k = kin_.data();
  double d2max = 0;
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
      d2max = d2 > d2max || d2 != d2 ? d2 : d2max;  // a NaN wins (it is reported, not missed)
    }
  }
  return d2max;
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
      w.velocity_pred.z += 0.5 * dt_ * (w.force.z * w.inv_mass + setup_.gravity.z);
    for (int k = w.first; k < w.first + w.count; ++k) kin_[k] = {w.velocity, Vec3{}, w.velocity_pred, w.inv_mass, w.spec.mu};
  }
}

void System::expand_spheres() {
  const int nb = static_cast<int>(x_.size()), ns = static_cast<int>(sx_.size());
  // Every sphere continued from its build position (the pair shifts of the list stay valid).
  match_images();
  for (int b = 0; b < nb; ++b) place_body(b);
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

// ---- forces ----

double System::pair_row(int i, bool fresh) {
  const ContactLaw& law = setup_.law;
  const bool point_mass = law.effective_mass == scene::EffectiveMass::kContactPoint;
  const double dt = dt_;
  // Raw pointers: the stores below cannot alias the members, so nothing is reloaded per pair.
  const int* __restrict col = nlist_.col().data();
  const std::uint8_t* __restrict code = nlist_.shift_code().data();
  const int* __restrict slot = nlist_.tr_slot().data();
  const Vec3* __restrict shifts = nlist_.shifts().data();
  const Vec3* __restrict x = sx_.data();
  const Vec3* __restrict lever = lever_.data();
  const bool clumps = clumps_;
  const double* __restrict radius = radius_.data();
  const SphereKin* __restrict kin = kin_.data();
  Vec3* __restrict hist = nlist_.history().data();
  JSide* __restrict js = jside_.data();
  double* __restrict pdelta = pdelta_.data();
  const int p_end = nlist_.row_start()[i + 1];
  // Rotational part of the contact-point inverse mass of sphere s's body at lever r.
  auto rot = [&](int s, Vec3 r, Vec3 n) {
    const int g = group_[s];
    return g >= 0 ? rotational_inverse_mass(r, n, axis_[g], inv_ia_[g], inv_ip_[g]) : 0.0;
  };
  const Vec3 xi = x[i];
  const double ri = radius[i];
  const SphereKin ki = kin[i];
  Vec3 F, T;
  double maxd = 0;
  for (int p = nlist_.row_start()[i]; p < p_end; ++p) {
    const int j = col[p];
    Vec3 d = xi - x[j];
    if (code[p] != NeighborList::kNoShift) d += shifts[code[p]];
    const double rj = radius[j], cut = ri + rj, d2 = dot(d, d);
    if (d2 < cut * cut) {
      const double dist = std::sqrt(d2), delta = cut - dist;
      if (delta > 0) {
        const Vec3 n = (1.0 / dist) * d;  // from j to i
        const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
        const SphereKin& kj = kin[j];
        double inv_m = ki.inv_m + kj.inv_m;
        if (point_mass) inv_m += rot(i, lever_[i] - ai * n, n) + rot(j, lever_[j] + aj * n, n);
        // Normal: the rotation adds nothing to the normal relative velocity of two spheres.
        const double fn = law.normal.force(delta, dot(ki.vp - kj.vp, n), 1.0 / inv_m);
        // Relative velocity of the contact points: v_i + w_i x (-a_i n) - v_j - w_j x (a_j n).
        const Vec3 vh = (ki.vh - kj.vh) - cross(ai * ki.wh + aj * kj.wh, n);
        const Vec3 vt = vh - dot(vh, n) * n;
        const Vec3 ft = law.tangential.update(hist[p], n, vt, dt, std::min(ki.mu, kj.mu), std::abs(fn));
        const Vec3 Fp = fn * n + ft;
        const Vec3 c = cross(n, ft);  // n x F: torques about the sphere centres are -a_i c, -a_j c
        F += Fp;
        T -= ai * c;
        // j's side, its torque about its body's centre: (lever_j + a_j n) x (-F).
        js[slot[p]] = {-Fp, clumps ? -(cross(lever[j], Fp) + aj * c) : (-aj) * c};
        pdelta[p] = delta;
        maxd = std::max(maxd, delta);
        continue;
      }
    }
    // Open: zero force, history reset (a pair that was open already holds zeros).
    if (fresh || pdelta[p] != 0) {
      js[slot[p]] = JSide{};
      hist[p] = Vec3{};
      pdelta[p] = 0;
    }
  }
  if (!planes_.empty() && i < static_cast<int>(n_grain_spheres_)) {
    for (std::uint32_t near = plane_near_[i]; near != 0; near &= near - 1) {
      Plane& pl = planes_[std::countr_zero(near)];
      const double h = plane_height(pl, xi), delta = ri - h;
      if (delta <= 0) {
        // Open: reset, unless already reset (a zero force implies a zero history: with F_n = 0
        // the Coulomb cap truncates the spring to zero).
        const Vec3 f = pl.force[i];
        if (f.x != 0 || f.y != 0 || f.z != 0) pl.history[i] = pl.force[i] = Vec3{};
        continue;
      }
      const Vec3 n = pl.spec.normal;  // from the wall to the sphere
      double inv_m = ki.inv_m;
      if (point_mass) inv_m += rot(i, lever_[i] - h * n, n);
      const double fn = law.normal.force(delta, dot(ki.vp, n), 1.0 / inv_m);
      const Vec3 vh = ki.vh - h * cross(ki.wh, n);
      const Vec3 vt = vh - dot(vh, n) * n;
      const Vec3 ft = law.tangential.update(pl.history[i], n, vt, dt, pl.spec.mu, std::abs(fn));
      const Vec3 Fp = fn * n + ft;
      pl.force[i] = Fp;
      F += Fp;
      T -= h * cross(n, ft);
      maxd = std::max(maxd, delta);
    }
  }
  sf_[i] = F;
  st_[i] = clumps ? T + cross(lever[i], F) : T;  // about the body's centre
  return maxd;
}

void System::sum_body(int b) {
  // Every term is a torque about the body's centre already (pair_row): the body's spheres and
  // their j sides are each one contiguous range.
  const int* trs = nlist_.tr_start().data();
  const JSide* js = jside_.data();
  Vec3 F = mass_[b] * setup_.gravity, T;
  const int first = first_sphere_[b], last = first + sphere_count_[b];
  for (int s = first; s < last; ++s) {
    F += sf_[s];
    T += st_[s];
  }
  for (int k = trs[first]; k < trs[last]; ++k) {
    F += js[k].force;
    T += js[k].torque;
  }
  f_[b] = F;
  t_[b] = T;
}

void System::sum_walls() {
  const int* trs = nlist_.tr_start().data();
  for (Bumpy& w : bumpy_) {
    Vec3 F;
    for (int s = w.first; s < w.first + w.count; ++s) F += sf_[s];
    for (int k = trs[w.first]; k < trs[w.first + w.count]; ++k) F += jside_[k].force;
    w.force = F;
  }
}

void System::compute_forces() {
  const int ns = static_cast<int>(radius_.size()), nb = static_cast<int>(x_.size());
  const std::size_t np = nlist_.col().size();
  jside_.resize(np);
  pdelta_.resize(np);
  double maxd = 0;
#pragma omp parallel if (ns > kParallelMin)
  {
#pragma omp for schedule(dynamic, kRowChunk) reduction(max : maxd)
    for (int i = 0; i < ns; ++i) maxd = std::max(maxd, pair_row(i, true));
#pragma omp for schedule(static) nowait
    for (int b = 0; b < nb; ++b) sum_body(b);
#pragma omp single nowait
    sum_walls();
  }
  max_overlap_ = maxd;
}

// ---- the step ----

void System::choose_team(int choice, double seconds) {
  Team& t = team_;
  if (t.gap == 0) t.next_probe = step_ + (t.gap = kFirstGap);
  if (t.probe_left > 0) {
    t.probe_seconds += seconds;
    if (--t.probe_left > 0) return;
    t.pace[choice] = t.probe_seconds / kTrialSteps;
    if (t.pace[choice] < t.pace[t.best]) {
      t.best = choice;
      t.gap = kFirstGap;
    } else {
      t.gap = std::min(2 * t.gap, kMaxGap);
    }
    t.next_probe = step_ + t.gap;
    return;
  }
  // Running mean over about 100 steps (steps with a list rebuild are left out by the caller).
  t.pace[choice] = t.pace[choice] == 0 ? seconds : 0.99 * t.pace[choice] + 0.01 * seconds;
  if (step_ >= t.next_probe) {
    t.probe_left = kTrialSteps;
    t.probe_seconds = 0;
  }
}


void System::step() {
  const int nb = static_cast<int>(x_.size()), ns = static_cast<int>(radius_.size());
  const double h = 0.5 * dt_, dt = dt_;
  const Domain& dom = setup_.domain;
  time_ += dt_;
  ++step_;
  const bool check = check_every_ == 1 || step_ % check_every_ == 0;
  const double limit2 = 0.25 * setup_.skin * setup_.skin;
  double moved2 = 0, wall_moved2 = 0, maxd = 0;
  bool bad = false, rebuilt = false;
  // One parallel region per step; its synchronisation points are the ends of the three
  // worksharing loops (positions complete, pair forces complete) and of the region.
  const int max_threads = omp_get_max_threads();
  const bool team_choice = ns > kParallelMin && max_threads > 1;
  const int choice = team_.probe_left > 0 ? 1 - team_.best : team_.best;
  const int threads = team_choice && choice == 1 ? max_threads : 1;
  const auto start = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    // Walls: first half-kick of a free wall, rigid motion, sphere positions and velocities.
#pragma omp single nowait
    {
      for (Bumpy& w : bumpy_) {
        if (w.spec.motion == WallMotion::kFreeZ) w.velocity.z += h * (w.force.z * w.inv_mass + setup_.gravity.z);
        if (w.spec.motion != WallMotion::kFixed) w.shift += dt * w.velocity;
      }
      wall_spheres();
      wall_moved2 = continue_spheres(static_cast<int>(n_grain_spheres_), ns);
      wall_velocities();
    }
    // Bodies: half-kick, drift, free rotation, sphere positions, velocities for the forces.
#pragma omp for schedule(static) reduction(max : moved2)
    for (int b = 0; b < nb; ++b) {
      v_[b] += (h * inv_mass_[b]) * f_[b];
      L_[b] += h * t_[b];
      const std::array<int, 3> image_before = image_[b];
      x_[b] = dom.wrap(x_[b] + dt * v_[b], &image_[b]);
      const std::array<int, 3>& image = image_[b];  // compared by component: no memcmp call per body
      if (image[0] != image_before[0] || image[1] != image_before[1] || image[2] != image_before[2]) follow_wrap(b, image_before);
      q_[b] = free_rotor(q_[b], L_[b], inv_ia_[b], inv_ip_[b], dt);
      const double d2 = place_body(b);
      moved2 = d2 == d2 ? std::max(moved2, d2) : HUGE_VAL;
    }
    // Every thread takes the same decision from the reduced values.
    const double moved = std::max(moved2, wall_moved2 == wall_moved2 ? wall_moved2 : HUGE_VAL);
    const bool finite = moved < HUGE_VAL;
    if (finite && check && moved > limit2) {
#pragma omp single
      {
        rebuilt = true;
        guard_rebuild_check();  // skin guard (checkpoint block)
        rebuild_list();
        guard_x_ = sx_;
        jside_.resize(nlist_.col().size());
        pdelta_.resize(nlist_.col().size());
      }
    }
    if (finite) {
      const bool fresh = check && moved > limit2;
#pragma omp for schedule(dynamic, kRowChunk) reduction(max : maxd)
      for (int i = 0; i < ns; ++i) maxd = std::max(maxd, pair_row(i, fresh));
      // Per-body sums, gravity and the second half-kick.
#pragma omp for schedule(static) nowait
      for (int b = 0; b < nb; ++b) {
        sum_body(b);
        v_[b] += (h * inv_mass_[b]) * f_[b];
        L_[b] += h * t_[b];
      }
#pragma omp single nowait
      {
        sum_walls();
        for (Bumpy& w : bumpy_) {
          if (w.spec.motion == WallMotion::kFreeZ) w.velocity.z += h * (w.force.z * w.inv_mass + setup_.gravity.z);
          // Power delivered to the grains by the wall: -(force on the wall) . v_wall.
          if (w.spec.motion != WallMotion::kFixed) wall_work_ -= dt * dot(w.force, w.velocity);
        }
      }
    } else {
#pragma omp single nowait
      bad = true;
    }
  }
  if (bad) throw DataError("minimal_dem: non-finite sphere position at step " + std::to_string(step_));
  if (threads > 1) ++parallel_steps_;
  if (team_choice && !rebuilt) choose_team(choice, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  max_overlap_ = maxd;
  if (!std::isfinite(max_overlap_)) throw DataError("minimal_dem: non-finite overlap at step " + std::to_string(step_));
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
      const double delta = radius_[s] - plane_height(pl, static_cast<int>(s));
      if (delta > 0) e += 0.5 * kn * delta * delta + 0.5 * kt * dot(pl.history[s], pl.history[s]);
    }
  return e;
}

double System::max_overlap() const { return max_overlap_; }

std::int64_t System::contacts() const {
  std::int64_t c = 0;
  for (double d : pdelta_) c += d > 0;
  for (const Plane& pl : planes_)
    for (std::size_t s = 0; s < n_grain_spheres_; ++s) c += radius_[s] > plane_height(pl, static_cast<int>(s));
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

// ---- checkpoint state ----
// (system.h: State, restore, the skin guard and the gravity term of the energy ledger.)

void System::set_gravity(Vec3 g) {
  // The potential energy -M g . x jumps by -M (g_new - g_old) . x: book it as work put in.
  const Vec3 dg = g - setup_.gravity;
  double jump = 0;
  for (std::size_t b = 0; b < x_.size(); ++b) jump -= mass_[b] * dot(dg, unwrapped_position(b));
  gravity_work_ += jump;
  setup_.gravity = g;
}

void System::set_neighbor_check_every(int k) {
  if (k < 1) throw UsageError("minimal_dem: the neighbour-list check interval must be >= 1 step (got " + std::to_string(k) + ")");
  check_every_ = k;
}

void System::guard_rebuild_check() {
  const Domain& dom = setup_.domain;
  const int ns = static_cast<int>(sx_.size());
  if (guard_x_.size() != sx_.size()) return;
  double d2max = 0;
  for (int s = 0; s < ns; ++s) {
    const Vec3 d = dom.min_image(sx_[s] - guard_x_[s]);
    d2max = std::max(d2max, dot(d, d));
  }
  const double half = 0.5 * setup_.skin, dmax = std::sqrt(d2max);
  if (dmax <= half) return;
  // The largest displacement of any sphere in the last step: translation dt |v| plus the
  // rotation of the axis by dt |L|/I_p (the spin about the axis does not move axis spheres).
  double bound = 0;
  for (std::size_t b = 0; b < x_.size(); ++b) {
    double reach = 0;
    for (int s = first_sphere_[b]; s < first_sphere_[b] + sphere_count_[b]; ++s) reach = std::max(reach, std::abs(offset_[s]));
    bound = std::max(bound, dt_ * (norm(v_[b]) + reach * norm(L_[b]) * inv_ip_[b]));
  }
  for (const Bumpy& w : bumpy_)
    if (w.spec.motion != WallMotion::kFixed) bound = std::max(bound, dt_ * norm(w.velocity));
  if (dmax <= half + bound * (1 + 1e-9) + 1e-12) return;
  if (guard_.events == 0) {
    guard_.first_time = time_;
    guard_.first_displacement = dmax;
    guard_.first_step_bound = bound;
  }
  ++guard_.events;
  guard_.worst_displacement = std::max(guard_.worst_displacement, dmax);
}

System::State System::state() const {
  State s;
  s.time = time_;
  s.step = step_;
  s.wall_work = wall_work_;
  s.gravity_work = gravity_work_;
  s.max_overlap = max_overlap_;
  s.gravity = setup_.gravity;
  s.x = x_, s.v = v_, s.L = L_, s.f = f_, s.t = t_;
  s.q = q_;
  s.image = image_;
  s.pair_delta = pdelta_;
  for (const Plane& p : planes_) {
    s.plane_history.insert(s.plane_history.end(), p.history.begin(), p.history.end());
    s.plane_force.insert(s.plane_force.end(), p.force.begin(), p.force.end());
  }
  for (const Bumpy& w : bumpy_) {
    s.wall_motion.push_back(static_cast<int>(w.spec.motion));
    s.wall_shift.push_back(w.shift);
    s.wall_velocity.push_back(w.velocity);
    s.wall_velocity_pred.push_back(w.velocity_pred);
    s.wall_force.push_back(w.force);
    s.wall_inv_mass.push_back(w.inv_mass);
  }
  s.nlist = nlist_.state();
  s.guard_x = guard_x_;
  s.guard = guard_;
  return s;
}

void System::restore(const State& s) {
  const std::size_t nb = x_.size(), ns = radius_.size(), nw = bumpy_.size(), npl = planes_.size() * n_grain_spheres_;
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw DataError("minimal_dem: the state to restore does not fit this system (" + what + ")");
  };
  for (const auto* v : {&s.x, &s.v, &s.L, &s.f, &s.t}) need(v->size() == nb, "bodies");
  need(s.q.size() == nb && s.image.size() == nb, "bodies");
  need(s.plane_history.size() == npl && s.plane_force.size() == npl, "plane walls");
  need(s.wall_motion.size() == nw && s.wall_shift.size() == nw && s.wall_velocity.size() == nw &&
           s.wall_velocity_pred.size() == nw && s.wall_force.size() == nw && s.wall_inv_mass.size() == nw,
       "bumpy walls");
  need(s.nlist.x_at_build.size() == ns && s.nlist.row_start.size() == ns + 1 && s.guard_x.size() == ns, "spheres");
  need(s.nlist.col.size() == s.nlist.history.size() && s.pair_delta.size() == s.nlist.col.size() &&
           static_cast<std::size_t>(s.nlist.row_start.back()) == s.nlist.col.size(),
       "neighbour pairs");
  for (int j : s.nlist.col) need(j >= 0 && static_cast<std::size_t>(j) < ns, "neighbour index");
  for (int m : s.wall_motion) need(m >= 0 && m <= static_cast<int>(WallMotion::kFreeZ), "wall motion");
  time_ = s.time;
  step_ = s.step;
  wall_work_ = s.wall_work;
  gravity_work_ = s.gravity_work;
  max_overlap_ = s.max_overlap;
  setup_.gravity = s.gravity;
  x_ = s.x, v_ = s.v, L_ = s.L, f_ = s.f, t_ = s.t;
  q_ = s.q;
  image_ = s.image;
  for (std::size_t p = 0; p < planes_.size(); ++p) {
    const auto first = static_cast<std::ptrdiff_t>(p * n_grain_spheres_), last = first + static_cast<std::ptrdiff_t>(n_grain_spheres_);
    planes_[p].history.assign(s.plane_history.begin() + first, s.plane_history.begin() + last);
    planes_[p].force.assign(s.plane_force.begin() + first, s.plane_force.begin() + last);
  }
  for (std::size_t w = 0; w < nw; ++w) {
    Bumpy& b = bumpy_[w];
    b.spec.motion = static_cast<WallMotion>(s.wall_motion[w]);
    b.shift = s.wall_shift[w];
    b.velocity = s.wall_velocity[w];
    b.velocity_pred = s.wall_velocity_pred[w];
    b.force = s.wall_force[w];
    b.inv_mass = s.wall_inv_mass[w];
  }
  nlist_.restore(s.nlist);
  mark_plane_candidates();  // from the restored build positions, as at the build
  guard_x_ = s.guard_x;
  guard_ = s.guard;
  expand_spheres();  // sx_, lever_, axis_, the sphere images from x_, q_, the wall shifts and the list
  pdelta_ = s.pair_delta;
  jside_.assign(pdelta_.size(), JSide{});
}

// ---- end of checkpoint state ----

}  // namespace rodflow::dem
