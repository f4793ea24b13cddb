// Observables of the engine's current state, computed on call (system.h): kinetic,
// rotational, potential and elastic energies (the energy ledger's terms), the largest overlap,
// the contact count, the total momentum and the wall reports.
#include "minimal_dem/system.h"

namespace rodflow::dem {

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
  for (const ListedPair& p : nlist_.pairs())
    if (p.overlap > 0) e += 0.5 * kn * p.overlap * p.overlap + 0.5 * kt * dot(p.history, p.history);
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
  for (const ListedPair& p : nlist_.pairs()) c += p.overlap > 0;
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

}  // namespace rodflow::dem
