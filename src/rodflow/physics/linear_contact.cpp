// Damping ratio from the restitution coefficient and contact time of the linear spring-dashpot
// (paper Sec. II; linear_contact.h).
#include "rodflow/physics/linear_contact.h"

#include <numbers>
#include <string>

#include "rodflow/common/error.h"

namespace rodflow::physics {

double damping_ratio(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

double contact_time(double m_eff, double kn, double gamma) {
  const double w2 = kn / m_eff - std::pow(gamma / (2.0 * m_eff), 2);
  if (!(w2 > 0)) throw DataError("scene: the contact is overdamped (no rebound) at effective mass " + std::to_string(m_eff));
  return std::numbers::pi / std::sqrt(w2);
}

}  // namespace rodflow::physics
