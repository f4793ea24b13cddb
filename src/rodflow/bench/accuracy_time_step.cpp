// Study 1 of `rodflow bench accuracy`: the DEM time step (see accuracy_time_step.h).
#include "rodflow/bench/accuracy_time_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rodflow/bench/report_section.h"
#include "rodflow/bench/stability.h"

namespace rodflow::bench {

using report::format_value;

namespace {

// A cell's value, or why there is none.
std::string verdict_cell(const RunVerdict& v, double x) {
  if (v.refused()) return "refused";
  if (!v.error.empty()) return "error: " + v.error;
  return format_value(x, 3);
}

// The cell at dt = (default dt) * 50 / fraction, capped at the stable limit (the default dt is
// t_c/50 at the smallest contact mass; t_c/10 is the limit itself).
scene::Scene at_fraction(scene::Scene s, double fraction) {
  s = scene::resolve(s);
  s.dt = std::min(s.dt * 50.0 / fraction, scene::max_stable_dt(s));
  return s;
}

}  // namespace

double TimeStepPoint::wall_rate() const { return dissipative.wall_seconds / std::max(1e-12, dissipative.simulated_time); }

scene::Scene time_step_cell(bool quick) {
  scene::Scene cell = downscaled_cell(scene::Kind::kCs, 2.0, 7.5, 6.2, 2.7, quick ? 1.0 : 2.0);
  cell.settle_time = 1.0;  // the ledger needs no settled bed: the top wall lands on falling grains
  return cell;
}

TimeStepPoint measure_time_step(const scene::Scene& cell, double fraction) {
  const scene::Scene contact = scene::preset(scene::Kind::kCs);  // kn 5e6, e 0.7, predicted damping velocity
  TimeStepPoint p;
  p.fraction = fraction;
  p.sphere_wall = impact(ImpactKind::kSphereWall, contact, fraction);
  p.sphere_sphere = impact(ImpactKind::kSphereSphere, contact, fraction);
  const scene::Scene phys = at_fraction(cell, fraction);
  scene::Scene cons = cell;
  cons.restitution = 1.0;
  cons.mu_p = cons.mu_w = 0.0;
  cons = at_fraction(cons, fraction);
  p.dt = phys.dt;
  std::fprintf(stderr, "bench accuracy: dt = t_c/%g ...\n", fraction);
  p.dissipative = run_checked(phys);
  p.conservative = run_checked(cons);
  return p;
}

report::Table time_step_table(std::span<const TimeStepPoint> points) {
  report::Table t;
  t.caption = "Time step: errors against the damped linear oscillator and the energy ledger (kn = 5e6, e = 0.7)";
  t.header = {"dt", "dt value", "e sphere-wall err", "e sphere-sphere err", "t_c sphere-wall err", "t_c sphere-sphere err",
              "impact max overlap / d", "ledger closure (e=1, mu=0)", "R decrease (e=0.7, mu=0.3)",
              "cell max overlap / d", "wall s per time unit", "cell wall s"};
  for (const TimeStepPoint& p : points) {
    const ImpactResult &w = p.sphere_wall, &s = p.sphere_sphere;
    const RunVerdict &vp = p.dissipative, &vc = p.conservative;
    t.rows.push_back({"t_c/" + format_value(p.fraction, 3), format_value(p.dt, 3), format_value(w.e_error(), 3),
                      format_value(s.e_error(), 3), format_value(w.tc_error(), 3), format_value(s.tc_error(), 3),
                      format_value(std::max(w.max_overlap, s.max_overlap), 3), verdict_cell(vc, vc.ledger),
                      verdict_cell(vp, vp.ledger), verdict_cell(vp, vp.max_overlap),
                      vp.refused() ? "–" : format_value(p.wall_rate(), 3), format_value(vp.wall_seconds + vc.wall_seconds, 3)});
  }
  return t;
}

report::Figure time_step_figure(std::span<const TimeStepPoint> points, std::int64_t clumps) {
  report::Figure f;
  f.name = "dt_errors";
  f.title = "DEM time step: error against cost";
  f.x_label = "wall seconds per simulated time unit (sheared cell, " + std::to_string(clumps) + " clumps)";
  f.y_label = "|relative error|";
  f.log_x = f.log_y = true;
  const char* names[] = {"e sphere-wall", "e sphere-sphere", "t_c sphere-wall", "t_c sphere-sphere", "ledger closure (e=1, mu=0)"};
  for (const char* name : names) f.series.push_back(report::titled_series(name, report::SeriesStyle::kLinesPoints));
  for (const TimeStepPoint& p : points) {
    const double errs[] = {p.sphere_wall.e_error(), p.sphere_sphere.e_error(), p.sphere_wall.tc_error(),
                           p.sphere_sphere.tc_error(), p.conservative.ledger};
    for (std::size_t k = 0; k < f.series.size(); ++k)
      if (std::isfinite(errs[k]) && errs[k] != 0) {
        f.series[k].x.push_back(p.wall_rate());
        f.series[k].y.push_back(std::abs(errs[k]));
      }
  }
  return f;
}

void time_step_study(bool quick, const std::filesystem::path& dir, std::ostream& md) {
  const scene::Scene cell = time_step_cell(quick);
  std::vector<TimeStepPoint> points;
  for (double fraction : kTimeStepFractions) points.push_back(measure_time_step(cell, fraction));
  md << "## 1. DEM time step\n\n"
     << "Impacts at speed 1 (no gravity, frictionless): e = rebound / approach speed, t_c from the gap's zero "
        "crossings (linear interpolation between steps), against e = 0.7 and t_c = pi/sqrt(k/m_eff - (gamma/2m_eff)^2) "
        "(m_eff = 1 sphere-wall, 1/2 sphere-sphere; dt = t_c/f of that contact). Sheared cell: CS, "
     << cell.n_particles << " R = 2 clumps, Lx = " << cell.lx << ", Ly = " << cell.ly << ", settle " << cell.settle_time
     << " + shear " << cell.run_time << " time units, dt = t_c/f at the grain-grain contact mass. The ledger: minimal_dem "
        "accumulates the walls' work W but no dissipation, so R = E_0 + W - (E_kin + E_rot + E_pot + E_elastic) is the "
        "dissipation the ledger implies. With e = 1 and mu = 0 nothing dissipates, and max |R| / scale is the closure; "
        "with the paper's law R must never decrease, and the column gives its summed decreases / scale "
        "(scale = max|W| + max|dE_pot| + max E_kin; energies sampled every 10 steps).\n\n";
  add_table(dir, md, time_step_table(points), "dt.csv");
  add_figure(dir, md, time_step_figure(points, cell.n_particles));
}

}  // namespace rodflow::bench
