// minimal_dem's engine: rigid clumps of d-spheres (geometry/clump_template.h) and walls,
// integrated with velocity Verlet for translation and, for rotation, the space-frame angular
// momentum L kicked by the torque around an exact torque-free rotation of the symmetric top
// (kick - free rotor - kick, the splitting of NO_SQUISH, Miller et al., J. Chem. Phys. 116
// (2002) 8649, with its free-rotor sub-steps replaced by the closed-form rotation: every clump
// here is axisymmetric). The quaternion is advanced by products of unit quaternions
// (norm-preserving). Contact law: contact_law.h (paper Sec. II).
//
// Step n -> n+1:
//   v += dt/2 F/M, L += dt/2 T; x += dt v; q <- free rotor(L, dt); walls move;
//   spheres expanded; Verlet list rebuilt when a sphere moved more than skin/2;
//   damping velocity v* = v + dt/2 F_n/M (or v itself, as LIGGGHTS); forces at n+1;
//   v += dt/2 F/M, L += dt/2 T.
//
// Walls: flat planes (sidewalls, custom walls) with their own mu; bumpy walls made of fixed
// spheres moving rigidly: fixed, at a prescribed velocity, or free in z under their weight and
// the grains' forces (with a prescribed x, y velocity). A scene without planes or bumpy walls
// runs none of their code.
//
// Determinism: forces are computed per pair and summed per sphere and per body in a fixed
// order, so results are bit-identical for any thread count.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "minimal_dem/contact_law.h"
#include "minimal_dem/neighbor_list.h"
#include "minimal_dem/vec3.h"
#include "rodflow/geometry/clump_template.h"

namespace rodflow::dem {

enum class WallMotion { kFixed, kPrescribed, kFreeZ };

struct PlaneWallSpec {
  std::string name;
  Vec3 point, normal;  // inside: (x - point) . normal >= 0
  double mu = 0;
};

struct BumpyWallSpec {
  std::string name;
  std::vector<Vec3> spheres;  // centres at creation
  double radius = 0.5;
  double mu = 0.3;
  WallMotion motion = WallMotion::kFixed;
  Vec3 velocity;    // prescribed velocity (kPrescribed; x, y components for kFreeZ)
  double mass = 0;  // kFreeZ: the wall mass M_w
};

struct BodySpec {
  int species = 0;     // template index
  double scale = 1.0;  // polydispersity: every length of the template times scale
  Vec3 position, velocity, angular_velocity, axis{1, 0, 0};
};

// Everything the engine needs, independent of the scene file.
struct Setup {
  Domain domain;
  std::vector<geometry::ClumpTemplate> templates;
  std::vector<BodySpec> bodies;
  std::vector<PlaneWallSpec> planes;
  std::vector<BumpyWallSpec> bumpy;
  ContactLaw law;
  double mu = 0.3;  // grain-grain
  Vec3 gravity{0, 0, -1};
  double dt = 1e-5;
  double skin = 0.3;
};

struct WallReport {
  Vec3 position, velocity, force;  // force by the grains on the wall
};

class System {
 public:
  explicit System(const Setup& setup);

  void step();
  void run(std::int64_t steps) {
    for (std::int64_t i = 0; i < steps; ++i) step();
  }

  // State (bodies: centre of mass, velocity, orientation, space-frame angular momentum).
  std::size_t bodies() const { return x_.size(); }
  const std::vector<Vec3>& position() const { return x_; }
  const std::vector<Vec3>& velocity() const { return v_; }
  const std::vector<Quat>& orientation() const { return q_; }
  const std::vector<Vec3>& angular_momentum() const { return L_; }
  const std::vector<std::array<int, 3>>& image() const { return image_; }
  const std::vector<Vec3>& force() const { return f_; }
  const std::vector<Vec3>& torque() const { return t_; }
  Vec3 angular_velocity(std::size_t b) const;
  double mass(std::size_t b) const { return mass_[b]; }
  Vec3 inertia(std::size_t b) const { return {1 / inv_ia_[b], 1 / inv_ip_[b], 1 / inv_ip_[b]}; }
  int species(std::size_t b) const { return species_[b]; }
  // Unwrapped centre of mass (position + image * box length).
  Vec3 unwrapped_position(std::size_t b) const;

  double time() const { return time_; }
  std::int64_t steps_done() const { return step_; }
  double dt() const { return dt_; }
  const Setup& setup() const { return setup_; }
  const Domain& domain() const { return setup_.domain; }
  std::size_t neighbor_builds() const { return nlist_.builds(); }
  std::size_t grain_spheres() const { return n_grain_spheres_; }

  // Observables (computed on call).
  double kinetic_energy() const;     // translational
  double rotational_energy() const;  // 1/2 L . omega
  double potential_energy() const;   // -M g . x (unwrapped)
  double elastic_energy() const;     // springs of the current contacts
  double max_overlap() const;
  std::int64_t contacts() const;
  // Cumulative work done on the grains by the walls (driving power integrated in time).
  double wall_work() const { return wall_work_; }
  Vec3 total_momentum() const;

  std::size_t planes() const { return planes_.size(); }
  std::size_t bumpy_walls() const { return bumpy_.size(); }
  WallReport plane_report(std::size_t p) const;
  WallReport bumpy_report(std::size_t w) const;
  const std::string& plane_name(std::size_t p) const { return planes_[p].spec.name; }
  const std::string& bumpy_name(std::size_t w) const { return bumpy_[w].spec.name; }

  // Changes during a run (preparation stages): gravity, a bumpy wall's motion.
  void set_gravity(Vec3 g) { setup_.gravity = g; }
  void set_wall_motion(std::size_t w, WallMotion motion, Vec3 velocity);
  // Moves a bumpy wall rigidly by dz (placing the top wall); resets its velocity to 0 in z.
  void shift_wall(std::size_t w, Vec3 shift);

 private:
  struct Plane {
    PlaneWallSpec spec;
    std::vector<Vec3> history;  // per grain sphere
    std::vector<Vec3> force;    // per grain sphere: force on the sphere (summed lazily for the report)
  };
  struct Bumpy {
    BumpyWallSpec spec;
    int first = 0, count = 0;  // its spheres in the sphere arrays
    Vec3 shift, velocity, velocity_pred, force;  // rigid displacement since creation
    double inv_mass = 0;
  };

  void expand_spheres();
  void compute_velocities();
  void compute_forces();
  void kick();

  Setup setup_;
  double dt_;
  double time_ = 0;
  std::int64_t step_ = 0;
  bool clumps_ = false;  // false: every body is one sphere (no clump bookkeeping)
  double wall_work_ = 0;

  // bodies
  std::vector<Vec3> x_, v_, L_, f_, t_;
  std::vector<Quat> q_;
  std::vector<std::array<int, 3>> image_;
  std::vector<double> mass_, inv_mass_, inv_ia_, inv_ip_;
  std::vector<int> species_, first_sphere_, sphere_count_;
  std::vector<Vec3> axis_, w_half_, v_pred_, w_pred_;
  // spheres: grains first (by body), then the bumpy walls'
  std::size_t n_grain_spheres_ = 0;
  std::vector<Vec3> sx_, lever_, sf_, st_;
  std::vector<double> radius_, offset_;  // offset along the body axis (scaled)
  std::vector<int> group_;               // body index, or -(wall + 1)
  std::vector<Vec3> wall_base_;          // creation position of wall spheres (index - n_grain)
  // pairs
  NeighborList nlist_;
  std::vector<Vec3> pf_, pti_, ptj_;  // per pair: force on i, torques about the sphere centres
  std::vector<double> pdelta_;
  double max_overlap_ = 0;
  std::vector<Plane> planes_;
  std::vector<Bumpy> bumpy_;
};

}  // namespace rodflow::dem
