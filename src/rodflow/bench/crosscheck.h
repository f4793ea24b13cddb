// `rodflow bench crosscheck`: minimal_dem against LIGGGHTS 3.8 on the downscaled CS scene of the
// shipped LIGGGHTS runs (500 R = 2 clumps, Lx = 21, Ly = 10, kn = 5e6, dt = 2e-5,
// mu_p = mu_w = 0.3, e = 0.7, V = 1, M_w = 1.2 M_g; paper Sec. II).
//
// One scene file drives both engines: `rodflow simulate` (this binary) and the deck of
// io/liggghts_deck.h (`liggghts -in in.cs`, or mpirun with ranks > 1), run side by side (one core
// each) or one after the other, in a work directory. The LIGGGHTS dumps come back through the
// importer, and both trajectories go through the same CaseAnalysis with the same options: slice
// profiles, the global S, theta_bar, k and the mean top-wall height, compared by the 2 sigma rule of
// crosscheck_compare.h. Insertions differ (different random generators), so only steady time
// averages are compared.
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
  double settle = 7.0;
  double run_time = 30.0;
  double output_interval = 0.25;
  double window_after = 10.0;  // driven time before the averaging window opens
  double strain_kinematic = 0.0, strain_orientation = 0.0;
  scene::DampingVelocity damping_velocity = scene::DampingVelocity::kHalfStep;
  analysis::OrderParameter order = analysis::OrderParameter::kPlanar;
  std::int64_t seed = 1;
  int ranks = 1;    // LIGGGHTS MPI ranks
  int threads = 0;  // minimal_dem threads (0: 1 when side by side, else its default)
  bool sequential = false;
  std::string work;  // work directory ("" : a temporary one)
  bool keep = false;   // keep the temporary work directory
  bool reuse = false;  // analyse the runs already in `work` again
  std::string notes;   // Markdown file appended to the report
  std::string liggghts = "liggghts";
  std::string output = "reports/crosscheck";
  bool IsValid(std::string* why) const;  // the message names the field
};

// The scene both engines run (resolved and validated).
scene::Scene crosscheck_scene(const CrosscheckOptions& o);

struct CrosscheckOutcome {
  CrosscheckRun run;
  std::string work_dir;
  bool work_kept = false;
};

// Runs (or with reuse re-reads) both engines, imports, analyses, compares and writes the report
// directory. command_line: the provenance line of the report. Throws UsageError for invalid
// options, DataError when an engine or a file fails.
CrosscheckOutcome run_crosscheck(const CrosscheckOptions& o, const std::string& command_line);

}  // namespace rodflow::bench
