// rodflow bench accuracy [-o reports/accuracy/]: error against run time (issue 6, item 1), as
// tables (Markdown + CSV) and log-log figures of error against wall seconds:
//   dt         for dt = t_c/10 ... t_c/200: restitution and contact-time errors against the damped
//              linear oscillator (sphere-wall, sphere-sphere), the energy-ledger closure of a
//              small sheared CS cell without dissipation (e = 1, mu = 0), the decrease of the
//              implied dissipation in the same cell with the paper's contact law, its largest
//              overlap and the wall seconds per simulated time unit (rodflow/bench/dem_checks.h);
//   statistics S, theta_bar, k (and b when >= 2 cases) against the averaging window of one or
//              more CS trajectories (rodflow/bench/window_study.h): --trajectories, else the quick
//              campaign's runs/quick/*.h5, else one downscaled CS case run here;
//   stiffness  kn = 5e4 ... 5e7 at dt = t_c/50 on a downscaled CS cell: S, theta_bar, phi, k and
//              what each costs, the stiffest taken as the rigid-limit reference.
// Runs are done by this binary's own `rodflow simulate` (so the report measures what users run).
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "commands.h"
#include "rodflow/bench/dem_checks.h"
#include "rodflow/bench/stability.h"
#include "rodflow/bench/window_study.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/fit/collapse_fit.h"
#include "rodflow/report/directory_output.h"
#include "rodflow/report/figure.h"
#include "rodflow/report/table.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/version.h"

namespace rodflow::tools {
namespace {

namespace fs = std::filesystem;
using report::format_value;

std::string fe(double v, double e) {
  if (!std::isfinite(v)) return "nan";
  if (!(std::isfinite(e) && e > 0)) return format_value(v, 4);
  return report::format_with_error(v, e);
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// Runs `rodflow simulate` (this binary) on a scene; returns its JSON summary.
nlohmann::json simulate(const scene::Scene& s, const fs::path& dir, const std::string& name, int threads) {
  const fs::path scene_path = dir / (name + ".toml"), traj = dir / (name + ".h5");
  write_text_atomically(scene_path, scene::to_toml(s));
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::string cmd = "'" + self + "' simulate '" + scene_path.string() + "' -o '" + traj.string() + "' --json";
  if (threads > 0) cmd += " --threads " + std::to_string(threads);
  cmd += " 2>&1";
  std::fprintf(stderr, "bench accuracy: %s\n", cmd.c_str());
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw DataError("cannot run: " + cmd);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  if (status != 0) throw DataError("bench accuracy: `" + cmd + "` failed: " + out);
  const auto brace = out.find('{');
  if (brace == std::string::npos) throw DataError("bench accuracy: no JSON from `" + cmd + "`: " + out);
  nlohmann::json j = nlohmann::json::parse(out.substr(brace));
  j["trajectory"] = traj.string();
  return j;
}

struct Section {
  std::string markdown;
};

void add_table(report::DirectoryOutput& out, std::ostringstream& md, const report::Table& t, const std::string& csv) {
  t.validate();
  write_text_atomically(out.path() / csv, report::to_csv(t));
  md << report::to_markdown(t) << "\n(CSV: `" << csv << "`)\n\n";
}

void add_figure(report::DirectoryOutput& out, std::ostringstream& md, const report::Figure& f) {
  const report::RenderResult r = report::render(f, out.path() / "figures");
  if (r.rendered)
    md << "![" << f.title << "](figures/" << f.name << ".png)\n\n";
  else
    md << "Figure `figures/" << f.name << ".gp` (not rendered: " << r.message << ")\n\n";
}

struct Options {
  std::string output = "reports/accuracy";
  std::vector<std::string> trajectories;
  std::vector<std::string> studies = {"dt", "stats", "stiffness"};
  bool quick = false, keep_work = false;
  int threads = 0;
};

// --- dt study ---------------------------------------------------------------------------
void dt_study(const Options& o, report::DirectoryOutput& out, std::ostringstream& md) {
  const std::vector<double> fractions = {10, 20, 50, 100, 200};
  scene::Scene contact = scene::preset(scene::Kind::kCs);  // kn 5e6, e 0.7, predicted damping velocity
  // Sheared cell: 60 R = 2 clumps, Lx = 7.5, Ly = 6.2 (the small stability cell).
  const double run = o.quick ? 1.0 : 2.0;
  scene::Scene cell = bench::downscaled_cell(scene::Kind::kCs, 2.0, 7.5, 6.2, 2.7, run);
  cell.settle_time = 1.0;  // the ledger needs no settled bed: the top wall lands on falling grains
  report::Table t;
  t.caption = "Time step: errors against the damped linear oscillator and the energy ledger (kn = 5e6, e = 0.7)";
  t.header = {"dt", "dt value", "e sphere-wall err", "e sphere-sphere err", "t_c sphere-wall err", "t_c sphere-sphere err",
              "impact max overlap / d", "ledger closure (e=1, mu=0)", "R decrease (e=0.7, mu=0.3)",
              "cell max overlap / d", "wall s per time unit", "cell wall s"};
  report::Figure f;
  f.name = "dt_errors";
  f.title = "DEM time step: error against cost";
  f.x_label = "wall seconds per simulated time unit (sheared cell, " + std::to_string(cell.n_particles) + " clumps)";
  f.y_label = "|relative error|";
  f.log_x = f.log_y = true;
  std::vector<report::Series> s(5);
  const char* names[] = {"e sphere-wall", "e sphere-sphere", "t_c sphere-wall", "t_c sphere-sphere", "ledger closure (e=1, mu=0)"};
  for (int k = 0; k < 5; ++k) {
    s[k].title = names[k];
    s[k].style = report::SeriesStyle::kLinesPoints;
  }
  for (double fr : fractions) {
    const bench::ImpactResult w = bench::impact(bench::ImpactKind::kSphereWall, contact, fr);
    const bench::ImpactResult p = bench::impact(bench::ImpactKind::kSphereSphere, contact, fr);
    scene::Scene phys = scene::resolve(cell);
    // The default dt is t_c/50 at the smallest contact mass; t_c/10 is the limit itself.
    phys.dt = std::min(phys.dt * 50.0 / fr, scene::max_stable_dt(phys));
    scene::Scene cons = cell;
    cons.restitution = 1.0;
    cons.mu_p = cons.mu_w = 0.0;
    cons = scene::resolve(cons);
    cons.dt = std::min(cons.dt * 50.0 / fr, scene::max_stable_dt(cons));
    std::fprintf(stderr, "bench accuracy: dt = t_c/%g ...\n", fr);
    const bench::RunVerdict vp = bench::run_checked(phys), vc = bench::run_checked(cons);
    const double rate = vp.wall_seconds / std::max(1e-12, vp.simulated_time);
    auto note = [](const bench::RunVerdict& v, double x) {
      if (v.refused()) return std::string("refused");
      if (!v.error.empty()) return std::string("error: ") + v.error;
      return format_value(x, 3);
    };
    t.rows.push_back({"t_c/" + format_value(fr, 3), format_value(phys.dt, 3), format_value(w.e_error(), 3),
                      format_value(p.e_error(), 3), format_value(w.tc_error(), 3), format_value(p.tc_error(), 3),
                      format_value(std::max(w.max_overlap, p.max_overlap), 3), note(vc, vc.ledger), note(vp, vp.ledger),
                      note(vp, vp.max_overlap), vp.refused() ? "–" : format_value(rate, 3), format_value(vp.wall_seconds + vc.wall_seconds, 3)});
    const double errs[] = {w.e_error(), p.e_error(), w.tc_error(), p.tc_error(), vc.ledger};
    for (int k = 0; k < 5; ++k)
      if (std::isfinite(errs[k]) && errs[k] != 0) {
        s[k].x.push_back(rate);
        s[k].y.push_back(std::abs(errs[k]));
      }
  }
  f.series = s;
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
  add_table(out, md, t, "dt.csv");
  add_figure(out, md, f);
}

// --- statistics study ---------------------------------------------------------------------
void stats_study(const Options& o, const fs::path& work, report::DirectoryOutput& out, std::ostringstream& md) {
  std::vector<std::string> trajs = o.trajectories;
  std::string origin = "given with --trajectories";
  double wall_rate = std::nan("");
  if (trajs.empty()) {
    for (const fs::path& dir : {fs::path("runs/quick")}) {
      std::error_code ec;
      if (!fs::is_directory(dir, ec)) continue;
      for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".h5" && e.path().stem().extension() != ".analysis") trajs.push_back(e.path().string());
      if (!trajs.empty()) {
        origin = "the quick campaign (" + dir.string() + ")";
        break;
      }
    }
  }
  std::string own;
  if (trajs.empty()) {
    scene::Scene s = bench::downscaled_cell(scene::Kind::kCs, 2.0, 21.0, 10.0, 4.93, o.quick ? 10.0 : 40.0);
    s.n_particles = 500;  // the shipped LIGGGHTS downscaled cell (Lx = 21, Ly = 10, 500 R = 2 clumps)
    s.output_interval = 0.1;
    s = scene::resolve(s);
    const nlohmann::json j = simulate(s, work, "cs_R2", o.threads);
    trajs.push_back(j["trajectory"].get<std::string>());
    wall_rate = j["wall_seconds"].get<double>() / j["time"].get<double>();
    std::ostringstream os;
    os << "one downscaled CS case run here (R = 2, " << s.n_particles << " clumps, Lx = " << s.lx << ", Ly = " << s.ly
       << ", settle " << s.settle_time << " + shear " << s.run_time << ", frames every " << s.output_interval << ", dt = "
       << s.dt << "; " << format_value(j["wall_seconds"].get<double>(), 3) << " wall s)";
    origin = os.str();
  }
  const std::vector<double> fractions = {0.125, 0.25, 0.5, 1.0};
  analysis::AnalysisOptions base;
  base.strain_kinematic = 1.0;  // downscaled, short runs: the paper's 5 and 10 leave no slice
  base.strain_orientation = 2.0;
  std::vector<std::vector<bench::WindowRow>> cases;
  std::string skipped;
  for (const auto& p : trajs) {
    try {
      // The campaign's `rodflow simulate --json` summary beside the trajectory gives its cost.
      double rate = wall_rate;
      const fs::path summary = fs::path(p).replace_extension(".simulate.json");
      if (std::isnan(rate) && fs::exists(summary)) {
        std::ifstream in(summary);
        const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
        if (j.is_object() && j.contains("wall_seconds") && j.contains("time") && j["wall_seconds"].is_number() && j["time"].is_number())
          rate = j["wall_seconds"].get<double>() / j["time"].get<double>();
      }
      cases.push_back(bench::window_study(p, fractions, base, rate));
    } catch (const Error& e) {  // e.g. a campaign trajectory still being written
      if (!o.trajectories.empty()) throw;
      skipped += std::string(" Skipped ") + e.what() + ".";
    }
  }
  if (cases.empty()) {
    std::fprintf(stderr, "bench accuracy: no usable campaign trajectory:%s\n", skipped.c_str());
    scene::Scene s = bench::downscaled_cell(scene::Kind::kCs, 2.0, 21.0, 10.0, 4.93, o.quick ? 10.0 : 40.0);
    s.n_particles = 500;
    s.output_interval = 0.1;
    s = scene::resolve(s);
    const nlohmann::json j = simulate(s, work, "cs_R2", o.threads);
    wall_rate = j["wall_seconds"].get<double>() / j["time"].get<double>();
    cases.push_back(bench::window_study(j["trajectory"].get<std::string>(), fractions, base, wall_rate));
    std::ostringstream os;
    os << "one downscaled CS case run here (R = 2, " << s.n_particles << " clumps, Lx = " << s.lx << ", Ly = " << s.ly
       << ", settle " << s.settle_time << " + shear " << s.run_time << ", frames every " << s.output_interval << ", dt = "
       << s.dt << "; " << format_value(j["wall_seconds"].get<double>(), 3) << " wall s)." << skipped;
    origin = os.str();
  } else if (!skipped.empty()) {
    origin += "." + skipped;
  }
  // b per fraction when >= 2 cases.
  std::vector<fit::CollapseFitSummary> b(fractions.size());
  if (cases.size() >= 2) {
    fit::CollapseFitOptions fo;
    fo.bootstrap_samples = 200;
    for (std::size_t k = 0; k < fractions.size(); ++k) {
      std::vector<fit::CaseProfile> profiles;
      for (const auto& c : cases)
        for (const auto& r : c)
          if (r.fraction == fractions[k]) profiles.push_back(bench::case_profile(r.result, r.case_name));
      if (profiles.size() >= 2) b[k] = fit::CollapseFit(fo).compute(profiles);
    }
  }
  report::Table t;
  t.caption = "Statistics against the averaging window (steady start to start + fraction of the steady part)";
  t.header = {"case", "fraction", "window", "frames", "run time needed", "wall s", "S", "theta_bar (deg)", "k",
              "kinematic slices", "analysis s", "b (all cases)"};
  report::Figure f;
  f.name = "statistics_errors";
  f.title = "Statistical error against run cost";
  // The figure's axis is wall time when every case with one has it (imported dumps have none and
  // are left out of the figure then); the table gives each row's own.
  bool wall_known = false;
  for (const auto& c : cases)
    for (const auto& r : c) wall_known = wall_known || std::isfinite(r.wall_seconds);
  f.x_label = wall_known ? "wall seconds of the run" : "simulated time of the run (wall time not recorded in the trajectories)";
  f.y_label = "standard error";
  f.log_x = f.log_y = true;
  for (const auto& c : cases) {
    report::Series sS{c.empty() ? "" : c[0].case_name + " S_err", {}, {}, {}, report::SeriesStyle::kLinesPoints};
    report::Series sk = sS, st = sS;
    sk.title = c.empty() ? "" : c[0].case_name + " k_err";
    st.title = c.empty() ? "" : c[0].case_name + " theta_bar_err / 100 deg";
    for (const auto& r : c) {
      std::string bcell = "–";
      for (std::size_t k = 0; k < fractions.size(); ++k)
        if (fractions[k] == r.fraction && b[k].ok) bcell = b[k].BriefReport();
      const auto& g = r.global;
      t.rows.push_back({r.case_name, format_value(r.fraction, 3),
                        format_value(r.window_start, 4) + "–" + format_value(r.window_end, 4), std::to_string(r.frames),
                        format_value(r.run_time_needed, 4), std::isfinite(r.wall_seconds) ? format_value(r.wall_seconds, 3) : "n/a",
                        fe(g.S, g.S_err), fe(g.theta_bar, g.theta_bar_err), fe(g.k, g.k_err),
                        std::to_string(g.kinematic_slices), format_value(r.analysis_seconds, 3), bcell});
      const double x = wall_known ? r.wall_seconds : r.run_time_needed;  // NaN: not plotted
      auto push = [&](report::Series& s, double y) {
        if (std::isfinite(x) && std::isfinite(y) && y > 0) {
          s.x.push_back(x);
          s.y.push_back(y);
        }
      };
      push(sS, g.S_err);
      push(sk, g.k_err);
      push(st, g.theta_bar_err / 100.0);
    }
    f.series.insert(f.series.end(), {sS, st, sk});
  }
  md << "## 2. Statistics against run length\n\n"
     << "Trajectories: " << origin << ". Each row analyses the window from the steady start (the analysis's automatic "
        "window start: global strain 10 or the driven run's midpoint) to start + fraction x (steady part), i.e. what a "
        "run stopped at the window's end gives; 'run time needed' counts from the first frame (settling included). "
        "Errors are block averages over time (analysis/block_average.h). Strain thresholds lowered to 1 (kinematic) "
        "and 2 (orientation) for these short downscaled runs."
     << (cases.size() < 2 ? " b needs >= 2 cases: pass several --trajectories (e.g. the quick campaign's)." : "") << "\n\n";
  add_table(out, md, t, "statistics.csv");
  add_figure(out, md, f);
}

// --- stiffness study ----------------------------------------------------------------------
void stiffness_study(const Options& o, const fs::path& work, report::DirectoryOutput& out, std::ostringstream& md) {
  const std::vector<double> kns = {5e4, 5e5, 5e6, 5e7};
  struct Row {
    double kn, dt, wall, time, overlap, S, S_err, th, th_err, phi, phi_err, k, k_err;
    std::size_t steps;
  };
  std::vector<Row> rows;
  scene::Scene cell = bench::downscaled_cell(scene::Kind::kCs, 2.0, o.quick ? 7.5 : 10.5, 10.0, 5.0, o.quick ? 4.0 : 20.0);
  cell.output_interval = 0.1;
  for (double kn : kns) {
    scene::Scene s = cell;
    s.kn = kn;
    s = scene::resolve(s);  // dt = t_c/50 at this kn
    const nlohmann::json j = simulate(s, work, "stiff_" + format_value(kn, 2), o.threads);
    const schema::TrajectoryReader reader(j["trajectory"].get<std::string>());
    analysis::AnalysisOptions ao;
    ao.strain_kinematic = 1.0;
    ao.strain_orientation = 2.0;
    const analysis::CaseResult r = analysis::analyze_trajectory(reader, ao);
    double overlap = 0;
    const auto& names = reader.header().observables;
    const auto it = std::find(names.begin(), names.end(), "max_overlap");
    if (it != names.end())
      reader.for_each(0, reader.frames(), [&](const schema::Frame& fr) { overlap = std::max(overlap, fr.observables[it - names.begin()]); });
    Row row{kn, s.dt, j["wall_seconds"].get<double>(), j["time"].get<double>(), overlap, r.global.S, r.global.S_err,
            r.global.theta_bar, r.global.theta_bar_err, 0, 0, r.global.k, r.global.k_err, j["steps"].get<std::size_t>()};
    row.phi = bench::bulk_solid_fraction(r, &row.phi_err);
    rows.push_back(row);
  }
  const Row& ref = rows.back();
  report::Table t;
  t.caption = "Stiffness at dt = t_c/50: the rigid limit and its cost (reference: kn = " + format_value(ref.kn, 2) + ")";
  t.header = {"kn", "dt", "steps", "wall s", "S", "theta_bar (deg)", "phi (kinematic slices)", "k", "max overlap / d (frames)",
              "|S - S_ref|", "|phi - phi_ref|", "|k - k_ref|"};
  report::Figure fv, fc;
  fv.name = "stiffness_values";
  fv.title = "S, phi and k against kn (dt = t_c/50)";
  fv.x_label = "kn (m g / d)";
  fv.y_label = "value";
  fv.log_x = true;
  report::Series sS{"S", {}, {}, {}, report::SeriesStyle::kErrorBars}, sp = sS, sk = sS;
  sp.title = "phi";
  sk.title = "k";
  fc.name = "stiffness_cost";
  fc.title = "Departure from the stiffest run against cost";
  fc.x_label = "wall seconds";
  fc.y_label = "|value - value(kn = " + format_value(ref.kn, 2) + ")|";
  fc.log_x = fc.log_y = true;
  report::Series cS{"S", {}, {}, {}, report::SeriesStyle::kLinesPoints}, cp = cS, ck = cS;
  cp.title = "phi";
  ck.title = "k";
  for (const Row& r : rows) {
    t.rows.push_back({format_value(r.kn, 2), format_value(r.dt, 3), std::to_string(r.steps), format_value(r.wall, 3),
                      fe(r.S, r.S_err), fe(r.th, r.th_err), fe(r.phi, r.phi_err), fe(r.k, r.k_err), format_value(r.overlap, 3),
                      format_value(std::abs(r.S - ref.S), 2), format_value(std::abs(r.phi - ref.phi), 2),
                      format_value(std::abs(r.k - ref.k), 2)});
    auto val = [&](report::Series& s, double y, double e) {
      s.x.push_back(r.kn);
      s.y.push_back(y);
      s.y_err.push_back(std::isfinite(e) ? e : 0.0);
    };
    val(sS, r.S, r.S_err);
    val(sp, r.phi, r.phi_err);
    val(sk, r.k, r.k_err);
    if (&r != &ref) {
      auto dev = [&](report::Series& s, double d) {
        if (std::isfinite(d) && d > 0) {
          s.x.push_back(r.wall);
          s.y.push_back(d);
        }
      };
      dev(cS, std::abs(r.S - ref.S));
      dev(cp, std::abs(r.phi - ref.phi));
      dev(ck, std::abs(r.k - ref.k));
    }
  }
  fv.series = {sS, sp, sk};
  fc.series = {cS, cp, ck};
  md << "## 3. Stiffness (the rigid limit)\n\n"
     << "CS, R = 2, " << cell.n_particles << " clumps, Lx = " << cell.lx << ", Ly = " << cell.ly << ", settle " << cell.settle_time
     << " + shear " << cell.run_time << ", frames every " << cell.output_interval
     << "; dt = t_c/50 at each kn; analysed with the automatic window, strain thresholds 1 and 2. phi is the mean "
        "solid fraction over the kinematic slices. Each row is one run (one seed): differences smaller than the "
        "error bars are noise, not stiffness.\n\n";
  add_table(out, md, t, "stiffness.csv");
  add_figure(out, md, fv);
  add_figure(out, md, fc);
}

}  // namespace

void register_bench_accuracy(CLI::App& bench) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand("accuracy", "Error against run time: DEM time step, statistics, stiffness (report)");
  cmd->add_option("-o,--output", opt->output, "report directory (replaced as a whole)")->capture_default_str();
  cmd->add_option("--trajectories", opt->trajectories, "CS trajectories for the statistics study (default: runs/quick/*.h5)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--studies", opt->studies, "any of dt, stats, stiffness")->delimiter(',')->capture_default_str();
  cmd->add_flag("--quick", opt->quick, "shorter runs (about a third of the time)");
  cmd->add_flag("--keep-work", opt->keep_work, "keep the work directory (scenes, trajectories)");
  cmd->add_option("--threads", opt->threads, "OpenMP threads of the runs (0 = all cores)");
  cmd->callback([opt] {
    for (const auto& s : opt->studies)
      if (s != "dt" && s != "stats" && s != "stiffness") throw UsageError("--studies: unknown study '" + s + "'");
    if (opt->threads > 0) omp_set_num_threads(opt->threads);
    const Stopwatch clock;
    const std::string load0 = load_average(), started = utc_timestamp();
    std::random_device rd;
    const fs::path work = fs::temp_directory_path() / ("rodflow-accuracy-" + std::to_string(getpid()) + "-" + std::to_string(rd()));
    fs::create_directories(work);
    struct Cleanup {
      fs::path p;
      bool keep;
      ~Cleanup() {
        std::error_code ec;
        if (!keep) fs::remove_all(p, ec);
      }
    } cleanup{work, opt->keep_work};
    report::DirectoryOutput out(opt->output);
    fs::create_directories(out.path() / "figures");
    std::ostringstream md;
    auto wants = [&](const char* s) { return std::find(opt->studies.begin(), opt->studies.end(), s) != opt->studies.end(); };
    std::ostringstream body;
    std::vector<std::pair<std::string, double>> costs;
    auto timed = [&](const char* name, auto&& f) {
      const Stopwatch c;
      f();
      costs.emplace_back(name, c.seconds());
    };
    if (wants("dt")) timed("dt", [&] { dt_study(*opt, out, body); });
    if (wants("stats")) timed("stats", [&] { stats_study(*opt, work, out, body); });
    if (wants("stiffness")) timed("stiffness", [&] { stiffness_study(*opt, work, out, body); });
    md << "# Accuracy against run time (rodflow bench accuracy)\n\n"
       << "Generated by `" << command_line() << "`" << (opt->quick ? " (--quick)" : "") << ". rodflow " << kVersion
       << "; started " << started << ", finished " << utc_timestamp() << "; " << omp_get_max_threads()
       << " OpenMP threads (runs: " << (opt->threads > 0 ? std::to_string(opt->threads) : std::string("all cores"))
       << ") on " << sysconf(_SC_NPROCESSORS_ONLN) << " cores; load average " << load0 << " at start, " << load_average()
       << " at the end (wall times include other users' load). Study wall seconds:";
    for (const auto& [n, s] : costs) md << " " << n << " " << format_value(s, 3);
    md << "; total " << format_value(clock.seconds(), 3) << ".\n\n" << body.str();
    write_text_atomically(out.path() / "report.md", md.str());
    out.commit();
    std::printf("%s/report.md: %zu studies in %.1f s\n", opt->output.c_str(), costs.size(), clock.seconds());
  });
}

}  // namespace rodflow::tools
