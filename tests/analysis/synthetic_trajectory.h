// Synthetic trajectories for the analysis tests: a confined-shear-like box (bottom and top
// walls, sidewalls at y = 0 and Ly, periodic x) filled with bodies whose positions, velocities,
// orientations and spins are set by the test, so that every analysis output has an exact answer.
#pragma once
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "rodflow/geometry/clump_template.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::test {

struct SyntheticScene {
  double aspect_ratio = 1.0;
  double lx = 12.0, ly = 10.0, height = 20.0;  // height: top wall centres above the bottom ones
  double z_bottom = 0.0;                       // bottom wall sphere centres (the slice origin)
  double wall_velocity = 1.0;                  // driving wall velocity along x
  bool bottom_drive = true;
  bool sidewalls = true;
  bool scene_keys = true;                      // write kind/drive/shear_start/... into the scene
  double shear_start = 0.0;
};

inline schema::TrajectoryHeader make_header(const SyntheticScene& s, std::size_t bodies) {
  schema::TrajectoryHeader h;
  h.boundary = {schema::Boundary::kPeriodic, s.sidewalls ? schema::Boundary::kNone : schema::Boundary::kPeriodic,
                schema::Boundary::kNone};
  h.origin = {0.0, 0.0, s.z_bottom - 0.5};
  const auto t = geometry::make_clump_template(s.aspect_ratio);
  h.templates.push_back(t);
  for (std::size_t i = 0; i < bodies; ++i) {
    h.id.push_back(static_cast<std::int64_t>(i + 1));
    h.species.push_back(0);
    h.mass.push_back(t.mass);
    h.inertia.insert(h.inertia.end(), t.inertia.begin(), t.inertia.end());
  }
  h.walls.push_back({"bottom", "bumpy", {1.5, 1.0, 0.0, s.z_bottom}, "synthetic"});
  h.walls.push_back({"top", "bumpy", {1.5, 1.0, 0.0, s.z_bottom + s.height}, "synthetic"});
  if (s.scene_keys) {
    h.scene.strings["kind"] = "cs";
    h.scene.strings["drive"] = s.bottom_drive ? "bottom" : "top";
    h.scene.numbers["aspect_ratio"] = s.aspect_ratio;
    h.scene.numbers["lx"] = s.lx;
    h.scene.numbers["ly"] = s.ly;
    h.scene.numbers["v_tilde"] = s.wall_velocity;
    h.scene.numbers["shear_start"] = s.shear_start;
    h.scene.numbers["sidewalls"] = s.sidewalls ? 1.0 : 0.0;
  }
  h.provenance.source = "synthetic test";
  return h;
}

// Quaternion (w, x, y, z) taking the body x axis onto the unit vector u.
inline std::array<double, 4> quaternion_to(const std::array<double, 3>& u) {
  std::array<double, 4> q{1.0 + u[0], 0.0, -u[2], u[1]};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (n < 1e-12) return {0.0, 0.0, 0.0, 1.0};  // u = -x: half turn about z
  for (double& c : q) c /= n;
  return q;
}

inline std::array<double, 3> in_plane_axis(double theta_deg) {
  const double t = theta_deg * 3.14159265358979323846 / 180.0;
  return {std::cos(t), 0.0, std::sin(t)};
}

struct BodyState {
  std::array<double, 3> position{}, velocity{}, axis{1.0, 0.0, 0.0}, omega{};
};

// One frame: body i's state from fill(i, state); walls at their scene positions, the driving
// wall moving at wall_velocity.
inline schema::Frame make_frame(const schema::TrajectoryHeader& h, const SyntheticScene& s, double time,
                                const std::function<void(std::size_t, BodyState&)>& fill) {
  schema::Frame f;
  f.resize(h);
  f.time = time;
  f.step = static_cast<std::int64_t>(std::llround(time * 1000));
  f.box_edges = {s.lx, s.ly, s.height + 1.0};
  for (std::size_t i = 0; i < h.bodies(); ++i) {
    BodyState b;
    fill(i, b);
    for (int k = 0; k < 3; ++k) {
      f.position[3 * i + k] = b.position[k];
      f.velocity[3 * i + k] = b.velocity[k];
      f.angular_velocity[3 * i + k] = b.omega[k];
    }
    const auto q = quaternion_to(b.axis);
    for (int k = 0; k < 4; ++k) f.orientation[4 * i + k] = q[k];
  }
  f.walls[0].position = {0.0, s.ly / 2, s.z_bottom};
  f.walls[1].position = {0.0, s.ly / 2, s.z_bottom + s.height};
  (s.bottom_drive ? f.walls[0] : f.walls[1]).velocity = {s.wall_velocity, 0.0, 0.0};
  return f;
}

}  // namespace rodflow::test
