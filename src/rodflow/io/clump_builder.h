// Rigid bodies from dump atoms (docs/trajectory-schema.md, "Imports").
//
// ClumpLayout (from the first frame): which atoms form which clump, and which form walls.
//   Membership: the mol / id_multisphere column when present; else N consecutive atom ids per
//   clump (N from --spheres-per-clump or the scene's template); else one sphere per body.
//   Grain atoms have a grain type (--grain-types, default 1) and mol != -1; every other atom
//   belongs to a wall (restricted to --wall-types when given; other atoms are ignored). One wall
//   per wall type: "bottom" / "top" (by mean z) when there are exactly two, else "type<T>".
//
// ClumpBuilder (every frame): per clump, from its spheres in ascending atom id order (LIGGGHTS
// creates a clump's atoms in template order, so the lowest and highest ids are the two ends):
//   - positions are unwrapped across periodic axes with the image flags when the dump has them,
//     else by minimum image relative to the clump's first sphere (a clump is shorter than half
//     the box); a centre without image flags is tracked between frames by minimum image;
//   - centre of mass = plain mean of the sphere centres: the template's spheres are equal and
//     symmetric about the centre (LIGGGHTS's Monte Carlo centre lies within ~1e-3 of it);
//   - velocity = mean of the sphere velocities: v_i = V + w x (x_i - X) and the offsets
//     x_i - X sum to zero, so the rotational parts cancel;
//   - long axis u = (x_last - x_first)/|x_last - x_first|; orientation = the minimal rotation
//     taking body x to u, as a unit quaternion (w, x, y, z), body to space;
//   - angular velocity = the omega column (LIGGGHTS writes the clump's omega on every sphere;
//     the builder records how far the spheres disagree);
//   - rigidity: every spacing between consecutive spheres must match the template spacing within
//     the tolerance (see ClumpOptions); the worst deviation is recorded.
// Walls: mean sphere position (x unwrapped with ix when present) and velocity, force = sum of
// fx..fz over the wall's spheres when the dump has them.
// Observables: translational kinetic energy sum M v^2 / 2 and rotational energy
// sum w . (I_space w) / 2 with the template's mass and principal inertia.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/geometry/clump_template.h"
#include "rodflow/io/dump_reader.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::io {

struct ClumpOptions {
  std::vector<int> grain_types{1};
  std::vector<int> wall_types;    // empty: every non-grain type is a wall
  int spheres_per_clump = 0;      // without a mol column: N consecutive ids per clump (0: one sphere)
  // Sphere spacings must match the template within this (d). The dumps print %g, 6 significant
  // digits: a coordinate of order 10-100 is off by at most 5e-5, so a distance between two spheres
  // by at most 2 sqrt(3) 5e-5 = 1.7e-4. 2e-4 is that bound; a wrong membership is off by ~d.
  double rigidity_tolerance = 2e-4;
  bool IsValid(std::string* why) const;
};

struct WallGroup {
  int type = 0;
  std::string name;
  std::vector<std::int64_t> atom_ids;
};

struct ClumpLayout {
  int spheres_per_body = 1;
  std::vector<std::int64_t> body_id;     // mol id, or 1..N in order of the lowest atom id
  std::vector<std::int64_t> sphere_ids;  // spheres_per_body per body, ascending within a body
  std::vector<WallGroup> walls;
  std::size_t atoms = 0;                 // atoms used (grains + walls)
  std::size_t ignored_atoms = 0;         // neither grain nor wall type
  std::string membership;                // how the clumps were found, for the provenance

  std::size_t bodies() const { return body_id.size(); }
};

// Builds the layout from the first frame. Throws DataError "FILE:LINE: ..." for a clump with
// the wrong sphere count, non-consecutive ids, no grains, etc.
ClumpLayout make_layout(const DumpFrame& first, const ClumpOptions& options);

// Mean distance between consecutive spheres of the clumps in a frame (0 for single spheres).
double mean_sphere_spacing(const ClumpLayout& layout, const DumpFrame& frame);

// Wall descriptions for the trajectory header (kind "bumpy": lattice spacing, sphere diameter,
// sphere count, mean z of the centres in the first frame).
std::vector<schema::WallInfo> describe_walls(const ClumpLayout& layout, const DumpFrame& first);

class ClumpBuilder {
 public:
  ClumpBuilder(ClumpLayout layout, geometry::ClumpTemplate clump, ClumpOptions options);

  // Fills out's bodies, walls and the two energy observables (in that order) from a dump frame;
  // out must be sized for the header (Frame::resize). Throws DataError for missing atoms or a
  // clump that is not rigid. compute = compute_bodies + finish.
  void compute(const DumpFrame& frame, schema::Frame& out);

  // What compute_bodies leaves for finish, and its scratch (one per frame in flight).
  struct FrameWork {
    std::vector<std::int32_t> row_of;  // atom id - min id -> row in the frame, -1 if absent
    double worst_rigidity = 0.0, worst_omega = 0.0;
    std::optional<double> mass_column;
    std::array<bool, 3> track{false, false, false};  // axes whose centres finish follows between frames
    std::array<double, 3> lo{}, length{};
  };
  // The part of compute that needs this frame only: safe to run for several frames at once (on
  // other threads) as it changes nothing in the builder. The centres along tracked axes are left
  // unwrapped for finish.
  void compute_bodies(const DumpFrame& frame, schema::Frame& out, FrameWork& work) const;
  // The rest, frame after frame in order: the centres along tracked axes followed from the
  // previous frame and wrapped; the worst deviations and the mass column recorded.
  void finish(schema::Frame& out, const FrameWork& work);

  const ClumpLayout& layout() const { return layout_; }
  double worst_rigidity_deviation() const { return worst_rigidity_; }
  double worst_omega_disagreement() const { return worst_omega_; }
  // Mean of the mass column over the grain spheres of the first frame (LIGGGHTS: the clump's
  // Monte Carlo mass on each sphere); nullopt without a mass column.
  std::optional<double> mass_column() const { return mass_column_; }

 private:
  void index_rows(const DumpFrame& frame, std::vector<std::int32_t>& row_of) const;
  void compute_body(const DumpFrame& frame, std::size_t b, schema::Frame& out, FrameWork& work, double& ke,
                    double& re) const;
  void compute_walls(const DumpFrame& frame, const std::vector<std::int32_t>& row_of, schema::Frame& out) const;
  std::array<double, 3> sphere_position(const DumpFrame& frame, std::size_t row) const;

  ClumpLayout layout_;
  geometry::ClumpTemplate template_;
  ClumpOptions options_;
  double spacing_ = 0.0;
  std::int64_t min_id_ = 0;
  std::size_t id_range_ = 0;            // ids min_id_ .. min_id_ + id_range_ - 1
  FrameWork work_;                      // compute()'s
  std::vector<double> unwrapped_;       // 3 per body: last centre, for axes tracked without image flags
  bool first_frame_ = true;
  double worst_rigidity_ = 0.0;
  double worst_omega_ = 0.0;
  std::optional<double> mass_column_;
};

// The minimal rotation taking body x = (1,0,0) to the unit vector u, as (w, x, y, z).
using geometry::quaternion_from_axis;

}  // namespace rodflow::io
