// Dump units (dump_units.h): one division per column, in place.
#include "rodflow/io/dump_units.h"

#include <cmath>

#include "rodflow/common/error.h"
#include "rodflow/geometry/clump_template.h"

namespace rodflow::io {

std::string to_string(DumpUnits units) { return units == DumpUnits::kSi ? "si" : "reduced"; }

DumpUnits dump_units_from_string(const std::string& text) {
  if (text == "reduced") return DumpUnits::kReduced;
  if (text == "si") return DumpUnits::kSi;
  throw UsageError("--units must be reduced or si, not '" + text + "'");
}

double SiScale::time() const { return std::sqrt(diameter / gravity); }
double SiScale::velocity() const { return std::sqrt(gravity * diameter); }
double SiScale::angular_velocity() const { return std::sqrt(gravity / diameter); }
double SiScale::force() const { return mass * gravity; }

double sphere_mass(double diameter, double density) {
  return density * geometry::kPi * diameter * diameter * diameter / 6.0;
}

namespace {
void divide(std::vector<double>& values, double by) {
  for (double& v : values) v /= by;
}
}  // namespace

void kinematics_to_reduced(DumpFrame& f, const SiScale& s) {
  divide(f.x, s.diameter);
  for (int a = 0; a < 3; ++a) {
    f.lo[a] /= s.diameter;
    f.hi[a] /= s.diameter;
  }
  divide(f.radius, s.diameter);
  divide(f.v, s.velocity());
  divide(f.omega, s.angular_velocity());
}

void dynamics_to_reduced(DumpFrame& f, const SiScale& s) {
  divide(f.f, s.force());
  divide(f.mass, s.mass);
}

}  // namespace rodflow::io
