// minimal_dem's engine: rigid clumps of d-spheres (geometry/clump_template.h) and walls,
// integrated with velocity Verlet for translation and, for rotation, the space-frame angular
// momentum L kicked by the torque around an exact torque-free rotation of the symmetric top
// (kick - free rotor - kick, the splitting of NO_SQUISH, Miller et al., J. Chem. Phys. 116
// (2002) 8649, with its free-rotor sub-steps replaced by the closed-form rotation of
// rigid_rotation.h: every clump here is axisymmetric). The quaternion is advanced by products
// of unit quaternions (norm-preserving). Contact law: contact_law.h (paper Sec. II).
//
// Step n -> n+1:
//   v += dt/2 F/M, L += dt/2 T; x += dt v; q <- free rotor(L, dt); walls move;
//   spheres expanded; Verlet list rebuilt when a sphere moved more than skin/2;
//   damping velocity v* = v + dt/2 F_n/M (or v itself, as LIGGGHTS); forces at n+1;
//   v += dt/2 F/M, L += dt/2 T.
//
// Walls: flat planes (sidewalls, custom walls) with their own mu; bumpy walls made of fixed
// spheres moving rigidly: fixed, at a prescribed velocity, or free in z under the grains'
// forces and either their weight or a prescribed constant load in its place (with a prescribed
// x, y velocity). A scene without planes or bumpy walls runs none of their code.
//
// Determinism: forces are computed per pair and summed per sphere and per body in a fixed
// order, so results are bit-identical for any thread count.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "minimal_dem/contact_law.h"
#include "minimal_dem/neighbor_list.h"
#include "minimal_dem/thread_team.h"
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
  // kFreeZ: a constant force -load along z (m g) pushes the wall instead of its weight M_w g
  // (the wall keeps M_w for its inertia); unset: its weight under the Setup's gravity.
  std::optional<double> load;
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
  // `steps` steps, in runs of up to kTeamSteps in one parallel region each (step.cpp).
  void run(std::int64_t steps);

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
  // Steps run by more than one thread. The team of each run of kTeamSteps steps is one thread
  // or all of omp_get_max_threads(), whichever the timing of recent runs found faster (results
  // do not depend on it: an oversubscribed machine makes every barrier cost a time slice).
  std::int64_t parallel_steps() const { return parallel_steps_; }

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
  // (The change of the potential energy reference is booked in gravity_work(), see below.)
  void set_gravity(Vec3 g);
  void set_wall_motion(std::size_t w, WallMotion motion, Vec3 velocity);
  // Moves a bumpy wall rigidly by dz (placing the top wall); resets its velocity to 0 in z.
  void shift_wall(std::size_t w, Vec3 shift);
  // Forgets every contact (tangential springs, flat-wall histories) and builds the Verlet list
  // and the forces afresh from the bodies and walls as they are: for a state assembled from
  // another run's bodies (a settled bed repeated along x, minimal_dem/tiling.h), whose list and
  // histories do not belong to these positions.
  void restart_contacts();

 private:
  struct Plane {
    PlaneWallSpec spec;
    std::vector<Vec3> history;  // per grain sphere
    std::vector<Vec3> force;    // per grain sphere: force on the sphere (summed lazily for the report)
    bool wrap = false;          // the normal has a component along a periodic axis
  };
  struct Bumpy {
    BumpyWallSpec spec;
    int first = 0, count = 0;  // its spheres in the sphere arrays
    Vec3 shift, velocity, velocity_pred, force;  // rigid displacement since creation
    double inv_mass = 0;
  };

  // Per grain or wall sphere, what its contacts need of its body (filled before the forces).
  struct SphereKin {
    Vec3 vh;     // velocity of the sphere centre at the half step (body: v + w x lever)
    Vec3 wh;     // angular velocity at the half step (0 for walls)
    Vec3 vp;     // centre velocity seen by the dashpot (predicted or half step)
    double inv_m, mu;
  };

  // The pieces of a step, each for a range of bodies or sphere rows, or for all walls
  // (sphere_images.cpp, contact_forces.cpp; the step itself in step.cpp).
  // Bodies [first_body, last_body): axis, levers, sphere positions (x_b + lever + sphere_shift_:
  // the continuation of the list-build positions) and kin_; returns the largest squared
  // displacement of their spheres since the build (0 before the first build; NaN if any is).
  double place_bodies(int first_body, int last_body);
  void follow_wrap(int b, const std::array<int, 3>& image_before);  // body b wrapped: shifts follow
  void match_images();  // sphere_image_ from the build positions (after a build or a restore)
  double continue_spheres(int first, int last);  // wall spheres: nearest image to the build position; max d^2
  void wall_spheres();
  void wall_velocities();
  void expand_spheres();
  void rebuild_list();
  // Per grain sphere, the planes it can reach before the next build (height at the build
  // below radius + skin): the others are not visited by pair_rows.
  void mark_plane_candidates();
  double plane_height(const Plane& pl, int s) const { return plane_height(pl, sx_[s]); }
  double plane_height(const Plane& pl, Vec3 x) const {
    // Spheres are kept near their build position, possibly outside the box: a plane whose normal
    // has a component along a periodic axis sees the wrapped position.
    return dot((pl.wrap ? setup_.domain.wrap(x) : x) - pl.spec.point, pl.spec.normal);
  }
  std::int64_t run_team(std::int64_t count, int threads);  // `count` steps on a team of `threads`
  void split_rows(int threads);  // row_split_: the grain rows in `threads` ranges of equal work
  // Forces of the pairs of rows [first, last) and of the planes on their spheres; max overlap.
  double pair_rows(int first, int last, bool fresh);
  // Bodies [first_body, last_body): force and torque (gravity included), then, with kick, the
  // second half-kick of v and L.
  void sum_bodies(int first_body, int last_body, bool kick);
  void sum_walls();
  // z acceleration of a wall free in z: the grains' force plus its weight, or minus its
  // prescribed load instead of the weight.
  double free_wall_acceleration(const Bumpy& w) const {
    return w.spec.load ? (w.force.z - *w.spec.load) * w.inv_mass : w.force.z * w.inv_mass + setup_.gravity.z;
  }
  void compute_forces();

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
  std::vector<Vec3> axis_;
  // spheres: grains first (by body), then the bumpy walls'
  std::size_t n_grain_spheres_ = 0;
  std::vector<Vec3> sx_, lever_, sf_, st_;
  std::vector<double> radius_, offset_;  // offset along the body axis (scaled)
  std::vector<int> group_;               // body index, or -(wall + 1)
  // Per grain sphere: the multiple of the box lengths that continues x_b + lever from the
  // sphere's list-build position (x_b itself is wrapped every step); changes with the build
  // and when the body wraps (follow_wrap), so no sphere needs a nearest-image search per step.
  std::vector<std::array<int, 3>> sphere_image_;
  std::vector<Vec3> sphere_shift_;
  std::vector<Vec3> wall_base_;          // creation position of wall spheres (index - n_grain)
  // pairs
  NeighborList nlist_;
  ThreadTeam team_;  // team size of the steps (not state: results do not depend on it)
  std::int64_t parallel_steps_ = 0;
  std::vector<int> row_split_;  // thread t computes rows [row_split_[t], row_split_[t + 1]) (not state)
  std::vector<SphereKin> kin_;  // per sphere
  // Per pair, its j side (force on j, torque on j about its centre; i's side is summed at once),
  // stored in the transposed order of the list (ListedPair::tr_slot) so that each sphere reads
  // its j sides contiguously: a scattered write in the pair loop instead of a scattered read.
  struct JSide {
    Vec3 force, torque;
  };
  std::vector<JSide> jside_;
  double max_overlap_ = 0;
  std::vector<Plane> planes_;
  std::vector<std::uint32_t> plane_near_;  // per grain sphere: bit k for plane k (mark_plane_candidates)
  std::vector<Bumpy> bumpy_;

 public:
  // ---- checkpoint state ----
  // Everything that persists from one step to the next, for bit-identical restarts
  // (minimal_dem/checkpoint.h). Members not listed are either fixed by the Setup (masses,
  // inertia, radii, offsets, groups, wall base positions, wall specs except the motion) or
  // scratch recomputed before use in every step, or derived: restore() recomputes sx_, lever_,
  // axis_ from x_, q_ and the wall shifts, and sphere_image_, sphere_shift_, plane_near_ from
  // the list's build positions; sf_, st_, kin_, jside_ are rewritten by every step.
  // Whoever adds a member that persists between steps adds it here and in visit().
  struct SkinGuard {
    std::int64_t events = 0;        // rebuilds after which contacts may have been missed
    double first_time = 0;          // time of the first event
    double first_displacement = 0;  // its largest displacement since the previous build, d
    double first_step_bound = 0;    // what the last step alone could explain at that time, d
    double worst_displacement = 0;  // largest such displacement over all events
  };
  struct State {
    double time = 0;
    std::int64_t step = 0;
    double wall_work = 0, gravity_work = 0, max_overlap = 0;
    Vec3 gravity;
    std::vector<Vec3> x, v, L, f, t;
    std::vector<Quat> q;
    std::vector<std::array<int, 3>> image;
    std::vector<double> pair_delta;                  // the pairs' overlaps: contacts and elastic energy read them
    std::vector<Vec3> plane_history, plane_force;   // planes x grain spheres, plane-major
    std::vector<int> wall_motion;                    // per bumpy wall: WallMotion
    std::vector<Vec3> wall_shift, wall_velocity, wall_velocity_pred, wall_force;
    std::vector<double> wall_inv_mass;
    NeighborList::State nlist;
    std::vector<Vec3> guard_x;  // sphere positions at the last neighbour-list build (skin guard)
    SkinGuard guard;
    // Calls op(name, member) for every member, in a fixed order (checkpoint files, comparisons).
    template <class Op>
    void visit(Op&& op) { members(*this, op); }
    template <class Op>
    void visit(Op&& op) const { members(*this, op); }
    template <class S, class Op>
    static void members(S& s, Op& op) {
      op("time", s.time); op("step", s.step); op("wall_work", s.wall_work); op("gravity_work", s.gravity_work);
      op("max_overlap", s.max_overlap); op("gravity", s.gravity); op("x", s.x); op("v", s.v); op("L", s.L); op("f", s.f);
      op("t", s.t); op("q", s.q); op("image", s.image);
      op("pair_delta", s.pair_delta); op("plane_history", s.plane_history); op("plane_force", s.plane_force);
      op("wall_motion", s.wall_motion); op("wall_shift", s.wall_shift); op("wall_velocity", s.wall_velocity);
      op("wall_velocity_pred", s.wall_velocity_pred); op("wall_force", s.wall_force); op("wall_inv_mass", s.wall_inv_mass);
      op("nlist.row_start", s.nlist.row_start); op("nlist.col", s.nlist.col); op("nlist.history", s.nlist.history);
      op("nlist.x_at_build", s.nlist.x_at_build); op("nlist.skin", s.nlist.skin); op("nlist.builds", s.nlist.builds); op("guard_x", s.guard_x);
      op("guard.events", s.guard.events); op("guard.first_time", s.guard.first_time);
      op("guard.first_displacement", s.guard.first_displacement); op("guard.first_step_bound", s.guard.first_step_bound);
      op("guard.worst_displacement", s.guard.worst_displacement);
    }
  };
  State state() const;
  // Restores a state captured from a System built from the same Setup; throws DataError when
  // the sizes do not match.
  void restore(const State& s);

  // Energy ledger: the jumps of the potential energy -M g . x when gravity changes (ssh stages),
  // summed: energy put into the grains by the changes of g, so that
  // E0 + wall_work + gravity_work - (kinetic + rotational + potential + elastic) = dissipated.
  double gravity_work() const { return gravity_work_; }
  // Skin guard: the Verlet list is valid while no sphere moved more than skin/2 since its
  // build. At each rebuild in step() the largest displacement since the build is compared with
  // skin/2 plus the largest displacement the last step alone can explain (|v| dt + |offset|
  // |L|/I_p dt per grain sphere, |v_wall| dt per wall sphere): above it, the list was stale for
  // at least one step and contacts may have been missed.
  const SkinGuard& skin_guard() const { return guard_; }
  // Checks the list every k steps instead of every step (LIGGGHTS's neigh_modify every k):
  // cheaper, unsafe when spheres move fast; the skin guard reports it. Configuration, not state.
  void set_neighbor_check_every(int k);

 private:
  void guard_rebuild_check();
  double gravity_work_ = 0;
  int check_every_ = 1;
  std::vector<Vec3> guard_x_;
  SkinGuard guard_;
  // ---- end of checkpoint state ----
};

}  // namespace rodflow::dem
