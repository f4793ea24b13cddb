// Contact forces (paper Sec. II, contact_law.h) over the half Verlet list: per row i, the pair
// forces (a squared-distance test first), summed at once for sphere i and stored for j in the
// list's transposed order (a scattered write instead of a scattered read), then the flat walls
// within reach of i; per body and per bumpy wall, the sums over its spheres and their j sides.
// Every sum runs in a fixed order: results are bit-identical for any thread count. This is the
// engine's hot path: raw pointers, taken once for a thread's whole range of rows (taken per row,
// they cost 11% of a 1500-sphere step), no indirection per pair.
#include "minimal_dem/system.h"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "minimal_dem/thread_team.h"

namespace rodflow::dem {

double System::pair_rows(int first, int last, bool fresh) {
  const ContactLaw& law = setup_.law;
  const bool point_mass = law.effective_mass == scene::EffectiveMass::kContactPoint;
  const double dt = dt_;
  // Raw pointers: the stores below cannot alias the members, so nothing is reloaded per row or pair.
  ListedPair* __restrict pairs = nlist_.pairs().data();
  const Vec3* __restrict shifts = nlist_.shifts().data();
  const Vec3* __restrict x = sx_.data();
  const Vec3* __restrict lever = lever_.data();
  const bool clumps = clumps_;
  const double* __restrict radius = radius_.data();
  const SphereKin* __restrict kin = kin_.data();
  JSide* __restrict js = jside_.data();
  // Rotational part of the contact-point inverse mass of sphere s's body at lever r.
  auto rot = [&](int s, Vec3 r, Vec3 n) {
    const int g = group_[s];
    return g >= 0 ? rotational_inverse_mass(r, n, axis_[g], inv_ia_[g], inv_ip_[g]) : 0.0;
  };
  double overlap = 0;
  for (int i = first; i < last; ++i) {
    const int p_end = nlist_.row_start()[i + 1];
    const Vec3 xi = x[i];
    const double ri = radius[i];
    const SphereKin& ki = kin[i];  // read as needed: a row without contacts uses its velocities not at all
    Vec3 F, T;
    double maxd = 0;
    for (int p = nlist_.row_start()[i]; p < p_end; ++p) {
      ListedPair& pair = pairs[p];
      const int j = pair.j;
      Vec3 d = xi - x[j];
      if (pair.shift_code != NeighborList::kNoShift) d += shifts[pair.shift_code];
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
          const Vec3 ft = law.tangential.update(pair.history, n, vt, dt, std::min(ki.mu, kj.mu), std::abs(fn));
          const Vec3 Fp = fn * n + ft;
          const Vec3 c = cross(n, ft);  // n x F: torques about the sphere centres are -a_i c, -a_j c
          F += Fp;
          T -= ai * c;
          // j's side, its torque about its body's centre: (lever_j + a_j n) x (-F).
          js[pair.tr_slot] = {-Fp, clumps ? -(cross(lever[j], Fp) + aj * c) : (-aj) * c};
          pair.overlap = delta;
          maxd = std::max(maxd, delta);
          continue;
        }
      }
      // Open: zero force, history reset (a pair that was open already holds zeros).
      if (fresh || pair.overlap != 0) {
        js[pair.tr_slot] = JSide{};
        pair.history = Vec3{};
        pair.overlap = 0;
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
    overlap = std::max(overlap, maxd);
  }
  return overlap;
}

void System::sum_bodies(int first_body, int last_body, bool kick) {
  // Every term is a torque about the body's centre already (pair_rows): the body's spheres and
  // their j sides are each one contiguous range.
  const int* trs = nlist_.tr_start().data();
  const JSide* js = jside_.data();
  const Vec3 g = setup_.gravity;
  const double h = 0.5 * dt_;
  for (int b = first_body; b < last_body; ++b) {
    Vec3 F = mass_[b] * g, T;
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
    if (kick) {
      v_[b] += (h * inv_mass_[b]) * F;
      L_[b] += h * T;
    }
  }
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
  jside_.resize(nlist_.pair_count());
  double maxd = 0;
#pragma omp parallel if (ns > kParallelMin)
  {
#pragma omp for schedule(static) reduction(max : maxd)
    for (int i = 0; i < ns; ++i) maxd = std::max(maxd, pair_rows(i, i + 1, true));
#pragma omp for schedule(static) nowait
    for (int b = 0; b < nb; ++b) sum_bodies(b, b + 1, false);
#pragma omp single nowait
    sum_walls();
  }
  max_overlap_ = maxd;
}

}  // namespace rodflow::dem
