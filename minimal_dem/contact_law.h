// The paper's contact law (Sec. II) as small sub-models, each testable alone (after LAMMPS
// GRANULAR granular_model.h: normal, damping, tangential parts in one plain table):
//   normal      F_n = k_n delta + gamma_n d(delta)/dt  (linear spring-dashpot; repulsive
//               positive, the dashpot opposes the relative normal motion. The paper writes
//               F_n = k_n delta - gamma_n delta_dot with delta_dot the separation rate.)
//   damping     gamma_n = 2 zeta sqrt(m_eff k_n), zeta = -ln e / sqrt(pi^2 + ln^2 e), or
//               LIGGGHTS hooke/stiffness: gamma_n = m_eff * gamman_rate (one implementation,
//               physics/linear_contact.h, shared with the scene's dt limits)
//   tangential  linear history spring F_t = -k_t xi, k_t = 2 k_n / 7, |F_t| <= mu |F_n| with the
//               spring truncated while sliding (xi = -F_t/k_t), no tangential dashpot; xi is
//               rotated into the current tangent plane (length kept) before each increment.
//   eff. mass   translational M1 M2/(M1+M2) (LIGGGHTS) or the contact-point mass
//               1/(sum_b 1/M_b + (r_b x n).I_b^-1 (r_b x n)) (Berry, Zhang, Haeri, Powder
//               Technol. 416 (2023) 118209).
#pragma once
#include "minimal_dem/vec3.h"
#include "rodflow/physics/linear_contact.h"
#include "rodflow/scene/scene.h"

namespace rodflow::dem {

struct NormalSpringDashpot {
  double kn = 5e6;
  double zeta = 0.0;         // damping ratio from e (used when rate == 0)
  double rate = 0.0;         // LIGGGHTS gamman (1/time), used when > 0
  double gamma(double m_eff) const { return physics::normal_damping(m_eff, kn, zeta, rate); }
  // Scalar normal force along n (positive = repulsive); delta > 0 overlap, vn = relative
  // normal velocity (v_i - v_j) . n with n pointing from j to i (vn < 0 approaching).
  double force(double delta, double vn, double m_eff) const { return kn * delta - gamma(m_eff) * vn; }
};

struct TangentialHistorySpring {
  double kt = 5e6 * 2.0 / 7.0;
  // Updates the history xi for the tangential relative velocity vt over dt and returns F_t
  // (force on i); fn_abs = |F_n|, mu the friction coefficient.
  Vec3 update(Vec3& xi, Vec3 n, Vec3 vt, double dt, double mu, double fn_abs) const {
    // Rotate the stored displacement into the current tangent plane, keeping its length.
    const double before = dot(xi, xi);
    if (before > 0) {
      xi -= dot(xi, n) * n;
      const double after = dot(xi, xi);
      if (after > 0) xi = std::sqrt(before / after) * xi;
    }
    xi += dt * vt;
    Vec3 ft = (-kt) * xi;
    const double cap = mu * fn_abs, f2 = dot(ft, ft);
    if (f2 > cap * cap) {
      ft = (cap / std::sqrt(f2)) * ft;  // Coulomb: slide, truncate the spring
      xi = (-1.0 / kt) * ft;
    }
    return ft;
  }
};

// Contact law settings for one run.
struct ContactLaw {
  NormalSpringDashpot normal;
  TangentialHistorySpring tangential;
  scene::EffectiveMass effective_mass = scene::EffectiveMass::kTranslational;
  scene::DampingVelocity damping_velocity = scene::DampingVelocity::kPredicted;

  static ContactLaw from_scene(const scene::Scene& s);
};

// (r x n) . I^-1 (r x n) for an axisymmetric body (axis a, moments I_axial, I_perp): the
// rotational part of the contact-point inverse mass.
inline double rotational_inverse_mass(Vec3 r, Vec3 n, Vec3 a, double inv_axial, double inv_perp) {
  const Vec3 u = cross(r, n);
  const double ua = dot(u, a);
  return inv_perp * dot(u, u) + (inv_axial - inv_perp) * ua * ua;
}

// I^-1 L for an axisymmetric body in the space frame.
inline Vec3 angular_velocity(Vec3 L, Vec3 a, double inv_axial, double inv_perp) {
  return inv_perp * L + ((inv_axial - inv_perp) * dot(L, a)) * a;
}

}  // namespace rodflow::dem
