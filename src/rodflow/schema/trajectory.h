// The rodflow trajectory: the one in-memory shape of a run, shared by minimal_dem, the LIGGGHTS
// importer and the analysis. A TrajectoryHeader holds everything that does not change in time
// (bodies, templates, walls, scene, provenance); a Frame is one output time as a structure of
// arrays. The HDF5 (H5MD 1.1 based) file layout is in docs/trajectory-schema.md and h5md_file.h.
//
// Units: the paper's reduced units (d, m, sqrt(d/g)); the file spells them as in
// reduced_units.h. Quaternions are unit, scalar first
// (w, x, y, z), and rotate body-frame vectors into the space frame. Angular velocity is in the
// space frame. Body frame: the rod axis is body x (geometry/clump_template.h).
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "rodflow/geometry/clump_template.h"

namespace rodflow::schema {

// Schema version written to /h5md/modules/rodflow; readers refuse another major version.
// 1.1: scalar box dimension, step/time hard-linked to position's, unit attributes and the H5MD
// units module, the author from the environment or the writer's option.
inline constexpr int kSchemaMajor = 1;
inline constexpr int kSchemaMinor = 1;

// The author a writer records when none is given: $USER, else $LOGNAME, else the login name of
// the process's user, else "unknown".
std::string author_from_environment();

enum class Boundary { kPeriodic, kNone };
std::string to_string(Boundary b);
Boundary boundary_from_string(const std::string& s);  // "periodic" | "none"

// A wall. kind: "plane" (geometry = point x,y,z, normal x,y,z) or "bumpy" (geometry = lattice
// spacing, sphere diameter, sphere count, and the z of the sphere centres at creation).
struct WallInfo {
  std::string name;  // e.g. "bottom", "top", "side_lo", "side_hi"
  std::string kind;
  std::vector<double> geometry;
  std::string description;
};

struct InputFile {
  std::string path;
  std::string sha256;
  std::uint64_t bytes = 0;
};

struct Provenance {
  std::string source;  // "minimal_dem" or "liggghts import"
  std::vector<InputFile> inputs;
  std::string command_line;
  std::string code_version;
  std::string created;  // ISO 8601 UTC
  std::vector<std::string> notes;  // e.g. unit conversions, rigidity check results
};

// The scene as key/value pairs (numbers and strings) plus its full TOML text when there is one.
// Keys follow the scene file (docs/scene-file.md) (kind, aspect_ratio, lx, ly, m_tilde, v_tilde,
// mu_p, mu_w, psi_deg, kn, dt, ...) plus derived ones (shear_start, drive = "bottom" | "top",
// sidewalls = 0/1).
struct SceneParameters {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> strings;
  std::string toml;

  double number(const std::string& key, double fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
};

// The physical size of the reduced units, when the writer knew it (an import of SI dumps):
// 1 d = length_m metres, 1 sqrt(d/g) = time_s seconds, 1 m = mass_kg kilograms; 0 = unknown.
struct PhysicalScale {
  double length_m = 0.0;
  double time_s = 0.0;
  double mass_kg = 0.0;
  bool known() const { return length_m > 0.0 || time_s > 0.0 || mass_kg > 0.0; }
};

struct TrajectoryHeader {
  std::string author;  // H5MD /h5md/author name; empty: the writer takes author_from_environment()
  PhysicalScale scale;
  bool time_is_step = false;  // time = step number (an import without dt): time carries no unit
  std::array<Boundary, 3> boundary{Boundary::kNone, Boundary::kNone, Boundary::kNone};
  std::array<double, 3> origin{0.0, 0.0, 0.0};  // box lower corner
  // One entry per rigid body (clump or sphere).
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> species;  // index into templates
  std::vector<double> mass;
  std::vector<double> inertia;  // 3 per body: principal moments, body frame
  std::vector<geometry::ClumpTemplate> templates;
  std::vector<WallInfo> walls;
  std::vector<std::string> observables;  // names of the per-frame scalar observables
  SceneParameters scene;
  Provenance provenance;

  std::size_t bodies() const { return id.size(); }
  bool any_periodic() const;
  // Throws DataError when array sizes disagree or a species has no template.
  void validate() const;
};

struct WallState {
  std::array<double, 3> position{};  // mean sphere position (bumpy) or a point on the plane
  std::array<double, 3> velocity{};
  std::array<double, 3> force{};  // force exerted by the grains on the wall
};

struct Frame {
  std::int64_t step = 0;
  double time = 0.0;
  std::array<double, 3> box_edges{};  // Lx, Ly, Lz
  std::vector<double> position;          // 3 per body: centre of mass
  std::vector<double> velocity;          // 3 per body
  std::vector<double> orientation;       // 4 per body: w, x, y, z (body to space)
  std::vector<double> angular_velocity;  // 3 per body, space frame
  std::vector<std::int32_t> image;       // 3 per body when an axis is periodic, else empty
  std::vector<WallState> walls;          // one per header wall, same order
  std::vector<double> observables;       // one per header observable, same order

  std::size_t bodies() const { return position.size() / 3; }
  // Sizes the arrays for n bodies with the header's walls and observables.
  void resize(const TrajectoryHeader& header);
  // Throws DataError (with `where` in the message) when sizes disagree with the header or a
  // value is not finite.
  void validate(const TrajectoryHeader& header, const std::string& where) const;
};

}  // namespace rodflow::schema
