// The scene file (docs/scene-file.md): everything a minimal_dem run needs, as one plain struct
// with the paper's values as defaults, read from and written to TOML (toml++). Files:
// scene.cpp (enums, presets), key_table.cpp (the keys), toml_file.cpp (reading, writing),
// validation.cpp (checks and the limits of limits.h, docs/limits.md), derived.cpp (resolve()).
//
// Paper: Pol, Artoni, Richard, "Collective alignment controls rotation frustration in granular
// flows of elongated particles", Sec. II (CS cell, contact law, Table 1) and App. B (SS, SSH).
//
// Presets:
//   cs  confined shear: periodic x, flat frictional sidewalls at y = 0 and y = Ly, bumpy bottom
//       wall driven at V in x, heavy bumpy top wall free in z (M_w = m_tilde M_g). Lx = 20a.
//   ss  simple shear: periodic x and y (Lx = 40d, Ly rounded to an even number of bump rows),
//       no sidewalls, fixed bumpy bottom, top bumpy wall driven at V and free in z.
//   ssh super stable heap: periodic x, sidewalls, fixed bumpy bottom, no top wall, gravity
//       g (sin psi, 0, -cos psi); Lx = 20d, N_p = 6000, aligned start, a first flow at
//       psi_prep_deg = 60 for prep_time, then psi_deg.
//   custom  explicit [box], flat [[wall]]s and [[body]]s, for verification scenes.
//
// Derived values (resolve()): N_p = round(25 * Lx0 * Ly / m_p) with the unrounded Lx0 (20a when
// lx = 0, else lx); Lx rounded to whole 1.5d bump periods; for a y-periodic scene with bumpy
// walls Ly rounded to an even number of lattice rows (1.5 sqrt(3)/2 d apart); dt = t_c/50 from
// the smallest effective contact mass when dt = 0.
//
// Top wall load ([top_wall], cs and ss): "weight" (the default; the wall's weight M_w g, App. B)
// or "pressure": a constant normal force P Lx Ly pushing the wall towards the bed instead of its
// weight (the wall keeps its mass M_w for its inertia), so that SS runs without gravity at the
// gravity case's top stress. P defaults to M_w g/(Lx Ly) with the nominal M_g = N_p m_p (resolve()).
// Without gravity the grains still deposit under gravity during settle_time; g is switched off
// when the drive starts (minimal_dem and the LIGGGHTS deck alike).
//
// Keys are unique across the sections [scene], [contact], [run], [top_wall], [box], so
// set("lx", ...) and set("run.dt", ...) both work. Unknown keys are an error.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/physics/linear_contact.h"

namespace rodflow::scene {

enum class Kind { kCs, kSs, kSsh, kCustom };
// Effective mass of a contact, which sets gamma_n from the restitution:
//   kTranslational: the bodies' translational reduced mass M1 M2/(M1+M2) (LIGGGHTS's rule);
//   kContactPoint: 1/(sum_b 1/M_b + (r_b x n) . I_b^-1 (r_b x n)), rotation included.
enum class EffectiveMass { kTranslational, kContactPoint };
// Velocity the normal dashpot sees: kPredicted v* = v(n+1/2) + dt/2 a(n) (e within 0.1% at
// t_c/50), or kHalfStep v(n+1/2) as LIGGGHTS does (+1% at t_c/50).
enum class DampingVelocity { kPredicted, kHalfStep };
enum class Alignment { kRandom, kAligned };
// What pushes the top wall (cs, ss) towards the bed: its weight M_w g, or a prescribed pressure.
enum class TopWallLoad { kWeight, kPressure };

std::string to_string(Kind k);
Kind kind_from_string(const std::string& s);  // throws UsageError
std::string to_string(EffectiveMass m);
EffectiveMass effective_mass_from_string(const std::string& s);
std::string to_string(DampingVelocity v);
DampingVelocity damping_velocity_from_string(const std::string& s);
std::string to_string(Alignment a);
Alignment alignment_from_string(const std::string& s);
std::string to_string(TopWallLoad l);
TopWallLoad top_wall_load_from_string(const std::string& s);

struct Box {
  std::array<double, 3> lo{0.0, 0.0, 0.0};
  std::array<double, 3> hi{10.0, 10.0, 10.0};
  std::array<bool, 3> periodic{true, true, false};
};

// A flat frictional wall: the half space (x - point) . normal >= 0 is inside.
struct FlatWall {
  std::array<double, 3> point{0.0, 0.0, 0.0};
  std::array<double, 3> normal{0.0, 0.0, 1.0};  // normalised on reading
  double mu = 0.0;
};

struct Body {
  std::array<double, 3> position{0.0, 0.0, 0.0};
  std::array<double, 3> velocity{0.0, 0.0, 0.0};
  std::array<double, 3> angular_velocity{0.0, 0.0, 0.0};  // space frame
  std::array<double, 3> axis{1.0, 0.0, 0.0};              // normalised on reading
  double aspect_ratio = 0.0;  // 0: the scene's aspect_ratio
};

struct Scene {
  // [scene]
  Kind kind = Kind::kCs;
  double aspect_ratio = 2.0;    // R = a/d
  int spheres_per_clump = 0;    // 0: the rule that reproduces Table 1
  std::int64_t n_particles = 0; // 0: M_g/(Lx Ly) = 25 m/d^2
  double lx = 0.0;              // 0: 20a (rounded to whole 1.5d bump periods)
  double ly = 10.0;
  double m_tilde = 1.2;         // top wall mass / M_g
  double v_tilde = 1.0;         // driving wall velocity / sqrt(g d)
  double mu_p = 0.3;
  double mu_w = 0.3;            // sidewalls
  double psi_deg = 0.0;         // slope (ssh; custom scenes too: gravity g (sin psi, 0, -cos psi))
  double psi_prep_deg = 60.0;   // ssh: slope of the preliminary flow (App. B)
  bool gravity = true;
  double polydispersity = 0.0;  // +-, in d: each clump is scaled by a uniform factor in [1-p, 1+p]
  Alignment initial_alignment = Alignment::kRandom;  // ssh preset: aligned (theta = 0)
  // [contact]
  double kn = 5.0e6;
  double kt_over_kn = physics::kPaperTangentialRatio;  // 2/7
  double restitution = 0.7;
  double gamman_rate = 0.0;  // > 0: LIGGGHTS hooke/stiffness damping meff * gamman_rate instead of e
  EffectiveMass effective_mass = EffectiveMass::kTranslational;
  DampingVelocity damping_velocity = DampingVelocity::kPredicted;
  // [run]
  double dt = 0.0;  // 0: t_c/50 from the smallest effective contact mass
  double settle_time = 20.0;
  double prep_time = 0.0;  // ssh: flow time at psi_prep_deg before psi_deg
  double run_time = 100.0;
  double output_interval = 0.5;
  std::int64_t seed = 1;
  int threads = 0;  // 0: all cores
  double skin = 0.15;           // Verlet skin, d (0.15: 7% faster than 0.3 on the dense CS bench bed)
  double overlap_limit = 0.05;  // stop when an overlap exceeds this, d
  // [top_wall] (cs, ss)
  TopWallLoad top_wall_load = TopWallLoad::kWeight;
  std::optional<double> top_wall_pressure;  // m g/d^2, load = pressure; unset: M_w g/(Lx Ly) (resolve)
  // [box], [[wall]], [[body]] (custom scenes only)
  Box box;
  std::vector<FlatWall> walls;
  std::vector<Body> bodies;

  // Scene properties that follow from the kind.
  bool has_sidewalls() const { return kind == Kind::kCs || kind == Kind::kSsh; }
  bool has_top_wall() const { return kind == Kind::kCs || kind == Kind::kSs; }
  bool has_bumpy_bottom() const { return kind != Kind::kCustom; }
  bool pressure_loaded() const { return has_top_wall() && top_wall_load == TopWallLoad::kPressure; }
  bool periodic_y() const { return kind == Kind::kSs || (kind == Kind::kCustom && box.periodic[1]); }
  // Trajectory header "drive": "bottom" (cs), "top" (ss; and ssh, gravity-driven with v_x
  // growing towards the free surface), "none" (custom).
  std::string drive() const;
};

// The preset with its defaults (nothing derived yet).
Scene preset(Kind kind);

// Sets one key from its TOML value text ("21", "2e-5", "\"ss\"" or a bare word for strings).
// key is "name" or "section.name". Throws UsageError for an unknown key or a bad value.
void set(Scene& scene, const std::string& key, const std::string& value);

// Checks every value, the limits of limits.h first (docs/limits.md); throws DataError naming
// `where` and the key.
void validate(const Scene& scene, const std::string& where);

// Fills the derived values: n_particles, lx, ly (y-periodic bumpy scenes), dt, and the top
// wall's pressure when load = "pressure" leaves it unset. Idempotent.
// Validates before and after (errors name `where`).
Scene resolve(Scene scene, const std::string& where = "scene");

// Table 1 rule: N_p = round(25 * Lx0 * Ly / m_p) with Lx0 = 20a when lx = 0, else lx.
std::int64_t particle_count_rule(const Scene& scene);
// Lx0 rounded to the nearest whole number of 1.5d bump periods (at least one).
double rounded_lx(const Scene& scene);
// The top wall's nominal mass M_w = m_tilde N_p m_p of a resolved scene (m; the engine uses the
// inserted grains' mass with polydispersity), and the force that pushes it towards the bed,
// in m g: P Lx Ly with a pressure load, M_w g with its weight (0 without gravity or top wall).
double nominal_top_wall_mass(const Scene& resolved);
double top_wall_load_force(const Scene& resolved);
// The smallest effective mass over the contacts the scene can have (grain-grain; grain-wall
// when there is a single body), with the scene's effective-mass rule and polydispersity.
double smallest_effective_mass(const Scene& scene);

// Linear spring-dashpot (paper Sec. II, physics/linear_contact.h): the damping ratio for
// restitution e, and the contact time t_c of a contact of effective mass m_eff with the scene's
// kn, e (or gamman_rate).
using physics::damping_ratio;
double contact_time(const Scene& scene, double m_eff);
// Largest dt the engine accepts for this scene: t_c/10 at the smallest effective mass.
double max_stable_dt(const Scene& scene);

// TOML: reading checks types, unknown keys and values (errors name `where`, e.g. the file).
// A text without a [scene] table (an empty file) is refused: it would run the default scene.
Scene from_toml(const std::string& text, const std::string& where);
// The text of a scene file; DataError naming the file for a missing or unreadable file or a
// directory.
std::string file_text(const std::filesystem::path& path);
// from_toml(file_text(path), path): validated, not resolved.
Scene read(const std::filesystem::path& path);
// The one entry point of every command that takes a scene file: read, validated and resolved
// exactly as simulate runs it (errors name the file and the key; DataError, exit 1).
Scene load_file(const std::filesystem::path& path);
// Every key written out, in section order, with a comment per key.
std::string to_toml(const Scene& scene);

}  // namespace rodflow::scene
