// Orientation statistics: long axes, axial means and the three S definitions (orientation.h; paper Eq. 1).
#include "rodflow/analysis/orientation.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace rodflow::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::array<double, 3> long_axis(std::span<const double, 4> q) {
  const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  const double s = n2 > 0.0 ? 2.0 / n2 : 0.0;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  // First column of the rotation matrix of q.
  return {1.0 - s * (y * y + z * z), s * (x * y + w * z), s * (x * z - w * y)};
}

double fold_axial_deg(double theta) {
  double t = std::fmod(theta, 180.0);  // (-180, 180)
  if (t > 90.0) t -= 180.0;
  if (t <= -90.0) t += 180.0;
  return t;
}

double theta_deg(const std::array<double, 3>& u) { return fold_axial_deg(std::atan2(u[2], u[0]) * kRadToDeg); }

void OrientationMoments::add(const std::array<double, 3>& u) {
  // cos 2theta and sin 2theta of the xz projection without trigonometric calls.
  const double r2 = u[0] * u[0] + u[2] * u[2];
  n += 1.0;
  if (r2 > 0.0) {
    c2 += (u[0] * u[0] - u[2] * u[2]) / r2;
    s2 += 2.0 * u[0] * u[2] / r2;
  }
  uu[0] += u[0] * u[0];
  uu[1] += u[1] * u[1];
  uu[2] += u[2] * u[2];
  uu[3] += u[0] * u[1];
  uu[4] += u[0] * u[2];
  uu[5] += u[1] * u[2];
}

void OrientationMoments::merge(const OrientationMoments& o) {
  n += o.n;
  c2 += o.c2;
  s2 += o.s2;
  for (int i = 0; i < 6; ++i) uu[i] += o.uu[i];
}

OrientationMoments OrientationMoments::mirrored() const {
  OrientationMoments m = *this;
  m.s2 = -s2;
  m.uu[4] = -uu[4];  // xz
  m.uu[5] = -uu[5];  // yz
  return m;
}

double OrientationMoments::s2d() const { return n > 0.0 ? std::hypot(c2, s2) / n : kNaN; }

double OrientationMoments::theta_bar_deg() const {
  if (n <= 0.0) return kNaN;
  return fold_axial_deg(0.5 * std::atan2(s2, c2) * kRadToDeg);
}

double OrientationMoments::S_planar() const { return n > 0.0 ? 0.25 * (1.0 + 3.0 * s2d()) : kNaN; }

double OrientationMoments::S_director3d() const {
  if (n <= 0.0) return kNaN;
  const double tb = 0.5 * std::atan2(s2, c2);
  const double c = std::cos(tb), s = std::sin(tb);
  const double un2 = (uu[0] * c * c + uu[2] * s * s + 2.0 * uu[4] * c * s) / n;
  return 0.5 * (3.0 * un2 - 1.0);
}

double OrientationMoments::S_qtensor() const {
  if (n <= 0.0) return kNaN;
  Eigen::Matrix3d q;
  q << uu[0], uu[3], uu[4], uu[3], uu[1], uu[5], uu[4], uu[5], uu[2];
  q = 1.5 * q / n - 0.5 * Eigen::Matrix3d::Identity();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(q, Eigen::EigenvaluesOnly);
  return es.eigenvalues()(2);
}

double OrientationMoments::S(OrderParameter d) const {
  switch (d) {
    case OrderParameter::kPlanar: return S_planar();
    case OrderParameter::kDirector3d: return S_director3d();
    case OrderParameter::kQtensor: return S_qtensor();
  }
  return kNaN;
}

}  // namespace rodflow::analysis
