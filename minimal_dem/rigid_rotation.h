// Exact torque-free rotation of an axisymmetric rigid body over one step: the free-rotor
// sub-step of the engine's kick - free rotor - kick splitting (NO_SQUISH, Miller et al.,
// J. Chem. Phys. 116 (2002) 8649, with its sub-steps replaced by the closed form that holds for
// a symmetric top). Quaternions as in vec3.h; every factor is a unit quaternion, so |q| = 1 is
// kept up to round-off, which renormalised() removes. Header only: called once per body and step
// (free_rotor_block: a block of bodies at once).
#pragma once
#include <cmath>

#include "minimal_dem/vec3.h"

// The next loop's iterations are independent (for the vectorizer).
#if defined(__clang__)
#define RODFLOW_INDEPENDENT_ITERATIONS _Pragma("clang loop vectorize(enable)")
#elif defined(__GNUC__)
#define RODFLOW_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#else
#define RODFLOW_INDEPENDENT_ITERATIONS
#endif

namespace rodflow::dem {

// sin(h)/h and cos(h) from h^2, by their Taylor series, for h^2 < 1e-4 (every step of a run:
// omega dt ~ 1e-4): the first omitted terms, h^8/9! < 3e-22 and h^10/10! < 3e-27, are far below one
// ulp, and the series costs a fraction of a libm sincos (and needs no sqrt for h).
inline constexpr double kSeriesMaxH2 = 1e-4;
inline double sinc_series(double h2) { return 1 - h2 * (1.0 / 6) * (1 - h2 * (1.0 / 20) * (1 - h2 * (1.0 / 42))); }
inline double cos_series(double h2) {
  return 1 - h2 * 0.5 * (1 - h2 * (1.0 / 12) * (1 - h2 * (1.0 / 30) * (1 - h2 * (1.0 / 56))));
}

// q times the rotation (c, s, 0, 0) about the body x axis, c = cos h, s = sin h: the quaternion
// product with the zero terms left out.
inline Quat times_x_rotation(Quat q, double s, double c) {
  return {q.w * c - q.x * s, q.w * s + q.x * c, q.y * c + q.z * s, q.z * c - q.y * s};
}

// q times the rotation by angle about the body x axis, h = angle/2.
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
  return times_x_rotation(q, s, c);
}

// Unit quaternion q(1 + eps), renormalised: one Newton step for 1/sqrt(|q|^2) while |eps| is
// at round-off level (error O(eps^2)), the exact division otherwise.
inline constexpr double kNewtonMaxEps = 1e-8;
inline double norm2(Quat q) { return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z; }
inline Quat scaled(Quat q, double f) { return {q.w * f, q.x * f, q.y * f, q.z * f}; }
inline Quat renormalised(Quat q) {
  const double n2 = norm2(q);
  return scaled(q, std::abs(n2 - 1) < kNewtonMaxEps ? 1.5 - 0.5 * n2 : 1.0 / std::sqrt(n2));
}

// Free rotation of an axisymmetric rigid body over dt, exact: with L fixed in space and axis a,
// omega = L/I_p + (1/I_a - 1/I_p)(L.a) a, i.e. a rotation at |L|/I_p about L (space frame)
// composed with a spin (1/I_a - 1/I_p)(L.a) about the body axis. Both factors are unit
// quaternions, so |q| = 1 is kept (renormalised against round-off). The space factor is
// (cos h, sin(h) L/|L|) with h = |L| dt / (2 I_p): for small h, sin(h)/|L| = dt/(2 I_p) sinc(h),
// so neither |L| nor a division is needed.
inline Quat free_rotor(Quat q, Vec3 L, double inv_ia, double inv_ip, double dt) {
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

// free_rotor for n <= kRotorBlock bodies at once, q[k] <- free_rotor(q[k], L[k], ...): the
// series branch and the Newton renormalisation for all of them as one loop over lanes of plain
// arrays, without a branch (so that the compiler turns it into vector instructions: a sqrt in
// the loop kept it scalar), then the scalar free_rotor again for every body that needs another
// branch (L = 0, an angle beyond the series' range, |q|^2 - 1 beyond round-off). Each lane does
// the scalar code's operations in the same order; the vector code may fuse other multiply-adds
// than the scalar one, so the two paths agree to round-off, and a body takes the same path
// whatever the thread count.
inline constexpr int kRotorBlock = 16;
inline void free_rotor_block(Quat* q, const Vec3* L, const double* inv_ia, const double* inv_ip, int n, double dt) {
  alignas(64) double w[kRotorBlock], x[kRotorBlock], y[kRotorBlock], z[kRotorBlock];
  alignas(64) double lx[kRotorBlock], ly[kRotorBlock], lz[kRotorBlock], ia[kRotorBlock], ip[kRotorBlock];
  alignas(64) double ow[kRotorBlock], ox[kRotorBlock], oy[kRotorBlock], oz[kRotorBlock];
  alignas(64) int other[kRotorBlock];
  for (int k = 0; k < kRotorBlock; ++k) {  // lanes beyond n: a body at rest, not used
    const bool used = k < n;
    w[k] = used ? q[k].w : 1, x[k] = used ? q[k].x : 0, y[k] = used ? q[k].y : 0, z[k] = used ? q[k].z : 0;
    lx[k] = used ? L[k].x : 0, ly[k] = used ? L[k].y : 0, lz[k] = used ? L[k].z : 0;
    ia[k] = used ? inv_ia[k] : 1, ip[k] = used ? inv_ip[k] : 1;
  }
  // Always every lane: each body goes through the same vector instructions whatever n is (a
  // loop of n iterations would leave a remainder to other code, which may fuse differently).
  // Marked as free of dependences rather than `omp simd`: GCC 12 leaves the loop scalar under
  // `omp simd` ("no vectype") and vectorizes it, 8 lanes at a time, as a plain loop.
  RODFLOW_INDEPENDENT_ITERATIONS
  for (int k = 0; k < kRotorBlock; ++k) {
    const Quat qk{w[k], x[k], y[k], z[k]};
    const Vec3 Lk{lx[k], ly[k], lz[k]};
    const double l2 = dot(Lk, Lk);
    const double hdt = 0.5 * ip[k] * dt, h2 = l2 * hdt * hdt;
    const Quat space{cos_series(h2), hdt * sinc_series(h2) * Lk.x, hdt * sinc_series(h2) * Lk.y, hdt * sinc_series(h2) * Lk.z};
    const Vec3 a = body_x(qk);
    const double angle = (ia[k] - ip[k]) * dot(Lk, a) * dt, ha = 0.5 * angle, ha2 = ha * ha;
    const double sa = ha * sinc_series(ha2), ca = cos_series(ha2);
    const Quat r = times_x_rotation(space * qk, sa, ca);
    const double n2 = norm2(r);
    const Quat o = scaled(r, 1.5 - 0.5 * n2);
    ow[k] = o.w, ox[k] = o.x, oy[k] = o.y, oz[k] = o.z;
    other[k] = (l2 == 0) | !(h2 < kSeriesMaxH2) | !(ha2 < kSeriesMaxH2) | !(std::abs(n2 - 1) < kNewtonMaxEps);
  }
  for (int k = 0; k < n; ++k) q[k] = other[k] ? free_rotor(q[k], L[k], inv_ia[k], inv_ip[k], dt) : Quat{ow[k], ox[k], oy[k], oz[k]};
}

}  // namespace rodflow::dem
