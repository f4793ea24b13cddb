#include "rodflow/schema/trajectory.h"

#include <pwd.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>

#include "rodflow/common/error.h"

namespace rodflow::schema {

std::string author_from_environment() {
  for (const char* name : {"USER", "LOGNAME"})
    if (const char* v = std::getenv(name); v && *v) return v;
  if (const passwd* pw = getpwuid(getuid()); pw && pw->pw_name && *pw->pw_name) return pw->pw_name;
  return "unknown";
}

std::string to_string(Boundary b) { return b == Boundary::kPeriodic ? "periodic" : "none"; }

Boundary boundary_from_string(const std::string& s) {
  if (s == "periodic") return Boundary::kPeriodic;
  if (s == "none") return Boundary::kNone;
  throw DataError("unknown box boundary '" + s + "' (expected periodic or none)");
}

double SceneParameters::number(const std::string& key, double fallback) const {
  auto it = numbers.find(key);
  return it == numbers.end() ? fallback : it->second;
}

std::string SceneParameters::string(const std::string& key, const std::string& fallback) const {
  auto it = strings.find(key);
  return it == strings.end() ? fallback : it->second;
}

bool TrajectoryHeader::any_periodic() const {
  for (Boundary b : boundary)
    if (b == Boundary::kPeriodic) return true;
  return false;
}

void TrajectoryHeader::validate() const {
  const std::size_t n = id.size();
  if (species.size() != n || mass.size() != n || inertia.size() != 3 * n)
    throw DataError("trajectory header: body arrays disagree in size (id " + std::to_string(n) + ", species " +
                    std::to_string(species.size()) + ", mass " + std::to_string(mass.size()) + ", inertia/3 " +
                    std::to_string(inertia.size() / 3) + ")");
  for (std::int32_t s : species)
    if (s < 0 || static_cast<std::size_t>(s) >= templates.size())
      throw DataError("trajectory header: species " + std::to_string(s) + " has no template");
}

void Frame::resize(const TrajectoryHeader& header) {
  const std::size_t n = header.bodies();
  position.assign(3 * n, 0.0);
  velocity.assign(3 * n, 0.0);
  orientation.assign(4 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) orientation[4 * i] = 1.0;
  angular_velocity.assign(3 * n, 0.0);
  image.assign(header.any_periodic() ? 3 * n : 0, 0);
  walls.assign(header.walls.size(), WallState{});
  observables.assign(header.observables.size(), 0.0);
}

namespace {
void check_finite(const std::vector<double>& v, const char* name, const std::string& where) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw DataError(where + ": " + name + " of entry " + std::to_string(i) + " is not finite");
}
}  // namespace

void Frame::validate(const TrajectoryHeader& header, const std::string& where) const {
  const std::size_t n = header.bodies();
  auto bad = [&](const char* what, std::size_t got, std::size_t want) {
    throw DataError(where + ": " + what + " has " + std::to_string(got) + " values, expected " + std::to_string(want));
  };
  if (position.size() != 3 * n) bad("position", position.size(), 3 * n);
  if (velocity.size() != 3 * n) bad("velocity", velocity.size(), 3 * n);
  if (orientation.size() != 4 * n) bad("orientation", orientation.size(), 4 * n);
  if (angular_velocity.size() != 3 * n) bad("angular_velocity", angular_velocity.size(), 3 * n);
  const std::size_t n_image = header.any_periodic() ? 3 * n : 0;
  if (image.size() != n_image) bad("image", image.size(), n_image);
  if (walls.size() != header.walls.size()) bad("walls", walls.size(), header.walls.size());
  if (observables.size() != header.observables.size())
    bad("observables", observables.size(), header.observables.size());
  check_finite(position, "position", where);
  check_finite(velocity, "velocity", where);
  check_finite(orientation, "orientation", where);
  check_finite(angular_velocity, "angular_velocity", where);
  if (!std::isfinite(time)) throw DataError(where + ": time is not finite");
}

}  // namespace rodflow::schema
