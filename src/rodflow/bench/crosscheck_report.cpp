// The report of the cross-check (see crosscheck_report.h).
#include "rodflow/bench/crosscheck_report.h"

#include <cmath>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

namespace rodflow::bench {

using report::format_value;

namespace {

constexpr const char* kDash = "–";

std::string cell(double v, double e) { return std::isfinite(v) ? report::format_with_error(v, e) : kDash; }
std::string number(double v, int digits) { return std::isfinite(v) ? format_value(v, digits) : kDash; }

nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

const ComparisonRow* find_row(const std::vector<ComparisonRow>& rows, const std::string& quantity) {
  for (const ComparisonRow& r : rows)
    if (r.quantity == quantity) return &r;
  return nullptr;
}

// Realisation k's value of a global row for one engine (NaN when absent).
double realisation_value(const std::vector<ComparisonRow>& rows, const std::string& quantity, bool minimal_dem,
                         std::size_t k) {
  const ComparisonRow* r = find_row(rows, quantity);
  if (!r) return NAN;
  const RealisationEstimate& e = minimal_dem ? r->a : r->b;
  return k < e.values.size() ? e.values[k] : NAN;
}

bool at_rest(const RealisationSummary& r, double threshold) {
  return std::isfinite(r.rest_kinetic_energy) && r.rest_kinetic_energy <= threshold;
}

report::Series mean_series(const std::string& title, const std::vector<ComparisonRow>& rows, const std::string& q,
                           bool minimal_dem, double shift) {
  report::Series s;
  s.title = title;
  s.style = report::SeriesStyle::kErrorBars;
  for (const ComparisonRow& r : rows) {
    const RealisationEstimate& e = minimal_dem ? r.a : r.b;
    if (r.quantity != q || !std::isfinite(e.mean())) continue;
    s.x.push_back(r.z + shift);  // side by side: the two engines' points are offset a little in z
    s.y.push_back(e.mean());
    s.y_err.push_back(std::isfinite(e.error()) ? e.error() : 0.0);
  }
  return s;
}

report::Series realisation_points(const std::string& title, const std::vector<ComparisonRow>& rows,
                                  const std::string& q, bool minimal_dem, double shift) {
  report::Series s;
  s.title = title;
  for (const ComparisonRow& r : rows) {
    const RealisationEstimate& e = minimal_dem ? r.a : r.b;
    if (r.quantity != q) continue;
    for (double v : e.values)
      if (std::isfinite(v)) {
        s.x.push_back(r.z + shift);
        s.y.push_back(v);
      }
  }
  return s;
}

void scene_section(std::ostream& md, const CrosscheckRun& r) {
  const scene::Scene& s = r.scene;
  md << "## Scene (one scene file for both engines, one seed per realisation: `scene.toml`)\n\n"
     << "CS cell, " << s.n_particles << " R = " << format_value(s.aspect_ratio, 3) << " clumps, Lx = "
     << format_value(s.lx, 4) << ", Ly = " << format_value(s.ly, 4) << ", kn = " << format_value(s.kn, 3)
     << ", kt/kn = " << format_value(s.kt_over_kn, 4) << ", e = " << format_value(s.restitution, 3)
     << ", mu_p = mu_w = " << format_value(s.mu_p, 3) << ", dt = " << format_value(s.dt, 3)
     << ", M_w = " << format_value(s.m_tilde, 3) << " M_g, V = " << format_value(s.v_tilde, 3)
     << ". Settling " << format_value(s.settle_time, 4) << " (no drive), then " << format_value(s.run_time, 4)
     << " driven, a frame every " << format_value(s.output_interval, 4) << ". " << r.replicas
     << (r.replicas == 1 ? " realisation" : " independent realisations") << " per engine, seed" << (r.replicas == 1 ? " " : "s ")
     << s.seed;
  if (r.replicas > 1) md << "–" << s.seed + r.replicas - 1 << " (realisation k: seed " << s.seed << " + k − 1)";
  md << "; each engine draws its insertion from the seed with its own random generator (LIGGGHTS: the deck's "
        "particletemplate, particledistribution and insert/pack seeds), so the two engines' packings differ even at "
        "the same seed and only steady averages are compared.\n\n"
     << "Contact law matched on both sides: translational effective mass; per LIGGGHTS type pair gamman gives "
        "minimal_dem's damping coefficient, including the grain–top-wall pair at the rigid wall's reduced mass "
        "M M_w/(M + M_w) (LIGGGHTS multiplies gamman by the single bump's meff, so the deck scales it); minimal_dem's "
        "dashpot velocity `damping_velocity = \""
     << scene::to_string(s.damping_velocity) << "\"`"
     << (s.damping_velocity == scene::DampingVelocity::kHalfStep ? " (LIGGGHTS's)" : " (LIGGGHTS uses half_step)")
     << ". LIGGGHTS estimates the clump mass and inertia by Monte Carlo; rodflow uses the exact union.\n\n";
}

void runs_section(std::ostream& md, const CrosscheckRun& r) {
  md << "## Runs\n\n"
     << "minimal_dem: `" << r.minimal_dem.command << "`; LIGGGHTS: `" << r.liggghts.command
     << "` (in its realisation's folder). "
     << (r.workers == 1 ? "The runs went one after the other."
                        : "The runs went " + std::to_string(r.workers) +
                              " at a time, one core each (the machine has others' jobs too: wall times are not benchmarks).")
     << (r.reused ? " Wall times from the earlier run in the work directory (engines.json, else the engines' own logs: "
                    "minimal_dem's summary line and the sum of LIGGGHTS's `Loop time` per run segment)."
                  : "")
     << " Import of " << r.dump_files << " dump files";
  for (std::size_t k = 0; k < r.import_summaries.size(); ++k)
    md << (k == 0 ? ": " : "; ") << r.liggghts.realisations.at(k).name << " " << r.import_summaries[k];
  md << ". Total " << format_value(r.total_seconds, 4) << " s.\n\n";
  for (const auto& n : r.liggghts_notes) md << "    " << n << "\n";
  if (!r.liggghts_notes.empty()) md << "\n";
  if (!r.import_warnings.empty()) {
    md << "Import warnings:\n\n";
    for (const auto& w : r.import_warnings) md << "- " << w << "\n";
    md << "\n";
  }
}

void rest_section(std::ostream& md, const CrosscheckRun& r) {
  const std::vector<std::string> restless = r.not_at_rest();
  md << "## Realisations and the bed at the start of shear\n\n"
     << "KE: the grains' kinetic energy (translational + rotational) per grain, in m g d (m the mass of a d-sphere), "
        "in the frame nearest to the start of shear (t = "
     << format_value(r.scene.settle_time, 4) << "); the bed counts as at rest below " << format_value(r.rest_threshold, 3)
     << ". S, θ̄, k and the top-wall height: each realisation's global value over the averaging window.\n\n"
     << report::to_markdown(realisations_table(r)) << "\n";
  if (restless.empty()) {
    md << "Every realisation started shearing from a bed at rest.\n\n";
  } else {
    md << "**Not at rest when the shear started:**";
    for (const auto& n : restless) md << " " << n;
    md << ". A longer settling time (`--settle`) gives them a bed at rest.\n\n";
  }
}

void analysis_section(std::ostream& md, const CrosscheckRun& r) {
  const analysis::AnalysisOptions& ao = r.analysis;
  md << "## Analysis (the same options for every run)\n\n"
     << "Slices of " << format_value(ao.slice, 3) << " d from the bottom bumps' centres, bulk filter "
     << format_value(ao.bulk, 3) << " d from the sidewalls, shear start t = " << format_value(*ao.shear_start, 4)
     << ", averaging window " << format_value(*ao.window_start, 4) << " <= t <= " << format_value(r.window_end, 4)
     << ", strain thresholds " << format_value(ao.strain_kinematic.value_or(NAN), 3) << " (kinematic) and "
     << format_value(ao.strain_orientation.value_or(NAN), 3) << " (orientation), S definition " << analysis::to_string(ao.order)
     << ", dv_x/dz in-slice fit.\n\n"
     << "**Errors.** Per quantity and engine: the mean over realisations ± its standard error sd/√N; `sd`, the "
        "between-realisation standard deviation; `block err`, the mean of the realisations' block-averaged "
        "standard errors in time (analysis/block_average.h), which measure one run's time noise but not what "
        "differs between insertions; `sd/block`, how many block errors the realisations actually spread over "
        "(about 1 if a single run's error bar were honest).\n\n"
     << "**Rule:** agree when |Δ| ≤ 2 σ_c, Δ = mean(minimal_dem) − mean(LIGGGHTS), σ_c = sqrt(sem_minimal_dem² + "
        "sem_LIGGGHTS²), the standard errors of the two means over realisations (`σ from` = realisations). ";
  if (r.replicas == 1)
    md << "With one realisation per engine there is no spread to measure: σ_c falls back to the block errors of "
          "the single runs (`σ from` = block errors), which understate the realisation spread, so a disagreement of "
          "a few σ can still be another realisation of the packing.";
  else
    md << "With " << r.replicas << " realisations the standard error itself is uncertain (about ±"
       << format_value(100.0 / std::sqrt(2.0 * (r.replicas - 1)), 2)
       << "% for a normal spread); where an engine has a single finite realisation its block error stands in "
          "(`σ from` = mixed).";
  md << "\n\n";
}

}  // namespace

double EngineSummary::wall_seconds() const {
  double s = 0;
  for (const RealisationSummary& r : realisations) s += r.wall_seconds;
  return s;
}

std::vector<std::string> CrosscheckRun::not_at_rest() const {
  std::vector<std::string> names;
  for (const EngineSummary* e : {&minimal_dem, &liggghts})
    for (const RealisationSummary& r : e->realisations)
      if (!at_rest(r, rest_threshold)) names.push_back(r.name);
  return names;
}

report::Table comparison_table(const std::vector<ComparisonRow>& rows) {
  report::Table t;
  t.header = {"quantity", "z (d)",    "minimal_dem", "sd",      "block err", "sd/block", "LIGGGHTS",
              "sd",       "block err", "sd/block",    "Δ",       "|Δ|/σ_c",   "σ from",   "verdict"};
  for (const ComparisonRow& r : rows) {
    std::vector<std::string> row = {r.quantity, std::isfinite(r.z) ? format_value(r.z, 3) : "global"};
    for (const RealisationEstimate* e : {&r.a, &r.b}) {
      row.push_back(cell(e->mean(), e->error()));
      row.push_back(number(e->spread(), 2));
      row.push_back(number(e->mean_block_error(), 2));
      row.push_back(number(e->spread_ratio(), 2));
    }
    row.push_back(r.comparable() ? report::format_with_error(r.difference(), r.sigma()) : kDash);
    row.push_back(r.comparable() ? format_value(r.score(), 2) : kDash);
    row.push_back(to_string(r.basis()));
    row.push_back(r.verdict());
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string comparison_csv(const std::vector<ComparisonRow>& rows) {
  std::ostringstream os;
  os.precision(10);
  os << "quantity,z";
  for (const char* e : {"minimal_dem", "liggghts"})
    os << ',' << e << ',' << e << "_sem," << e << "_sd," << e << "_block_err," << e << "_n";
  os << ",difference,sigma_combined,score,basis,agree\n";
  for (const ComparisonRow& r : rows) {
    os << '"' << r.quantity << "\"," << r.z;
    for (const RealisationEstimate* e : {&r.a, &r.b})
      os << ',' << e->mean() << ',' << e->standard_error() << ',' << e->spread() << ',' << e->mean_block_error() << ','
         << e->count();
    os << ',' << r.difference() << ',' << r.sigma() << ',' << r.score() << ',' << to_string(r.basis()) << ','
       << (r.comparable() ? (r.agree() ? 1 : 0) : -1) << "\n";
  }
  return os.str();
}

report::Table realisations_table(const CrosscheckRun& run) {
  report::Table t;
  t.header = {"run", "seed", "t", "KE per grain", "at rest", "S", "θ̄ (deg)", "k", "top-wall height", "wall s"};
  for (const EngineSummary* e : {&run.minimal_dem, &run.liggghts})
    for (std::size_t k = 0; k < e->realisations.size(); ++k) {
      const RealisationSummary& r = e->realisations[k];
      const bool md = e == &run.minimal_dem;
      t.rows.push_back({r.name, std::to_string(r.seed), number(r.rest_time, 4), number(r.rest_kinetic_energy, 3),
                        at_rest(r, run.rest_threshold) ? "yes" : "NO",
                        number(realisation_value(run.rows, "S (global)", md, k), 4),
                        number(realisation_value(run.rows, "theta_bar (global)", md, k), 3),
                        number(realisation_value(run.rows, "k (global)", md, k), 3),
                        number(realisation_value(run.rows, "top-wall height (global)", md, k), 4),
                        number(r.wall_seconds, 4)});
    }
  return t;
}

std::string realisations_csv(const CrosscheckRun& run) {
  std::ostringstream os;
  os.precision(10);
  os << "quantity,z,engine,realisation,seed,value,block_err\n";
  for (const ComparisonRow& r : run.rows)
    for (const auto& [engine, e, summary] : {std::tuple{"minimal_dem", &r.a, &run.minimal_dem},
                                             std::tuple{"liggghts", &r.b, &run.liggghts}})
      for (std::size_t k = 0; k < e->values.size(); ++k)
        os << '"' << r.quantity << "\"," << r.z << ',' << engine << ',' << k + 1 << ','
           << (k < summary->realisations.size() ? summary->realisations[k].seed : 0) << ',' << e->values[k] << ','
           << (k < e->block_errors.size() ? e->block_errors[k] : NAN) << "\n";
  return os.str();
}

std::string profiles_csv(const analysis::Profiles& p) {
  std::ostringstream os;
  os.precision(10);
  os << "z,n,v,v_err,gdot,gdot_err,omega_paper,omega_err,S,S_err,theta_bar,theta_bar_err,phi,phi_err\n";
  for (std::size_t k = 0; k < p.z.size(); ++k)
    os << p.z[k] << ',' << p.n[k] << ',' << p.v[k] << ',' << p.v_err[k] << ',' << p.gdot[k] << ',' << p.gdot_err[k]
       << ',' << p.omega_paper[k] << ',' << p.omega_err[k] << ',' << p.S[k] << ',' << p.S_err[k] << ','
       << p.theta_bar[k] << ',' << p.theta_bar_err[k] << ',' << p.phi[k] << ',' << p.phi_err[k] << "\n";
  return os.str();
}

report::Figure profile_figure(const ProfileQuantity& q, const std::vector<ComparisonRow>& rows, double window_start) {
  report::Figure f;
  f.name = "crosscheck_" + q.name;
  f.title = q.label + " by slice: minimal_dem and LIGGGHTS, window t >= " + format_value(window_start, 4);
  f.x_label = "z (d above the bottom bumps' centres)";
  f.y_label = q.label;
  f.series.push_back(mean_series("minimal_dem (mean)", rows, q.name, true, -0.05));
  f.series.push_back(mean_series("LIGGGHTS 3.8 (mean)", rows, q.name, false, 0.05));
  f.series.push_back(realisation_points("minimal_dem realisations", rows, q.name, true, -0.15));
  f.series.push_back(realisation_points("LIGGGHTS realisations", rows, q.name, false, 0.15));
  return f;
}

std::string crosscheck_markdown(const CrosscheckRun& r) {
  const Tally t = tally(r.rows);
  std::ostringstream md;
  md << "# Cross-check: minimal_dem against LIGGGHTS 3.8 on the downscaled CS scene\n\n"
     << "Written by `" << r.command_line << "` (rodflow " << r.version << ", " << r.timestamp << ").\n\n";
  scene_section(md, r);
  runs_section(md, r);
  rest_section(md, r);
  analysis_section(md, r);
  md << "## Result: " << t.agree << " of " << t.comparable << " comparisons agree\n\n"
     << report::to_markdown(comparison_table(r.rows)) << "\n";
  for (const auto& name : r.figures) md << "![" << name << "](figures/" << name << ".png)\n";
  if (!r.figure_note.empty()) md << "\n" << r.figure_note << "\n";
  if (!r.notes.empty()) md << "\n## Notes\n\n" << r.notes << "\n";
  md << "\nFiles: `crosscheck.csv` (the table, numeric), `realisations.csv` (every row's value per realisation), "
        "`profiles_<run>.csv` (each realisation's slice profiles), `scene.toml`, `figures/`.\n";
  return md.str();
}

std::string crosscheck_json(const CrosscheckRun& r, const std::string& report_dir, const std::string& work_dir) {
  const Tally t = tally(r.rows);
  nlohmann::ordered_json j;
  j["report"] = report_dir;
  j["work"] = work_dir;
  j["replicas"] = r.replicas;
  j["minimal_dem_seconds"] = r.minimal_dem.wall_seconds();
  j["liggghts_seconds"] = r.liggghts.wall_seconds();
  j["total_seconds"] = r.total_seconds;
  j["agree"] = t.agree;
  j["comparable"] = t.comparable;
  j["not_at_rest"] = r.not_at_rest();
  j["realisations"] = nlohmann::json::array();
  for (const EngineSummary* e : {&r.minimal_dem, &r.liggghts})
    for (const RealisationSummary& x : e->realisations)
      j["realisations"].push_back({{"name", x.name},
                                   {"seed", x.seed},
                                   {"rest_time", json_number(x.rest_time)},
                                   {"rest_kinetic_energy_per_grain", json_number(x.rest_kinetic_energy)},
                                   {"at_rest", at_rest(x, r.rest_threshold)},
                                   {"wall_seconds", json_number(x.wall_seconds)}});
  j["rows"] = nlohmann::json::array();
  for (const ComparisonRow& row : r.rows)
    j["rows"].push_back({{"quantity", row.quantity},
                         {"z", json_number(row.z)},
                         {"minimal_dem", json_number(row.a.mean())},
                         {"minimal_dem_err", json_number(row.a.error())},
                         {"minimal_dem_block_err", json_number(row.a.mean_block_error())},
                         {"liggghts", json_number(row.b.mean())},
                         {"liggghts_err", json_number(row.b.error())},
                         {"liggghts_block_err", json_number(row.b.mean_block_error())},
                         {"basis", to_string(row.basis())},
                         {"verdict", row.verdict()}});
  return j.dump(2) + "\n";
}

std::string crosscheck_summary(const CrosscheckRun& r, const std::string& report_dir, const std::string& kept_work_dir) {
  const Tally t = tally(r.rows);
  const std::vector<std::string> restless = r.not_at_rest();
  std::ostringstream os;
  os << report::to_markdown(comparison_table(r.rows)) << "\n"
     << "bench crosscheck: " << t.agree << " of " << t.comparable << " comparisons agree (|Δ| <= 2 σ_c, "
     << (r.replicas == 1 ? "block errors of one realisation per engine"
                         : "σ_c from " + std::to_string(r.replicas) + " realisations per engine")
     << "); ";
  if (restless.empty()) {
    os << "every bed at rest at the start of shear";
  } else {
    os << "NOT at rest at the start of shear:";
    for (const auto& n : restless) os << " " << n;
  }
  os << "; minimal_dem " << format_value(r.minimal_dem.wall_seconds(), 4) << " s, LIGGGHTS "
     << format_value(r.liggghts.wall_seconds(), 4) << " s (" << r.workers << " at a time), total "
     << format_value(r.total_seconds, 4) << " s -> " << report_dir << "/report.md"
     << (kept_work_dir.empty() ? "" : "; work kept in " + kept_work_dir) << "\n";
  return os.str();
}

}  // namespace rodflow::bench
