// LIGGGHTS 3.8 input decks for a rodflow scene (the scale-out route: the same scene file runs
// on a cluster with `mpirun -np N liggghts`, and its dumps come back through `rodflow import`).
//
// The deck reproduces minimal_dem's physics with LIGGGHTS-PUBLIC 3.8 syntax (tested with the
// Debian package liggghts 3.8.0+repack1):
//   - clumps: fix particletemplate/multisphere (the template's sphere offsets, exact union
//     geometry; LIGGGHTS re-estimates mass and inertia by Monte Carlo) + fix multisphere; R = 1
//     spheres use particletemplate/sphere + nve/sphere and carry no clump bookkeeping;
//     polydispersity +-p: 5 templates scaled by 1-p .. 1+p with equal weights;
//   - contact law: pair gran hooke/stiffness, tangential history, no tangential damping,
//     kt = kt_over_kn kn, friction per type pair (mu_p between grains and with the bumps, mu_w
//     with the sidewalls); gamman per type pair so that every kind of contact has the scene's
//     restitution at its LIGGGHTS effective mass (grain-grain M/2, grain with a frozen bump or a
//     flat wall M, grain with a top-wall bump the reduced mass with the rigid wall's whole mass
//     M_w, gamman scaled because LIGGGHTS multiplies it by the single bump's meff), i.e. the translational
//     effective mass of the scene's default; the contact-point option has no LIGGGHTS
//     equivalent and is refused;
//   - walls: bumpy walls of d = 1 spheres (geometry/bump_lattice.h), the bottom frozen and, in
//     CS, moved at V by fix move; the top wall of mass M_tilde M_g (M_g measured in LIGGGHTS
//     after insertion) placed 1.2 d above the settled pile and moving rigidly in z only
//     (aveforce + setforce + nve in CS; aveforce + move linear V 0 NULL in SS); flat frictional
//     sidewalls (wall/gran primitive yplane, model keywords after `primitive`); gravity, tilted
//     by psi in SSH (vertical during deposition, psi_prep_deg for prep_time, then psi_deg);
//     the top wall's load ([top_wall]): its weight, or a pressure P: aveforce adds -P Lx Ly spread
//     over the wall's spheres, gravity then acts on the grains only, and the grains' force on the
//     wall (aveforce's vector) is written every output interval to top_force.<name>.txt, averaged
//     over every step; without gravity (a pressure load) the grains deposit under gravity and g is
//     switched off when the top wall is placed, as in minimal_dem;
//   - insertion: insert/pack with random (or, aligned, template) orientation in a region tall
//     enough for a packing fraction of 0.18, topped up in 8 passes 0.02 apart because LIGGGHTS's
//     default subdomain-border check refuses grains near rank borders (the
//     `no` setting loses atoms on several ranks);
//   - output: `dump custom` every output_interval of the driven stage, one file per frame,
//     dump.<name>.<step>.txt, with the columns the importer needs (id type mol x y z ix iy iz
//     v omega f radius mass), defined after fix multisphere.
// Custom (verification) scenes are refused: they have explicit bodies that LIGGGHTS inserts
// differently.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rodflow/scene/scene.h"

namespace rodflow::io {

struct DeckOptions {
  std::string name = "rodflow";  // in.<name>, dump.<name>.*.txt
  int ranks = 2;                 // for the command line written in the README
  bool dumps = true;             // false: no dump of the driven stage (timing runs)
};

struct Deck {
  std::vector<std::pair<std::string, std::string>> files;  // file name -> content
  std::string name;         // DeckOptions::name
  std::string run_command;  // run from the deck's folder
  std::string main_input;   // in.<name>
  std::string dump_pattern; // dump.<name>.*.txt
  // What the deck runs, as LIGGGHTS counts steps (the sum of its `run` commands): insertion
  // (kRefills passes) and deposition together max(settle_time, the insertion passes), the SSH
  // preliminary flow, then the driven stage; the driven stage dumps at the steps that are
  // multiples of dump_every (LIGGGHTS writes a dump on those steps only, the first run step included).
  std::int64_t steps = 0;
  std::int64_t driven_start = 0;  // the step at which the driven stage starts
  std::int64_t dump_every = 0;    // steps between dumps (output_interval / dt)
  std::int64_t grain_spheres = 0;  // N_p x spheres per clump
  double dt = 0;
  bool dumps = true;
  double shear_start() const { return static_cast<double>(driven_start) * dt; }  // its time
  // The dumps a complete run writes (0 without dumps).
  std::int64_t dump_frames() const;
};

// Throws UsageError for scenes LIGGGHTS cannot run as written (custom scenes, the contact-point
// effective mass) and for a bad name.
Deck make_liggghts_deck(const scene::Scene& scene, const DeckOptions& options);

// Writes every file of the deck into dir (created), each atomically.
void write_deck(const Deck& deck, const std::filesystem::path& dir);

}  // namespace rodflow::io
