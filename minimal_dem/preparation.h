// A scene's run from start to end (paper Sec. II and App. B): the engine Setup of a preset
// (periodic cell, bumpy bottom and top walls, sidewalls, gravity), random non-overlapping
// insertion of the grains in a tall box, and the schedule of stages:
//   cs   settle (bottom at rest, top wall parked above the grains) for settle_time; then the
//        top wall is placed at z_max(grain sphere centres) + 1.2 (as the shipped LIGGGHTS deck)
//        and is free in z under M_w = m_tilde M_g; the bottom moves at V in x for run_time.
//   ss   the same with the bottom at rest and the top wall driven at V in x (free in z).
//   cs, ss with [top_wall] load = "pressure": the free wall is pushed by P Lx Ly instead of its
//        weight; without gravity the grains settle under gravity and g is switched off when the
//        drive starts (the energy ledger books the jump in gravity_work).
//   ssh  aligned cloud (theta = 0) settled at psi = 0 for settle_time, a flow at psi_prep_deg
//        for prep_time, then psi_deg for run_time; no top wall.
//   custom  one stage of settle_time + run_time.
// Insertion: each body gets a cell of a lattice whose spacing is its largest extent plus a
// gap (random orientation then cannot overlap), with a random jitter inside the cell; the
// lattice is as tall as needed above the bottom wall. Initial velocity (0, 0, -0.5) as the
// LIGGGHTS deck.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "minimal_dem/system.h"
#include "rodflow/scene/scene.h"

namespace rodflow::dem {

// The engine Setup of a preset scene with its grains inserted (custom scenes: custom_setup).
Setup preset_setup(const scene::Scene& scene);

class Run {
 public:
  explicit Run(const scene::Scene& resolved_scene);

  System& system() { return *system_; }
  const System& system() const { return *system_; }
  const scene::Scene& scene() const { return scene_; }

  std::int64_t total_steps() const { return total_steps_; }
  double shear_start() const { return shear_start_; }
  // Steps to the next stage change (or to the end).
  // Advances by n steps, applying the stage changes as their step is reached.
  void advance(std::int64_t n);
  // Name of the current stage ("settle", "prep", "drive", "run").
  const std::string& stage() const;
  // Kinetic energy (translational + rotational) left at the end of settling (-1 before).
  double settle_kinetic_energy() const { return settle_ke_; }

  // Wall names in report order, and where each is in the System.
  struct WallRef {
    std::string name;
    bool bumpy;
    std::size_t index;
  };
  const std::vector<WallRef>& walls() const { return walls_; }
  // Height of the top of the cell for the box edges: the top wall, else the highest grain.
  double top_height() const;

  // Checkpoint state (minimal_dem/checkpoint.h): the engine's state and where the run is in its
  // schedule (the stage changes still to come; gravity and the walls' motion are in the System).
  struct State {
    std::int64_t next_change = 0;  // index of the next stage change
    std::string stage;
    double settle_ke = -1;
    System::State system;
  };
  State state() const;
  // Restores a state captured from a Run of the same scene; throws DataError when it does not fit.
  void restore(const State& state);

 private:
  struct Change {
    std::int64_t step;
    std::string stage;
    int what;  // 0 end of settling (cs, ss), 1 prep slope (ssh), 2 final slope (ssh)
  };
  void apply(const Change& c);

  scene::Scene scene_;
  std::unique_ptr<System> system_;
  std::vector<Change> changes_;
  std::size_t next_ = 0;
  std::string stage_;
  std::int64_t total_steps_ = 0;
  double shear_start_ = 0;
  double settle_ke_ = -1;
  std::vector<WallRef> walls_;
  int top_ = -1;  // bumpy index of the top wall
};

}  // namespace rodflow::dem
