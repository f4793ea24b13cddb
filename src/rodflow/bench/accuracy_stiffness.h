// Study 3 of `rodflow bench accuracy`: the stiffness (the rigid limit). kn = 5e4 ... 5e7 at
// dt = t_c/50 on a downscaled CS cell (paper Sec. II): S, theta_bar, the bulk solid fraction phi
// and k of each run and what each run cost, the stiffest run taken as the rigid-limit reference.
#pragma once
#include <cstddef>
#include <filesystem>
#include <ostream>
#include <span>
#include <vector>

#include "rodflow/report/figure.h"
#include "rodflow/report/table.h"
#include "rodflow/scene/scene.h"

namespace rodflow::bench {

inline const std::vector<double> kStiffnesses = {5e4, 5e5, 5e6, 5e7};  // kn, m g / d

// One run at one stiffness.
struct StiffnessRun {
  double kn = 0, dt = 0, wall_seconds = 0, simulated_time = 0;
  double max_overlap = 0;  // d, over the frames
  double S = 0, S_err = 0, theta_bar = 0, theta_bar_err = 0, phi = 0, phi_err = 0, k = 0, k_err = 0;
  std::size_t steps = 0;
};

// CS, R = 2, Lx = 7.5 (quick) or 10.5, Ly = 10, shear 4 (quick) or 20, frames every 0.1.
scene::Scene stiffness_cell(bool quick);

// The table and the two figures (values against kn; departure from the last run against cost).
// The last run is the reference.
report::Table stiffness_table(std::span<const StiffnessRun> runs);
report::Figure stiffness_values_figure(std::span<const StiffnessRun> runs);
report::Figure stiffness_cost_figure(std::span<const StiffnessRun> runs);

// Runs `rodflow simulate` at each stiffness in work, analyses the runs and appends section 3 to
// the report in dir.
void stiffness_study(bool quick, int threads, const std::filesystem::path& work, const std::filesystem::path& dir,
                     std::ostream& md);

}  // namespace rodflow::bench
