// The spheres of the rigid bodies, for the exports that draw them: sphere k of a body of
// template T sits at r = r_cm + o_k u, with o_k the template's offset along the body x axis
// (geometry/clump_template.h) and u = R(q) e_x the rod axis (analysis/orientation.h), and moves
// with the rigid-body velocity v + omega x (o_k u).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rodflow/schema/trajectory.h"

namespace rodflow::exporting {

// The time-independent part: one entry per sphere, bodies in file order, spheres of a body in
// template order.
struct SphereTable {
  std::vector<std::size_t> body;      // index of the sphere's body (0-based, file order)
  std::vector<int> index_in_body;     // k: the sphere's index in its template
  std::vector<double> offset;         // o_k, d
  std::vector<double> radius;         // d
  std::vector<std::int32_t> species;  // the body's template index

  std::size_t spheres() const { return body.size(); }
};

SphereTable sphere_table(const schema::TrajectoryHeader& header);

// Per frame: position and velocity, 3 per sphere.
struct SphereState {
  std::vector<double> position;
  std::vector<double> velocity;
};

void place_spheres(const SphereTable& table, const schema::Frame& frame, SphereState& state);

// The rod axis u = R(q) e_x of every body of the frame, 3 per body.
void body_directors(const schema::Frame& frame, std::vector<double>& directors);

}  // namespace rodflow::exporting
