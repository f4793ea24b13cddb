// Study 1 of `rodflow bench accuracy`: the DEM time step. For dt = t_c/10 ... t_c/200: the
// restitution and contact-time errors of one linear spring-dashpot contact (paper Sec. II)
// against the damped linear oscillator, sphere-wall and sphere-sphere (dem_checks.h impact()),
// and on a small sheared CS cell the energy-ledger closure without dissipation (e = 1, mu = 0),
// the decrease of the implied dissipation with the paper's contact law, the largest overlap and
// the wall seconds per simulated time unit (dem_checks.h run_checked()).
#pragma once
#include <ostream>
#include <filesystem>
#include <span>
#include <vector>

#include "rodflow/bench/dem_checks.h"
#include "rodflow/report/figure.h"
#include "rodflow/report/table.h"

namespace rodflow::bench {

// The measurements at one dt = t_c / fraction.
struct TimeStepPoint {
  double fraction = 0;
  double dt = 0;  // of the sheared cell with the paper's law
  ImpactResult sphere_wall, sphere_sphere;
  RunVerdict dissipative;   // the cell with e = 0.7, mu = 0.3
  RunVerdict conservative;  // the cell with e = 1, mu = 0
  // Wall seconds per simulated time unit of the dissipative cell.
  double wall_rate() const;
};

inline const std::vector<double> kTimeStepFractions = {10, 20, 50, 100, 200};  // dt = t_c / f

// The sheared cell: CS, 60 R = 2 clumps, Lx = 7.5, Ly = 6.2, settle 1, shear 1 (quick) or 2.
scene::Scene time_step_cell(bool quick);

TimeStepPoint measure_time_step(const scene::Scene& cell, double fraction);

report::Table time_step_table(std::span<const TimeStepPoint> points);
report::Figure time_step_figure(std::span<const TimeStepPoint> points, std::int64_t clumps);

// Measures every fraction and appends section 1 (text, dt.csv, the figure) to the report in dir.
void time_step_study(bool quick, const std::filesystem::path& dir, std::ostream& md);

}  // namespace rodflow::bench
