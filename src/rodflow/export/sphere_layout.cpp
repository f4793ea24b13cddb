// Sphere positions and velocities of rigid bodies (sphere_layout.h).
#include "rodflow/export/sphere_layout.h"

#include <span>

#include "rodflow/analysis/orientation.h"

namespace rodflow::exporting {

SphereTable sphere_table(const schema::TrajectoryHeader& header) {
  SphereTable table;
  for (std::size_t b = 0; b < header.bodies(); ++b) {
    const auto& t = header.templates.at(static_cast<std::size_t>(header.species[b]));
    for (int k = 0; k < t.spheres; ++k) {
      table.body.push_back(b);
      table.index_in_body.push_back(k);
      table.offset.push_back(t.offsets[static_cast<std::size_t>(k)]);
      table.radius.push_back(t.radii[static_cast<std::size_t>(k)]);
      table.species.push_back(header.species[b]);
    }
  }
  return table;
}

void body_directors(const schema::Frame& frame, std::vector<double>& directors) {
  const std::size_t n = frame.bodies();
  directors.resize(3 * n);
  for (std::size_t b = 0; b < n; ++b) {
    const auto u = analysis::long_axis(std::span<const double, 4>(frame.orientation.data() + 4 * b, 4));
    for (int a = 0; a < 3; ++a) directors[3 * b + a] = u[a];
  }
}

void place_spheres(const SphereTable& table, const schema::Frame& frame, SphereState& state) {
  std::vector<double> u;
  body_directors(frame, u);
  const std::size_t n = table.spheres();
  state.position.resize(3 * n);
  state.velocity.resize(3 * n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t b = table.body[s];
    const double* w = &frame.angular_velocity[3 * b];
    const double arm[3] = {table.offset[s] * u[3 * b], table.offset[s] * u[3 * b + 1], table.offset[s] * u[3 * b + 2]};
    const double spin[3] = {w[1] * arm[2] - w[2] * arm[1], w[2] * arm[0] - w[0] * arm[2], w[0] * arm[1] - w[1] * arm[0]};
    for (int a = 0; a < 3; ++a) {
      state.position[3 * s + a] = frame.position[3 * b + a] + arm[a];
      state.velocity[3 * s + a] = frame.velocity[3 * b + a] + spin[a];
    }
  }
}

}  // namespace rodflow::exporting
