// physics/linear_contact: the damping ratio from the restitution coefficient, gamma_n in both
// forms and the contact time of the linear spring-dashpot (paper Sec. II), against closed forms.
#include "rodflow/physics/linear_contact.h"

#include <cmath>
#include <numbers>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::physics {
namespace {

constexpr double kRoundOff = 1e-14;     // a few operations on O(1) doubles
constexpr double kFiveDigits = 5e-6;    // the paper-quoted zeta(0.7) = 0.11281 has five digits

TEST(LinearContact, DampingRatioFromRestitution) {
  EXPECT_NEAR(damping_ratio(0.7), 0.11281, kFiveDigits);
  EXPECT_EQ(damping_ratio(1.0), 0.0);  // elastic: no damping
  // At e = exp(-pi), ln e = -pi: zeta = pi / sqrt(2 pi^2) = 1/sqrt(2).
  EXPECT_TRUE(test::near_relative(damping_ratio(std::exp(-std::numbers::pi)), 1 / std::sqrt(2.0), kRoundOff));
}

TEST(LinearContact, NormalDampingBothForms) {
  const double m = 1.1875, kn = 5e6, zeta = damping_ratio(0.7);
  EXPECT_EQ(normal_damping(m, kn, zeta, 0.0), 2.0 * zeta * std::sqrt(m * kn));
  EXPECT_EQ(normal_damping(m, kn, zeta, 3.0), m * 3.0);  // the rate form wins when rate > 0
}

TEST(LinearContact, ContactTime) {
  const double m = 2.0, kn = 5e6;
  // Undamped: half the period of sqrt(kn/m).
  EXPECT_TRUE(test::near_relative(contact_time(m, kn, 0.0), std::numbers::pi * std::sqrt(m / kn), kRoundOff));
  // Damped by e: the rebound lasts pi / (omega0 sqrt(1 - zeta^2)).
  const double zeta = damping_ratio(0.7), gamma = normal_damping(m, kn, zeta, 0.0);
  EXPECT_TRUE(test::near_relative(contact_time(m, kn, gamma),
                                  std::numbers::pi * std::sqrt(m / kn) / std::sqrt(1 - zeta * zeta), kRoundOff));
  // Critically damped or beyond: no rebound.
  EXPECT_THROW(contact_time(m, kn, 2.0 * std::sqrt(m * kn)), DataError);
}

}  // namespace
}  // namespace rodflow::physics
