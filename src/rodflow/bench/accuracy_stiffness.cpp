// Study 3 of `rodflow bench accuracy`: the stiffness (see accuracy_stiffness.h).
#include "rodflow/bench/accuracy_stiffness.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "rodflow/analysis/case_analysis.h"
#include "rodflow/bench/engine_run.h"
#include "rodflow/bench/report_section.h"
#include "rodflow/bench/stability.h"
#include "rodflow/bench/window_study.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::bench {

using report::format_value;

namespace {

// The largest "max_overlap" observable over the frames (0 when the trajectory has none).
double largest_overlap(const schema::TrajectoryReader& reader) {
  double overlap = 0;
  const auto& names = reader.header().observables;
  const auto it = std::find(names.begin(), names.end(), "max_overlap");
  if (it != names.end())
    reader.for_each(0, reader.frames(),
                    [&](const schema::Frame& fr) { overlap = std::max(overlap, fr.observables[it - names.begin()]); });
  return overlap;
}

StiffnessRun run_at(const scene::Scene& cell, double kn, int threads, const std::filesystem::path& work) {
  scene::Scene s = cell;
  s.kn = kn;
  s = scene::resolve(s);  // dt = t_c/50 at this kn
  const nlohmann::json j = simulate_scene(s, work, "stiff_" + format_value(kn, 2), threads, "bench accuracy");
  const schema::TrajectoryReader reader(j["trajectory"].get<std::string>());
  analysis::AnalysisOptions ao;
  ao.strain_kinematic = 1.0;
  ao.strain_orientation = 2.0;
  const analysis::CaseResult r = analysis::analyze_trajectory(reader, ao);
  StiffnessRun run;
  run.kn = kn;
  run.dt = s.dt;
  run.wall_seconds = j["wall_seconds"].get<double>();
  run.simulated_time = j["time"].get<double>();
  run.max_overlap = largest_overlap(reader);
  run.S = r.global.S;
  run.S_err = r.global.S_err;
  run.theta_bar = r.global.theta_bar;
  run.theta_bar_err = r.global.theta_bar_err;
  run.k = r.global.k;
  run.k_err = r.global.k_err;
  run.steps = j["steps"].get<std::size_t>();
  run.phi = bulk_solid_fraction(r, &run.phi_err);
  return run;
}

report::Series series(const char* title, report::SeriesStyle style) { return report::titled_series(title, style); }

}  // namespace

scene::Scene stiffness_cell(bool quick) {
  scene::Scene cell = downscaled_cell(scene::Kind::kCs, 2.0, quick ? 7.5 : 10.5, 10.0, 5.0, quick ? 4.0 : 20.0);
  cell.output_interval = 0.1;
  return cell;
}

report::Table stiffness_table(std::span<const StiffnessRun> runs) {
  const StiffnessRun& ref = runs.back();
  report::Table t;
  t.caption = "Stiffness at dt = t_c/50: the rigid limit and its cost (reference: kn = " + format_value(ref.kn, 2) + ")";
  t.header = {"kn", "dt", "steps", "wall s", "S", "theta_bar (deg)", "phi (kinematic slices)", "k", "max overlap / d (frames)",
              "|S - S_ref|", "|phi - phi_ref|", "|k - k_ref|"};
  for (const StiffnessRun& r : runs)
    t.rows.push_back({format_value(r.kn, 2), format_value(r.dt, 3), std::to_string(r.steps), format_value(r.wall_seconds, 3),
                      value_cell(r.S, r.S_err), value_cell(r.theta_bar, r.theta_bar_err), value_cell(r.phi, r.phi_err),
                      value_cell(r.k, r.k_err), format_value(r.max_overlap, 3), format_value(std::abs(r.S - ref.S), 2),
                      format_value(std::abs(r.phi - ref.phi), 2), format_value(std::abs(r.k - ref.k), 2)});
  return t;
}

report::Figure stiffness_values_figure(std::span<const StiffnessRun> runs) {
  report::Figure f;
  f.name = "stiffness_values";
  f.title = "S, phi and k against kn (dt = t_c/50)";
  f.x_label = "kn (m g / d)";
  f.y_label = "value";
  f.log_x = true;
  f.series = {series("S", report::SeriesStyle::kErrorBars), series("phi", report::SeriesStyle::kErrorBars),
              series("k", report::SeriesStyle::kErrorBars)};
  for (const StiffnessRun& r : runs) {
    const double values[][2] = {{r.S, r.S_err}, {r.phi, r.phi_err}, {r.k, r.k_err}};
    for (std::size_t k = 0; k < 3; ++k) {
      f.series[k].x.push_back(r.kn);
      f.series[k].y.push_back(values[k][0]);
      f.series[k].y_err.push_back(std::isfinite(values[k][1]) ? values[k][1] : 0.0);
    }
  }
  return f;
}

report::Figure stiffness_cost_figure(std::span<const StiffnessRun> runs) {
  const StiffnessRun& ref = runs.back();
  report::Figure f;
  f.name = "stiffness_cost";
  f.title = "Departure from the stiffest run against cost";
  f.x_label = "wall seconds";
  f.y_label = "|value - value(kn = " + format_value(ref.kn, 2) + ")|";
  f.log_x = f.log_y = true;
  f.series = {series("S", report::SeriesStyle::kLinesPoints), series("phi", report::SeriesStyle::kLinesPoints),
              series("k", report::SeriesStyle::kLinesPoints)};
  for (const StiffnessRun& r : runs.first(runs.size() - 1)) {
    const double departures[] = {std::abs(r.S - ref.S), std::abs(r.phi - ref.phi), std::abs(r.k - ref.k)};
    for (std::size_t k = 0; k < 3; ++k)
      if (std::isfinite(departures[k]) && departures[k] > 0) {
        f.series[k].x.push_back(r.wall_seconds);
        f.series[k].y.push_back(departures[k]);
      }
  }
  return f;
}

void stiffness_study(bool quick, int threads, const std::filesystem::path& work, const std::filesystem::path& dir,
                     std::ostream& md) {
  const scene::Scene cell = stiffness_cell(quick);
  std::vector<StiffnessRun> runs;
  for (double kn : kStiffnesses) runs.push_back(run_at(cell, kn, threads, work));
  md << "## 3. Stiffness (the rigid limit)\n\n"
     << "CS, R = 2, " << cell.n_particles << " clumps, Lx = " << cell.lx << ", Ly = " << cell.ly << ", settle " << cell.settle_time
     << " + shear " << cell.run_time << ", frames every " << cell.output_interval
     << "; dt = t_c/50 at each kn; analysed with the automatic window, strain thresholds 1 and 2. phi is the mean "
        "solid fraction over the kinematic slices. Each row is one run (one seed): differences smaller than the "
        "error bars are noise, not stiffness.\n\n";
  add_table(dir, md, stiffness_table(runs), "stiffness.csv");
  add_figure(dir, md, stiffness_values_figure(runs));
  add_figure(dir, md, stiffness_cost_figure(runs));
}

}  // namespace rodflow::bench
