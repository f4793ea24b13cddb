// The report of the cross-check (see crosscheck_report.h).
#include "rodflow/bench/crosscheck_report.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

namespace rodflow::bench {

using report::format_value;

namespace {

std::string cell(double v, double e) { return std::isfinite(v) ? report::format_with_error(v, e) : "–"; }

report::Series profile_series(const std::string& title, const analysis::Profiles& p, const ProfileQuantity& q,
                              double shift) {
  report::Series s;
  s.title = title;
  s.style = report::SeriesStyle::kErrorBars;
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    const double v = (p.*q.value)[k], e = (p.*q.error)[k];
    if (p.n[k] <= 0 || !std::isfinite(v)) continue;
    s.x.push_back(p.z[k] + shift);  // side by side: the two engines' points are offset a little in z
    s.y.push_back(v);
    s.y_err.push_back(std::isfinite(e) ? e : 0.0);
  }
  return s;
}

void scene_section(std::ostream& md, const scene::Scene& s) {
  md << "## Scene (one scene file for both engines: `scene.toml`)\n\n"
     << "CS cell, " << s.n_particles << " R = " << format_value(s.aspect_ratio, 3) << " clumps, Lx = "
     << format_value(s.lx, 4) << ", Ly = " << format_value(s.ly, 4) << ", kn = " << format_value(s.kn, 3)
     << ", kt/kn = " << format_value(s.kt_over_kn, 4) << ", e = " << format_value(s.restitution, 3)
     << ", mu_p = mu_w = " << format_value(s.mu_p, 3) << ", dt = " << format_value(s.dt, 3)
     << ", M_w = " << format_value(s.m_tilde, 3) << " M_g, V = " << format_value(s.v_tilde, 3)
     << ". Settling " << format_value(s.settle_time, 4) << " (no drive), then " << format_value(s.run_time, 4)
     << " driven, a frame every " << format_value(s.output_interval, 4) << ". Seed " << s.seed
     << " (the engines' insertions differ: different random generators; only steady averages are compared).\n\n"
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
     << "| engine | command | wall s | frames |\n|---|---|---|---|\n"
     << "| minimal_dem | `" << r.minimal_dem.command << "` | " << format_value(r.minimal_dem.wall_seconds, 4) << " | "
     << r.minimal_dem.frames << " |\n"
     << "| LIGGGHTS | `" << r.liggghts.command << "` | " << format_value(r.liggghts.wall_seconds, 4) << " | "
     << r.liggghts.frames << " |\n\n"
     << (r.sequential ? "The engines ran one after the other."
                      : "The engines ran side by side, one core each (the machine has others' jobs too: wall times are not benchmarks).")
     << (r.reused ? " Wall times from the earlier run in the work directory (engines.json, else the engines' own logs: "
                    "minimal_dem's summary line and the sum of LIGGGHTS's `Loop time` per run segment)."
                  : "")
     << " Import of " << r.dump_files << " dump files: " << r.import_summary << ". Analysis: "
     << format_value(r.minimal_dem.analysis_seconds, 3) << " s and " << format_value(r.liggghts.analysis_seconds, 3)
     << " s. Total " << format_value(r.total_seconds, 4) << " s.\n\n";
  for (const auto& n : r.liggghts_notes) md << "    " << n << "\n";
  if (!r.liggghts_notes.empty()) md << "\n";
  if (!r.import_warnings.empty()) {
    md << "Import warnings:\n\n";
    for (const auto& w : r.import_warnings) md << "- " << w << "\n";
    md << "\n";
  }
}

void analysis_section(std::ostream& md, const CrosscheckRun& r) {
  const analysis::AnalysisOptions& ao = r.analysis;
  md << "## Analysis (the same options for both)\n\n"
     << "Slices of " << format_value(ao.slice, 3) << " d from the bottom bumps' centres, bulk filter "
     << format_value(ao.bulk, 3) << " d from the sidewalls, shear start t = " << format_value(*ao.shear_start, 4)
     << ", averaging window " << format_value(*ao.window_start, 4) << " <= t <= " << format_value(r.window_end, 4) << " ("
     << r.minimal_dem.window_frames << " and " << r.liggghts.window_frames << " frames), strain thresholds "
     << format_value(ao.strain_kinematic, 3) << " (kinematic) and " << format_value(ao.strain_orientation, 3)
     << " (orientation), S definition " << analysis::to_string(ao.order)
     << ", dv_x/dz in-slice fit. Errors: block-averaged standard errors in "
        "time (analysis/block_average.h); they do not include the spread between insertions, so a disagreement of a "
        "few σ can still be a different realisation of the packing.\n\n"
     << "**Rule:** agree when |Δ| ≤ 2 σ_c, σ_c = sqrt(σ_minimal_dem² + σ_LIGGGHTS²); Δ = minimal_dem − LIGGGHTS.\n\n";
}

}  // namespace

report::Table comparison_table(const std::vector<ComparisonRow>& rows) {
  report::Table t;
  t.header = {"quantity", "z (d)", "minimal_dem", "LIGGGHTS", "Δ", "|Δ|/σ_c", "verdict"};
  for (const ComparisonRow& r : rows)
    t.rows.push_back({r.quantity, std::isfinite(r.z) ? format_value(r.z, 3) : "global", cell(r.a, r.a_err),
                      cell(r.b, r.b_err), r.comparable() ? report::format_with_error(r.difference(), r.sigma()) : "–",
                      r.comparable() ? format_value(r.score(), 2) : "–", r.verdict()});
  return t;
}

std::string comparison_csv(const std::vector<ComparisonRow>& rows) {
  std::ostringstream os;
  os.precision(10);
  os << "quantity,z,minimal_dem,minimal_dem_err,liggghts,liggghts_err,difference,sigma_combined,score,agree\n";
  for (const ComparisonRow& r : rows)
    os << '"' << r.quantity << "\"," << r.z << ',' << r.a << ',' << r.a_err << ',' << r.b << ',' << r.b_err << ','
       << r.difference() << ',' << r.sigma() << ',' << r.score() << ','
       << (r.comparable() ? (r.agree() ? 1 : 0) : -1) << "\n";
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

report::Figure profile_figure(const ProfileQuantity& q, const analysis::Profiles& minimal_dem,
                              const analysis::Profiles& liggghts, double window_start) {
  report::Figure f;
  f.name = "crosscheck_" + q.name;
  f.title = q.label + " by slice: minimal_dem and LIGGGHTS, window t >= " + format_value(window_start, 4);
  f.x_label = "z (d above the bottom bumps' centres)";
  f.y_label = q.label;
  f.series.push_back(profile_series("minimal_dem", minimal_dem, q, -0.05));
  f.series.push_back(profile_series("LIGGGHTS 3.8", liggghts, q, 0.05));
  return f;
}

std::string crosscheck_markdown(const CrosscheckRun& r) {
  const Tally t = tally(r.rows);
  std::ostringstream md;
  md << "# Cross-check: minimal_dem against LIGGGHTS 3.8 on the downscaled CS scene\n\n"
     << "Written by `" << r.command_line << "` (rodflow " << r.version << ", " << r.timestamp << ").\n\n";
  scene_section(md, r.scene);
  runs_section(md, r);
  analysis_section(md, r);
  md << "## Result: " << t.agree << " of " << t.comparable << " comparisons agree\n\n"
     << report::to_markdown(comparison_table(r.rows)) << "\n";
  for (const auto& name : r.figures) md << "![" << name << "](figures/" << name << ".png)\n";
  if (!r.figure_note.empty()) md << "\n" << r.figure_note << "\n";
  if (!r.notes.empty()) md << "\n## Notes\n\n" << r.notes << "\n";
  md << "\nFiles: `crosscheck.csv` (the table, numeric), `profiles_minimal_dem.csv`, `profiles_liggghts.csv`, "
        "`scene.toml`, `figures/`.\n";
  return md.str();
}

std::string crosscheck_json(const CrosscheckRun& r, const std::string& report_dir, const std::string& work_dir) {
  const Tally t = tally(r.rows);
  nlohmann::ordered_json j;
  j["report"] = report_dir;
  j["work"] = work_dir;
  j["minimal_dem_seconds"] = r.minimal_dem.wall_seconds;
  j["liggghts_seconds"] = r.liggghts.wall_seconds;
  j["total_seconds"] = r.total_seconds;
  j["agree"] = t.agree;
  j["comparable"] = t.comparable;
  j["rows"] = nlohmann::json::array();
  for (const ComparisonRow& row : r.rows)
    j["rows"].push_back({{"quantity", row.quantity},
                         {"z", std::isfinite(row.z) ? nlohmann::json(row.z) : nlohmann::json(nullptr)},
                         {"minimal_dem", row.a},
                         {"minimal_dem_err", row.a_err},
                         {"liggghts", row.b},
                         {"liggghts_err", row.b_err},
                         {"verdict", row.verdict()}});
  return j.dump(2) + "\n";
}

std::string crosscheck_summary(const CrosscheckRun& r, const std::string& report_dir, const std::string& kept_work_dir) {
  const Tally t = tally(r.rows);
  std::ostringstream os;
  os << report::to_markdown(comparison_table(r.rows)) << "\n"
     << "bench crosscheck: " << t.agree << " of " << t.comparable << " comparisons agree (|Δ| <= 2 σ_c); minimal_dem "
     << format_value(r.minimal_dem.wall_seconds, 4) << " s, LIGGGHTS " << format_value(r.liggghts.wall_seconds, 4)
     << " s (" << (r.sequential ? "sequential" : "side by side") << "), total " << format_value(r.total_seconds, 4)
     << " s -> " << report_dir << "/report.md" << (kept_work_dir.empty() ? "" : "; work kept in " + kept_work_dir)
     << "\n";
  return os.str();
}

}  // namespace rodflow::bench
