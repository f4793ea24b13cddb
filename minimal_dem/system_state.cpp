// The engine's checkpoint state (system.h: State, restore), the skin guard that checks every
// Verlet-list rebuild, and the gravity changes booked in the energy ledger (gravity_work).
#include "minimal_dem/system.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "rodflow/common/error.h"

namespace rodflow::dem {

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
  for (const ListedPair& p : nlist_.pairs()) s.pair_delta.push_back(p.overlap);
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
  for (std::size_t p = 0; p < s.pair_delta.size(); ++p) nlist_.pairs()[p].overlap = s.pair_delta[p];
  jside_.assign(nlist_.pair_count(), JSide{});
}

}  // namespace rodflow::dem
