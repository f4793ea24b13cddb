// `rodflow bench crosscheck`: minimal_dem against LIGGGHTS 3.8 on the downscaled CS scene of the
// shipped LIGGGHTS runs (500 R = 2 clumps, Lx = 21, Ly = 10, kn = 5e6, dt = 2e-5,
// mu_p = mu_w = 0.3, e = 0.7, V = 1, M_w = 1.2 M_g; paper Sec. II).
//
// One scene file drives both engines: `rodflow simulate` (this binary) and the deck of
// io/liggghts_deck.h (`liggghts -in in.cs`, or mpirun with ranks > 1). Each engine runs N
// independent realisations (replicas; realisation k has the scene seed + k - 1, which seeds
// minimal_dem's insertion and the deck's random fixes), two at a time (one core each) or one
// after the other, in a work directory (layout: crosscheck_runs.h). The LIGGGHTS dumps come back
// through the importer, and every trajectory goes through the same CaseAnalysis with the same
// options: slice profiles, the global S, theta_bar, k and the mean top-wall height, compared by
// the 2 sigma rule of crosscheck_compare.h on the realisation means. Insertions differ (different
// random generators), so only steady time averages are compared.
//
// Beds at rest: both engines settle for the same time before the drive starts, and the grains'
// kinetic energy (translational + rotational) per grain in the frame at the start of shear is
// recorded for every realisation and checked against a threshold (rest_kinetic_energy, 1e-3
// m g d: 0.15% of the sheared bed's). Why 7 time units were not enough: minimal_dem inserts its
// grains on a lattice of (length + gap)^3 cells, about 26 d tall for this scene, LIGGGHTS in a
// region filled to a packing fraction of 0.18, about 21 d tall; the last grains land near
// t = 6 and 5, and the impacts' energy then decays by a factor 2-4 per time unit, so at t = 7
// minimal_dem's bed still holds KE 65 (0.13 per grain), LIGGGHTS's about 8 (translational; the
// top wall is parked during settling and plays no part). The pile then creeps in small bursts (seed 1:
// 4e-4 to 1.1e-3 per grain between t = 12 and 14) before it comes to rest (below 1e-4 from
// t = 14.5; seed 2 still 1.9e-3 at t = 12). Measured at t = 16: minimal_dem seeds 1-3 at 7e-5,
// 3e-5 and 3e-5 per grain, LIGGGHTS seed 2 at 3e-6 (its imported dump; below 1e-4 from t ~ 12
// in its thermo output, seed 1 3e-4 at t = 12), so settle = 16 is the default.
//
// Matching the engines: both use the translational effective mass; gamman per LIGGGHTS type pair
// gives every contact minimal_dem's damping coefficient (the top wall's includes the rigid wall's
// whole mass, see io/liggghts_deck.cpp); minimal_dem evaluates the dashpot on the half-step
// velocity as LIGGGHTS does (damping_velocity = half_step, an option).
// The report directory (report.md, crosscheck.csv, profiles CSV, scene.toml, figures) is written
// as a whole.
#pragma once
#include <cstdint>
#include <string>

#include "rodflow/analysis/orientation.h"
#include "rodflow/bench/crosscheck_report.h"
#include "rodflow/scene/scene.h"

namespace rodflow::bench {

struct CrosscheckOptions {
  int replicas = 3;            // independent realisations per engine (seeds seed .. seed + replicas - 1)
  double settle = 16.0;        // the same settling time for both engines (no drive)
  double rest_kinetic_energy = 1e-3;  // a bed is at rest at the start of shear below this KE per grain (m g d)
  double run_time = 30.0;
  double output_interval = 0.25;
  double window_after = 10.0;  // driven time before the averaging window opens
  double strain_kinematic = 0.0, strain_orientation = 0.0;
  scene::DampingVelocity damping_velocity = scene::DampingVelocity::kHalfStep;
  analysis::OrderParameter order = analysis::OrderParameter::kPlanar;
  std::int64_t seed = 1;  // realisation 1's scene seed
  int ranks = 1;    // LIGGGHTS MPI ranks
  int threads = 0;  // minimal_dem threads (0: 1 when side by side, else its default)
  bool sequential = false;  // one run at a time (default: two, one core each)
  std::string work;  // work directory ("" : a temporary one)
  bool keep = false;   // keep the temporary work directory
  bool reuse = false;  // analyse the runs already in `work` again
  std::string notes;   // Markdown file appended to the report
  std::string liggghts = "liggghts";
  std::string output = "reports/crosscheck";
  bool IsValid(std::string* why) const;  // the message names the field
};

// The scene both engines run in realisation k (1-based; seed = o.seed + k - 1), resolved and validated.
scene::Scene crosscheck_scene(const CrosscheckOptions& o, int realisation = 1);

struct CrosscheckOutcome {
  CrosscheckRun run;
  std::string work_dir;
  bool work_kept = false;
};

// Runs (or with reuse re-reads) every realisation of both engines, imports, analyses, compares
// and writes the report directory. Beds not at rest are named on stderr and in the report. command_line: the provenance line of the report. Throws UsageError for invalid
// options, DataError when an engine or a file fails.
CrosscheckOutcome run_crosscheck(const CrosscheckOptions& o, const std::string& command_line);

}  // namespace rodflow::bench
