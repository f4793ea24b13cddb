// The linear spring-dashpot contact of the paper (Sec. II): F_n = k_n delta - gamma_n delta_dot,
// with delta the overlap and delta_dot the separation rate, a tangential history spring of
// stiffness k_t = 2 k_n / 7 capped by Coulomb friction, and gamma_n set by the normal
// restitution coefficient e (e = 0.7 in the paper) or, as LIGGGHTS's hooke/stiffness model
// does, by a rate gamma_n = m_eff * rate.
//
// One place for the damping coefficient and the contact time, used by the scene validation
// (the dt limits, scene/) and by the engine's contact law (minimal_dem/contact_law.h): for a
// damped oscillator of mass m_eff,
//   zeta    = -ln e / sqrt(pi^2 + ln^2 e)          (damping ratio for restitution e)
//   gamma_n = 2 zeta sqrt(m_eff k_n)               (or m_eff * rate when rate > 0)
//   t_c     = pi / sqrt(k_n/m_eff - (gamma_n / (2 m_eff))^2)
// Units: the paper's reduced units (d, m, sqrt(d/g)); docs/conventions.md.
#pragma once
#include <cmath>

namespace rodflow::physics {

// k_t / k_n of the paper (Sec. II).
inline constexpr double kPaperTangentialRatio = 2.0 / 7.0;

// zeta for the restitution coefficient e (0 < e <= 1; zeta = 0 at e = 1).
double damping_ratio(double restitution);

// gamma_n, force per unit normal velocity, for a contact of effective mass m_eff: the rate
// form m_eff * rate when rate > 0, else 2 zeta sqrt(m_eff k_n). Inline: the engine evaluates
// it for every contact of every step.
inline double normal_damping(double m_eff, double kn, double zeta, double rate) {
  return rate > 0 ? m_eff * rate : 2.0 * zeta * std::sqrt(m_eff * kn);
}

// Duration of one contact of effective mass m_eff (half the damped period). Throws DataError
// when the contact is overdamped (no rebound).
double contact_time(double m_eff, double kn, double gamma);

}  // namespace rodflow::physics
