// What `rodflow bench dem` prints (see dem_speed_report.h).
#include "rodflow/bench/dem_speed_report.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "rodflow/bench/report_section.h"

namespace rodflow::bench {

// Peak resident memory per grain sphere: minimal_dem at its smallest and largest bed, the
// difference over the spheres added (what a sphere costs without the process's own libraries),
// LIGGGHTS at its 1-rank rows.
std::string memory_line(const DemSpeedResult& r) {
  const SpeedRow *lo = nullptr, *hi = nullptr;
  auto consider = [&](const SpeedRow& row) {
    if (row.engine != "minimal_dem" || row.peak_memory <= 0) return;
    if (!lo || row.grain_spheres < lo->grain_spheres) lo = &row;
    if (!hi || row.grain_spheres > hi->grain_spheres) hi = &row;
  };
  for (const SpeedRow& row : r.rows) consider(row);
  for (const SpeedRow& row : r.scaling) consider(row);
  if (!lo) return "";
  std::string out = strprintf("memory (peak resident set / grain spheres): minimal_dem %.0f B at %d clumps", lo->peak_memory / lo->grain_spheres,
                              lo->clumps);
  if (hi != lo && hi->grain_spheres > lo->grain_spheres)
    out += strprintf(", %.0f B at %d clumps (%.0f B per sphere added)", hi->peak_memory / hi->grain_spheres, hi->clumps,
                     (hi->peak_memory - lo->peak_memory) / (hi->grain_spheres - lo->grain_spheres));
  for (const SpeedRow& row : r.rows)
    if (row.engine == "liggghts" && row.peak_memory > 0)
      out += strprintf("; LIGGGHTS %.0f B at %d clumps (largest process)", row.peak_memory / row.grain_spheres, row.clumps);
  return out + "\n";
}

std::vector<RoundRatio> round_ratios(const DemSpeedResult& r) {
  std::vector<RoundRatio> out;
  for (const SpeedRow& m : r.rows) {
    const SpeedRow* l = m.engine == "minimal_dem" ? r.liggghts_one_rank(m.clumps) : nullptr;
    if (!l) continue;
    const std::size_t n = std::min(l->round_s_per_step.size(), m.round_s_per_step.size());
    for (std::size_t k = 0; k < n; ++k)
      out.push_back({m.clumps, static_cast<int>(k), m.workers, l->round_s_per_step[k], m.round_s_per_step[k]});
  }
  std::stable_sort(out.begin(), out.end(), [](const RoundRatio& a, const RoundRatio& b) {
    return a.clumps != b.clumps ? a.clumps < b.clumps : a.round < b.round;
  });
  return out;
}

std::string dem_speed_json(const DemSpeedResult& r) {
  const DemSpeedOptions& o = r.options;
  nlohmann::ordered_json j;
  j["scene"] = "cs, R = 2, Lx = 21 per 500 clumps, Ly = 10, kn = 5e6, dt = 2e-5, mu = 0.3";
  j["settle_time"] = o.settle;
  j["shear_steps"] = o.shear_steps;
  j["rounds"] = o.repeat;
  j["load_average_before"] = r.load_before;
  j["load_average_after"] = r.load_after;
  j["cores"] = r.cores;
  j["rows"] = nlohmann::json::array();
  for (const SpeedRow& row : r.rows) {
    nlohmann::ordered_json x;
    x["engine"] = row.engine;
    x["clumps"] = row.clumps;
    x[row.engine == "liggghts" ? "ranks" : "threads"] = row.workers;
    x["grain_spheres"] = row.grain_spheres;
    x["settle_steps"] = row.settle_steps;
    x["shear_steps"] = row.shear_steps;
    x["seconds_per_step"] = row.s_per_step;
    x["seconds_per_step_err"] = row.s_per_step_err;
    x["seconds_per_step_rounds"] = row.round_s_per_step;
    x["grain_sphere_steps_per_second"] = row.rate();
    x["seconds_per_grain_sphere_step"] = row.cost();
    x["cpu_seconds_per_step"] = row.cpu_s_per_step;
    x["cpu_share"] = row.cpu_share;
    x["cost_vs_first_clump_count"] = row.cost() / r.base_cost(row);
    const double lr = r.liggghts_rate(row.clumps);
    if (lr > 0) x["ratio_vs_liggghts"] = row.rate() / lr;
    if (row.parallel_fraction >= 0) x["parallel_step_fraction"] = row.parallel_fraction;
    if (row.engine == "minimal_dem") x["neighbor_builds"] = row.builds;
    x["wall_seconds"] = row.wall_seconds;
    if (row.peak_memory > 0) x["peak_memory_bytes_per_grain_sphere"] = row.peak_memory / row.grain_spheres;
    j["rows"].push_back(x);
  }
  j["rounds"] = nlohmann::json::array();
  for (const RoundRatio& q : round_ratios(r)) {
    nlohmann::ordered_json x;
    x["clumps"] = q.clumps;
    x["round"] = q.round + 1;
    x["threads"] = q.threads;
    x["liggghts_seconds_per_step"] = q.liggghts;
    x["minimal_dem_seconds_per_step"] = q.minimal_dem;
    x["ratio_vs_liggghts_1_rank"] = q.liggghts / q.minimal_dem;
    j["rounds"].push_back(x);
  }
  j["scaling"] = nlohmann::json::array();
  for (const SpeedRow& row : r.scaling) {
    nlohmann::ordered_json x;
    x["clumps"] = row.clumps;
    x["threads"] = row.workers;
    x["tiled"] = row.tiled;
    x["grain_spheres"] = row.grain_spheres;
    x["shear_steps"] = row.shear_steps;
    x["seconds_per_step"] = row.s_per_step;
    x["seconds_per_step_rounds"] = row.round_s_per_step;
    x["seconds_per_grain_sphere_step"] = row.cost();
    x["cost_vs_first_clump_count"] = row.cost() / r.base_cost(row);
    x["peak_memory_bytes_per_grain_sphere"] = row.peak_memory / row.grain_spheres;
    j["scaling"].push_back(x);
  }
  if (!r.dump_to_answer.empty()) {
    j["dump_to_answer"]["dump"] = r.options.dump_to_answer.dump;
    j["dump_to_answer"]["report"] = r.dump_to_answer;
  }
  j["wall_seconds"] = r.wall_seconds;
  return j.dump(2) + "\n";
}

std::string dem_speed_table(const DemSpeedResult& r) {
  const DemSpeedOptions& o = r.options;
  std::string out = strprintf(
      "bench dem: CS scene, R = 2, settle %g (%lld steps), shear %lld steps, %d round%s; load average %s before, %s after\n",
      o.settle, static_cast<long long>(std::llround(o.settle / 2e-5)), static_cast<long long>(o.shear_steps), o.repeat,
      o.repeat > 1 ? "s (each row: its best)" : "", r.load_before.c_str(), r.load_after.c_str());
  out += strprintf("%-11s %6s %7s %8s %21s %14s %17s %11s %8s %12s %9s %9s\n", "engine", "clumps", "workers", "spheres",
                "s/step", "sphere-steps/s", "s/sphere-step", "vs first N", "ratio", "cpu s/step", "cpu/wall", "wall s");
  for (const SpeedRow& row : r.rows) {
    const std::string err = row.s_per_step_err > 0 ? strprintf(" +- %.1e", row.s_per_step_err) : "";
    const double lr = r.liggghts_rate(row.clumps);
    const std::string ratio = lr > 0 ? strprintf("%.2f", row.rate() / lr) : "-";
    const std::string workers = strprintf("%d%s", row.workers, row.engine == "liggghts" ? "r" : "t");
    out += strprintf("%-11s %6d %7s %8.0f %12.3e%-9s %14.3e %17.3e %11.2f %8s %12.3e %9.2f %9.1f\n", row.engine.c_str(),
                  row.clumps, workers.c_str(), row.grain_spheres, row.s_per_step, err.c_str(), row.rate(), row.cost(),
                  row.cost() / r.base_cost(row), ratio.c_str(), row.cpu_s_per_step, row.cpu_share, row.wall_seconds);
    if (row.round_s_per_step.size() > 1) {
      out += strprintf("            (best of %zu rounds; s/step of the rounds:", row.round_s_per_step.size());
      for (double x : row.round_s_per_step) out += strprintf(" %.3e", x);
      out += ")\n";
    }
    if (row.parallel_fraction >= 0 && row.workers > 1 && 100 * row.parallel_fraction < 99.5)  // as printed, below 100%
      out += strprintf("            (%d threads used on %.0f%% of the steps: one thread timed faster on the others)\n",
                    row.workers, 100 * row.parallel_fraction);
  }
  const std::vector<RoundRatio> rounds = round_ratios(r);
  if (!rounds.empty()) {
    out += "every round, LIGGGHTS 1 rank against minimal_dem (the rows above keep each one's best):\n";
    out += strprintf("%6s %6s %16s %8s %16s %8s\n", "clumps", "round", "liggghts s/step", "threads", "minimal_dem", "ratio");
    for (const RoundRatio& q : rounds)
      out += strprintf("%6d %6d %16.3e %8d %16.3e %8.2f\n", q.clumps, q.round + 1, q.liggghts, q.threads, q.minimal_dem,
                       q.liggghts / q.minimal_dem);
  }
  if (!r.scaling.empty()) {
    out += strprintf("scaling: the settled %d-clump bed repeated along x, %lld warm-up steps, then the same grain-sphere "
                     "steps at every size:\n", r.scaling.front().clumps, 200LL);
    out += strprintf("%6s %8s %7s %7s %12s %15s %11s %16s\n", "clumps", "spheres", "threads", "steps", "s/step",
                     "s/sphere-step", "vs first N", "peak RSS/sphere");
    for (const SpeedRow& row : r.scaling)
      out += strprintf("%6d %8.0f %7d %7lld %12.3e %15.3e %11.3f %13.0f B\n", row.clumps, row.grain_spheres, row.workers,
                       static_cast<long long>(row.shear_steps), row.s_per_step, row.cost(), row.cost() / r.base_cost(row),
                       row.peak_memory / row.grain_spheres);
  }
  out += memory_line(r);
  if (!r.dump_to_answer.empty()) out += "dumps to answers, " + r.options.dump_to_answer.dump + ":\n" + r.dump_to_answer;
  out += strprintf("total %.1f s; ratio = grain-sphere-steps/s over the best LIGGGHTS row of the same size; "
                "vs first N = cost per grain-sphere step over the first clump count's; cpu/wall below the "
                "workers = a loaded machine (liggghts: share over its whole run)\n",
                r.wall_seconds);
  return out;
}

}  // namespace rodflow::bench
