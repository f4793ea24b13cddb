// Statistics against the averaging window (see window_study.h).
#include "rodflow/bench/window_study.h"

#include <algorithm>
#include <cmath>

#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::bench {

std::vector<WindowRow> window_study(const std::filesystem::path& path, const std::vector<double>& fractions,
                                    const analysis::AnalysisOptions& base, double wall_per_unit) {
  const schema::TrajectoryReader reader(path);
  const auto& times = reader.times();
  if (times.size() < 2) throw DataError(path.string() + ": fewer than 2 frames");
  // The steady start: the window the analysis would choose on the whole run.
  double steady = base.window_start.value_or(std::numeric_limits<double>::quiet_NaN());
  if (std::isnan(steady)) {
    analysis::CaseAnalysis probe(reader.header(), times, base);
    steady = probe.setup().window_start;
    if (std::isnan(steady)) {
      reader.for_each(0, 1, [&](const schema::Frame& f) { probe.accumulate(f); });
      steady = probe.setup().window_start;
    }
    if (std::isnan(steady)) {
      const analysis::CaseResult whole = analysis::analyze_trajectory(reader, base);
      steady = whole.setup.window_start;
    }
  }
  const double t_end = times.back();
  std::vector<WindowRow> rows;
  for (double f : fractions) {
    if (!(f > 0 && f <= 1)) throw UsageError("window fractions must be in (0, 1]");
    WindowRow row;
    row.case_name = path.stem().string();
    row.fraction = f;
    row.window_start = steady;
    const double end = steady + f * (t_end - steady);
    const auto last = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), end + 1e-9) - times.begin());
    if (last == 0) continue;
    row.window_end = times[last - 1];
    const Stopwatch clock;
    analysis::AnalysisOptions o = base;
    o.window_start = steady;
    analysis::CaseAnalysis a(reader.header(), std::span<const double>(times.data(), last), o);
    reader.for_each(0, last, [&](const schema::Frame& frame) { a.accumulate(frame); });
    try {
      row.result = a.reduce();
    } catch (const DataError&) {
      continue;  // too few frames in the window for this fraction
    }
    row.analysis_seconds = clock.seconds();
    row.global = row.result.global;
    row.frames = row.global.window_frames;
    row.run_time_needed = row.window_end - times.front();
    row.wall_seconds = wall_per_unit * row.run_time_needed;
    rows.push_back(std::move(row));
  }
  return rows;
}

fit::CaseProfile case_profile(const analysis::CaseResult& r, const std::string& name) {
  fit::CaseProfile c;
  const auto& p = r.profiles;
  c.name = name;
  c.source = name;
  c.aspect_ratio = r.global.aspect_ratio;
  c.s_definition = analysis::to_string(r.options.order);
  c.z = p.z;
  c.gdot = p.gdot;
  c.gdot_err = p.gdot_err;
  c.omega_paper = p.omega_paper;
  c.omega_err = p.omega_err;
  c.S = p.S;
  c.S_err = p.S_err;
  c.theta_bar = p.theta_bar;
  c.S_by[0] = p.S_planar;
  c.S_by_err[0] = p.S_planar_err;
  c.S_by[1] = p.S_director3d;
  c.S_by_err[1] = p.S_director3d_err;
  c.S_by[2] = p.S_qtensor;
  c.S_by_err[2] = p.S_qtensor_err;
  c.kinematic_ok.assign(p.kinematic_ok.begin(), p.kinematic_ok.end());
  c.orientation_ok.assign(p.orientation_ok.begin(), p.orientation_ok.end());
  c.global_S = r.global.S;
  c.global_S_err = r.global.S_err;
  c.global_theta_bar = r.global.theta_bar;
  c.validate();
  return c;
}

double bulk_solid_fraction(const analysis::CaseResult& r, double* error) {
  const auto& p = r.profiles;
  double sum = 0, var = 0;
  int n = 0;
  for (std::size_t k = 0; k < p.phi.size(); ++k) {
    if (!p.kinematic_ok[k] || !std::isfinite(p.phi[k])) continue;
    sum += p.phi[k];
    if (k < p.phi_err.size() && std::isfinite(p.phi_err[k])) var += p.phi_err[k] * p.phi_err[k];
    ++n;
  }
  if (error) *error = n ? std::sqrt(var) / n : std::nan("");
  return n ? sum / n : std::nan("");
}

}  // namespace rodflow::bench
