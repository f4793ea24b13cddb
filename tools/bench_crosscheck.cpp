// rodflow bench crosscheck: minimal_dem against LIGGGHTS 3.8 on the downscaled CS scene of the
// shipped LIGGGHTS runs (../shared/datasets/liggghts/README.md: 500 R = 2 clumps, Lx = 21, Ly = 10,
// kn = 5e6, dt = 2e-5, mu_p = mu_w = 0.3, e = 0.7, V = 1, M_w = 1.2 M_g; paper Sec. II).
//
// One scene file drives both engines: `rodflow simulate` (minimal_dem) and the deck of
// io/liggghts_deck.h (`liggghts -in in.cs`, or mpirun with --ranks > 1), run side by side (one core
// each) or one after the other, in a work directory. The LIGGGHTS dumps come back through the
// importer, and both trajectories go through the same CaseAnalysis with the same options
// (DESIGN.md §5): slice profiles v(z), omega_paper(z), S(z), theta_bar(z) and the global S,
// theta_bar, k, plus the mean top-wall height. Insertions differ (different RNGs), so the check
// compares steady time averages; the error bars are block-averaged standard errors in time.
// Verdict per quantity: agree when |difference| <= 2 sigma_c, sigma_c = sqrt(err_1^2 + err_2^2).
//
// Matching the engines: both use the translational effective mass; gamman per LIGGGHTS type pair
// is set so that every contact has minimal_dem's damping coefficient (the top wall's includes the
// rigid wall's whole mass, see liggghts_deck.cpp); minimal_dem evaluates the dashpot on the
// half-step velocity as LIGGGHTS does (`damping_velocity = "half_step"`, option).
// Writes reports/crosscheck/ (report.md, crosscheck.csv, profiles CSV, figures) as a whole.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

#include "commands.h"
#include "rodflow/analysis/block_average.h"
#include "rodflow/analysis/case_analysis.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/io/liggghts_deck.h"
#include "rodflow/io/liggghts_import.h"
#include "rodflow/report/directory_output.h"
#include "rodflow/report/figure.h"
#include "rodflow/report/table.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/scene/scene.h"
#include "rodflow/version.h"

namespace rodflow::tools {
namespace {

namespace fs = std::filesystem;

struct Options {
  double settle = 7.0;
  double run_time = 30.0;
  double output_interval = 0.25;
  double window_after = 10.0;  // driven time before the averaging window opens
  double strain_kinematic = 0.0, strain_orientation = 0.0;
  std::string damping_velocity = "half_step";
  std::string order = "planar";
  std::int64_t seed = 1;
  int ranks = 1;
  int threads = 0;  // minimal_dem threads (0: 1 when side by side, else all cores)
  bool sequential = false;
  std::string work;
  bool keep = false;
  bool reuse = false;
  std::string notes;  // Markdown file appended to the report (the investigation of the differences)
  std::string liggghts = "liggghts";
  std::string output = "reports/crosscheck";
  bool json = false;
};

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

struct EngineRun {
  std::string name, command, log;
  int status = -1;
  double seconds = 0.0;
};

void run_engine(EngineRun& e) {
  const Stopwatch clock;
  const int rc = std::system(e.command.c_str());
  e.seconds = clock.seconds();
  e.status = rc == -1 ? -1 : (WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc));
}

std::string last_lines(const fs::path& file, std::size_t n) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  for (std::size_t i = lines.size() > n ? lines.size() - n : 0; i < lines.size(); ++i) out += " | " + lines[i];
  return out;
}

// Lines of the LIGGGHTS screen output worth quoting: the banner and the deck's own prints.
std::vector<std::string> liggghts_notes(const fs::path& screen) {
  std::ifstream in(screen);
  std::vector<std::string> notes;
  for (std::string l; std::getline(in, l);)
    if (l.rfind("LIGGGHTS (Version", 0) == 0 || l.rfind("rodflow:", 0) == 0) notes.push_back(l);
  return notes;
}

// Wall seconds an engine printed in its log (group 1 of re): the last match, or with sum the sum
// of every match (LIGGGHTS's "Loop time of" per run segment). NaN when absent.
double logged_seconds(const fs::path& log, const std::regex& re, bool sum) {
  std::ifstream in(log);
  double seconds = NAN;
  std::smatch m;
  for (std::string l; std::getline(in, l);)
    if (std::regex_search(l, m, re)) seconds = (sum && std::isfinite(seconds) ? seconds : 0.0) + std::stod(m[1]);
  return seconds;
}

struct Analyzed {
  analysis::CaseResult result;
  double top_height = NAN, top_height_err = NAN;
  std::size_t frames = 0;
  double seconds = 0.0;
};

// Last frame time of a trajectory.
double last_time(const fs::path& trajectory) {
  schema::TrajectoryReader reader(trajectory);
  if (reader.frames() == 0) throw DataError(trajectory.string() + ": no frames");
  return reader.times().back();
}

// The analysis of the frames with t <= t_end (both engines are averaged over the same window).
Analyzed analyze(const fs::path& trajectory, const analysis::AnalysisOptions& options, double t_end) {
  const Stopwatch clock;
  schema::TrajectoryReader reader(trajectory);
  const auto& all = reader.times();
  const std::size_t frames = static_cast<std::size_t>(std::upper_bound(all.begin(), all.end(), t_end + 1e-9) - all.begin());
  const double window_start = options.window_start.value_or(std::numeric_limits<double>::quiet_NaN());
  if (frames == 0 || !(all[frames - 1] > window_start))
    throw DataError(trajectory.string() + ": no frame in the averaging window (t > " + std::to_string(window_start) + ")");
  const std::vector<double> times(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(frames));
  analysis::CaseAnalysis a(reader.header(), times, options);
  const int top = a.setup().top_wall, bottom = a.setup().bottom_wall;
  const double window = a.setup().window_start;
  std::vector<double> height;
  reader.for_each(0, frames, [&](const schema::Frame& f) {
    a.accumulate(f);
    if (top >= 0 && f.time >= window)
      height.push_back(f.walls[static_cast<std::size_t>(top)].position[2] -
                       (bottom >= 0 ? f.walls[static_cast<std::size_t>(bottom)].position[2] : 0.0));
  });
  Analyzed out;
  out.result = a.reduce();
  out.frames = frames;
  if (!height.empty()) {
    const analysis::BlockResult b = analysis::block_average(height, options.min_blocks);
    out.top_height = b.value;
    out.top_height_err = b.error;
  }
  out.seconds = clock.seconds();
  return out;
}

struct Row {
  std::string quantity;
  double z = NAN;  // NaN: global
  double a = NAN, a_err = NAN, b = NAN, b_err = NAN;
  double diff() const { return a - b; }
  double sigma() const { return std::sqrt(a_err * a_err + b_err * b_err); }
  double score() const { return std::abs(diff()) / sigma(); }
  bool comparable() const { return std::isfinite(a) && std::isfinite(b) && std::isfinite(sigma()) && sigma() > 0; }
  bool agree() const { return comparable() && std::abs(diff()) <= 2.0 * sigma(); }
  std::string verdict() const { return comparable() ? (agree() ? "agree" : "DISAGREE") : "n/a"; }
};

struct Quantity {
  std::string name, label;
  std::vector<double> analysis::Profiles::*value;
  std::vector<double> analysis::Profiles::*error;
};

const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q = {
      {"v", "v_x (sqrt(g d))", &analysis::Profiles::v, &analysis::Profiles::v_err},
      {"omega", "omega_paper (sqrt(g/d))", &analysis::Profiles::omega_paper, &analysis::Profiles::omega_err},
      {"gdot", "gdot (sqrt(g/d))", &analysis::Profiles::gdot, &analysis::Profiles::gdot_err},
      {"S", "S", &analysis::Profiles::S, &analysis::Profiles::S_err},
      {"theta_bar", "theta_bar (deg)", &analysis::Profiles::theta_bar, &analysis::Profiles::theta_bar_err},
  };
  return q;
}

// Slices present in both analyses (same thickness, same reference: slice k is the same layer).
std::vector<Row> compare(const analysis::CaseResult& a, const analysis::CaseResult& b, std::size_t* slices) {
  std::vector<Row> rows;
  const std::size_t n = std::min(a.profiles.z.size(), b.profiles.z.size());
  *slices = n;
  for (const Quantity& q : quantities())
    for (std::size_t k = 0; k < n; ++k) {
      if (a.profiles.n[k] <= 0 || b.profiles.n[k] <= 0) continue;
      Row r{q.name, a.profiles.z[k], (a.profiles.*q.value)[k], (a.profiles.*q.error)[k], (b.profiles.*q.value)[k],
            (b.profiles.*q.error)[k]};
      if (std::isfinite(r.a) || std::isfinite(r.b)) rows.push_back(r);
    }
  const auto& ga = a.global;
  const auto& gb = b.global;
  rows.push_back({"S (global)", NAN, ga.S, ga.S_err, gb.S, gb.S_err});
  rows.push_back({"theta_bar (global)", NAN, ga.theta_bar, ga.theta_bar_err, gb.theta_bar, gb.theta_bar_err});
  rows.push_back({"k (global)", NAN, ga.k, ga.k_err, gb.k, gb.k_err});
  return rows;
}

std::string cell(double v, double e) { return std::isfinite(v) ? report::format_with_error(v, e) : "–"; }

report::Table table_of(const std::vector<Row>& rows) {
  report::Table t;
  t.header = {"quantity", "z (d)", "minimal_dem", "LIGGGHTS", "Δ", "|Δ|/σ_c", "verdict"};
  for (const Row& r : rows)
    t.rows.push_back({r.quantity, std::isfinite(r.z) ? report::format_value(r.z, 3) : "global", cell(r.a, r.a_err),
                      cell(r.b, r.b_err), r.comparable() ? report::format_with_error(r.diff(), r.sigma()) : "–",
                      r.comparable() ? report::format_value(r.score(), 2) : "–", r.verdict()});
  return t;
}

std::string csv_of(const std::vector<Row>& rows) {
  std::ostringstream os;
  os.precision(10);
  os << "quantity,z,minimal_dem,minimal_dem_err,liggghts,liggghts_err,difference,sigma_combined,score,agree\n";
  for (const Row& r : rows)
    os << '"' << r.quantity << "\"," << r.z << ',' << r.a << ',' << r.a_err << ',' << r.b << ',' << r.b_err << ','
       << r.diff() << ',' << r.sigma() << ',' << r.score() << ',' << (r.comparable() ? (r.agree() ? 1 : 0) : -1) << "\n";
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

report::Series series(const std::string& title, const analysis::Profiles& p, const Quantity& q, double shift) {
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

fs::path make_work_dir(const Options& o, bool* temporary) {
  *temporary = o.work.empty();
  if (!o.work.empty()) {
    fs::create_directories(o.work);
    return fs::absolute(o.work);
  }
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path p = fs::temp_directory_path() / ("rodflow-crosscheck-" + std::to_string(rd() % 1000000000u));
    if (fs::create_directory(p)) return p;
  }
  throw DataError("bench crosscheck: cannot create a work directory in " + fs::temp_directory_path().string());
}

class WorkDir {  // removes a temporary work directory unless it is to be kept
 public:
  WorkDir(fs::path p, bool remove) : path_(std::move(p)), remove_(remove) {}
  ~WorkDir() {
    std::error_code ec;
    if (remove_) fs::remove_all(path_, ec);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool remove_;
};

void run(const Options& o) {
  const Stopwatch total_clock;
  if (!(o.settle > 0) || !(o.run_time > 0) || !(o.output_interval > 0) || o.output_interval > o.run_time)
    throw UsageError("bench crosscheck: --settle, --run-time and --output-interval must be > 0 (interval <= run time)");
  if (!(o.window_after >= 0) || o.window_after >= o.run_time)
    throw UsageError("bench crosscheck: --window-after must be in [0, run time)");
  if (o.ranks < 1) throw UsageError("bench crosscheck: --ranks must be >= 1");
  if (!on_path(o.liggghts))
    throw DataError("bench crosscheck: '" + o.liggghts + "' not found on PATH (install the Debian package liggghts, or pass --liggghts)");
  if (o.ranks > 1 && !on_path("mpirun"))
    throw DataError("bench crosscheck: mpirun not found on PATH (install openmpi-bin, or use --ranks 1)");

  // The scene (bench_dem.cpp's downscaled CS cell).
  scene::Scene s = scene::preset(scene::Kind::kCs);
  s.lx = 21.0;
  s.n_particles = 500;
  s.kn = 5e6;
  s.mu_p = s.mu_w = 0.3;
  s.dt = 2e-5;
  s.settle_time = o.settle;
  s.run_time = o.run_time;
  s.output_interval = o.output_interval;
  s.seed = o.seed;
  s.damping_velocity = scene::damping_velocity_from_string(o.damping_velocity);
  s = scene::resolve(s);
  scene::validate(s, "bench crosscheck scene");

  bool temporary = false;
  const fs::path work_path = make_work_dir(o, &temporary);
  if (o.reuse && o.work.empty()) throw UsageError("bench crosscheck: --reuse needs --work");
  const WorkDir work(work_path, temporary && !o.keep);
  const fs::path scene_file = work.path() / "scene.toml", lig_dir = work.path() / "liggghts";
  write_text_atomically(scene_file, scene::to_toml(s));
  io::DeckOptions deck_options;
  deck_options.name = "cs";
  deck_options.ranks = o.ranks;
  const io::Deck deck = io::make_liggghts_deck(s, deck_options);

  char self[4096];
  const ssize_t len = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) throw DataError("bench crosscheck: cannot find the rodflow executable (/proc/self/exe)");
  self[len] = 0;
  const int md_threads = o.threads > 0 ? o.threads : (o.sequential ? 0 : 1);
  const fs::path md_traj = work.path() / "minimal_dem.h5", lig_traj = work.path() / "liggghts.h5";
  fs::remove(lig_traj);
  EngineRun md{"minimal_dem", "", (work.path() / "minimal_dem.log").string()};
  md.command = quote(self) + " simulate " + quote(scene_file.string()) + " -o " + quote(md_traj.string()) +
               " --threads " + std::to_string(md_threads) + " > " + quote(md.log) + " 2>&1";
  EngineRun lg{"LIGGGHTS", "", (lig_dir / "screen.txt").string()};
  const std::string lig_cmd = (o.ranks > 1 ? "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(o.ranks) + " " : "") +
                              quote(o.liggghts) + " -in " + deck.main_input + " -log log.cs";
  lg.command = "cd " + quote(lig_dir.string()) + " && " + lig_cmd + " > screen.txt 2>&1";
  const fs::path engines_file = work.path() / "engines.json";
  const bool reused = o.reuse;
  if (reused) {
    // Analyse the trajectories and dumps of an earlier run in this work directory again.
    if (!fs::exists(md_traj) || !fs::exists(lig_dir / "log.cs"))
      throw DataError("bench crosscheck --reuse: no earlier run in " + work.path().string());
    if (std::ifstream in(engines_file); in) {
      nlohmann::json j;
      try {
        in >> j;
        md.seconds = j.at("minimal_dem_seconds").get<double>();
        lg.seconds = j.at("liggghts_seconds").get<double>();
      } catch (const std::exception& e) {
        throw DataError("bench crosscheck --reuse: " + engines_file.string() + ": " + e.what());
      }
    } else {
      md.seconds = logged_seconds(md.log, std::regex(R"(; ([0-9.eE+-]+) s \()"), false);
      lg.seconds = logged_seconds(lig_dir / "log.cs", std::regex(R"(Loop time of ([0-9.eE+-]+))"), true);
    }
    md.status = lg.status = 0;
  } else {
    fs::remove_all(lig_dir);  // stale dumps of an earlier run would be imported
    io::write_deck(deck, lig_dir);
    fs::remove(md_traj);
    fs::remove(engines_file);
    std::fprintf(stderr, "bench crosscheck: work directory %s; %s\n", work.path().c_str(),
                 o.sequential ? "engines one after the other" : "engines side by side (one core each)");
    if (o.sequential) {
      run_engine(md);
      run_engine(lg);
    } else {
      std::thread t([&] { run_engine(lg); });
      run_engine(md);
      t.join();
    }
    for (const EngineRun* e : {&md, &lg})
      if (e->status != 0)
        throw DataError("bench crosscheck: " + e->name + " failed (exit " + std::to_string(e->status) + "), log " + e->log +
                        ":" + last_lines(e->log, 3));
    nlohmann::ordered_json j{{"minimal_dem_seconds", md.seconds}, {"liggghts_seconds", lg.seconds},
                             {"side_by_side", !o.sequential}, {"minimal_dem_threads", md_threads}, {"ranks", o.ranks}};
    write_text_atomically(engines_file, j.dump(2) + "\n");
  }

  // Import the LIGGGHTS dumps.
  io::ImportOptions imp;
  for (const auto& entry : fs::directory_iterator(lig_dir)) {
    const std::string n = entry.path().filename().string();
    if (n.rfind("dump.cs.", 0) == 0 && n.size() > 4 && n.substr(n.size() - 4) == ".txt") imp.inputs.push_back(entry.path());
  }
  if (imp.inputs.empty()) throw DataError("bench crosscheck: LIGGGHTS wrote no dump " + (lig_dir / deck.dump_pattern).string());
  imp.output = lig_traj;
  imp.dt = s.dt;
  imp.scene = scene_file;
  imp.command_line = command_line();
  std::vector<std::string> import_warnings;
  imp.warn = [&](const std::string& m) { import_warnings.push_back(m); };
  const io::ImportSummary isum = io::import_liggghts(imp);

  analysis::AnalysisOptions ao;
  ao.shear_start = s.settle_time;
  ao.window_start = s.settle_time + o.window_after;
  ao.strain_kinematic = o.strain_kinematic;
  ao.strain_orientation = o.strain_orientation;
  if (!analysis::from_string(o.order, &ao.order))
    throw UsageError("unknown order parameter '" + o.order + "' (expected planar, director3d or qtensor)");
  std::string why;
  if (!ao.IsValid(&why)) throw UsageError("bench crosscheck: " + why);
  // A shorter run (a LIGGGHTS run stopped early, --reuse) is compared over the common window.
  const double t_end = std::min(last_time(md_traj), last_time(lig_traj));
  const Analyzed A = analyze(md_traj, ao, t_end), B = analyze(lig_traj, ao, t_end);
  std::size_t slices = 0;
  std::vector<Row> rows = compare(A.result, B.result, &slices);
  rows.push_back({"top-wall height (global)", NAN, A.top_height, A.top_height_err, B.top_height, B.top_height_err});
  std::size_t agree = 0, comparable = 0;
  for (const Row& r : rows) {
    comparable += r.comparable();
    agree += r.agree();
  }
  const std::vector<std::string> lnotes = liggghts_notes(lg.log);
  const std::string timing_note = reused ?  " Wall times from the earlier run in the work directory (engines.json, else the engines' own logs: minimal_dem's "
                   "summary line and the sum of LIGGGHTS's `Loop time` per run segment)." : "";

  // Report directory.
  report::DirectoryOutput out(o.output);
  const fs::path dir = out.path();
  write_text_atomically(dir / "crosscheck.csv", csv_of(rows));
  write_text_atomically(dir / "profiles_minimal_dem.csv", profiles_csv(A.result.profiles));
  write_text_atomically(dir / "profiles_liggghts.csv", profiles_csv(B.result.profiles));
  write_text_atomically(dir / "scene.toml", scene::to_toml(s));
  std::vector<std::string> figures;
  std::string figure_note;
  for (const Quantity& q : quantities()) {
    report::Figure f;
    f.name = "crosscheck_" + q.name;
    f.title = q.label + " by slice: minimal_dem and LIGGGHTS, window t >= " + report::format_value(*ao.window_start, 4);
    f.x_label = "z (d above the bottom bumps' centres)";
    f.y_label = q.label;
    f.series.push_back(series("minimal_dem", A.result.profiles, q, -0.05));
    f.series.push_back(series("LIGGGHTS 3.8", B.result.profiles, q, 0.05));
    const report::RenderResult rr = report::render(f, dir / "figures");
    if (!rr.rendered) figure_note = rr.message;
    figures.push_back(f.name);
  }
  const report::Table table = table_of(rows);
  const double total_seconds = total_clock.seconds();

  std::ostringstream md_text;
  md_text << "# Cross-check: minimal_dem against LIGGGHTS 3.8 on the downscaled CS scene\n\n"
          << "Written by `" << command_line() << "` (rodflow " << kVersion << ", " << utc_timestamp() << ").\n\n"
          << "## Scene (one scene file for both engines: `scene.toml`)\n\n"
          << "CS cell, " << s.n_particles << " R = " << report::format_value(s.aspect_ratio, 3) << " clumps, Lx = "
          << report::format_value(s.lx, 4) << ", Ly = " << report::format_value(s.ly, 4) << ", kn = " << report::format_value(s.kn, 3)
          << ", kt/kn = " << report::format_value(s.kt_over_kn, 4) << ", e = " << report::format_value(s.restitution, 3)
          << ", mu_p = mu_w = " << report::format_value(s.mu_p, 3) << ", dt = " << report::format_value(s.dt, 3)
          << ", M_w = " << report::format_value(s.m_tilde, 3) << " M_g, V = " << report::format_value(s.v_tilde, 3)
          << ". Settling " << report::format_value(s.settle_time, 4) << " (no drive), then " << report::format_value(s.run_time, 4)
          << " driven, a frame every " << report::format_value(s.output_interval, 4) << ". Seed " << s.seed
          << " (the engines' insertions differ: different random generators; only steady averages are compared).\n\n"
          << "Contact law matched on both sides: translational effective mass; per LIGGGHTS type pair gamman gives "
             "minimal_dem's damping coefficient, including the grain–top-wall pair at the rigid wall's reduced mass "
             "M M_w/(M + M_w) (LIGGGHTS multiplies gamman by the single bump's meff, so the deck scales it); minimal_dem's "
             "dashpot velocity `damping_velocity = \""
          << scene::to_string(s.damping_velocity) << "\"`"
          << (s.damping_velocity == scene::DampingVelocity::kHalfStep ? " (LIGGGHTS's)" : " (LIGGGHTS uses half_step)")
          << ". LIGGGHTS estimates the clump mass and inertia by Monte Carlo; rodflow uses the exact union.\n\n"
          << "## Runs\n\n"
          << "| engine | command | wall s | frames |\n|---|---|---|---|\n"
          << "| minimal_dem | `rodflow simulate scene.toml --threads " << md_threads << "` | " << report::format_value(md.seconds, 4)
          << " | " << A.frames << " |\n"
          << "| LIGGGHTS | `" << lig_cmd << "` | " << report::format_value(lg.seconds, 4) << " | " << B.frames << " |\n\n"
          << (o.sequential ? "The engines ran one after the other." : "The engines ran side by side, one core each (the machine has others' jobs too: wall times are not benchmarks).")
          << timing_note
          << " Import of " << imp.inputs.size() << " dump files: " << isum.one_line() << ". Analysis: "
          << report::format_value(A.seconds, 3) << " s and " << report::format_value(B.seconds, 3) << " s. Total "
          << report::format_value(total_seconds, 4) << " s.\n\n";
  for (const auto& n : lnotes) md_text << "    " << n << "\n";
  if (!lnotes.empty()) md_text << "\n";
  if (!import_warnings.empty()) {
    md_text << "Import warnings:\n\n";
    for (const auto& w : import_warnings) md_text << "- " << w << "\n";
    md_text << "\n";
  }
  md_text << "## Analysis (the same options for both)\n\n"
          << "Slices of " << report::format_value(ao.slice, 3) << " d from the bottom bumps' centres, bulk filter "
          << report::format_value(ao.bulk, 3) << " d from the sidewalls, shear start t = " << report::format_value(*ao.shear_start, 4)
          << ", averaging window " << report::format_value(*ao.window_start, 4) << " <= t <= " << report::format_value(t_end, 4) << " ("
          << A.result.global.window_frames << " and " << B.result.global.window_frames << " frames), strain thresholds "
          << report::format_value(ao.strain_kinematic, 3) << " (kinematic) and " << report::format_value(ao.strain_orientation, 3)
          << " (orientation), S definition " << o.order << ", dv_x/dz in-slice fit. Errors: block-averaged standard errors in "
             "time (analysis/block_average.h); they do not include the spread between insertions, so a disagreement of a "
             "few σ can still be a different realisation of the packing.\n\n"
          << "**Rule:** agree when |Δ| ≤ 2 σ_c, σ_c = sqrt(σ_minimal_dem² + σ_LIGGGHTS²); Δ = minimal_dem − LIGGGHTS.\n\n"
          << "## Result: " << agree << " of " << comparable << " comparisons agree\n\n"
          << report::to_markdown(table) << "\n";
  for (const auto& name : figures) md_text << "![" << name << "](figures/" << name << ".png)\n";
  if (!figure_note.empty()) md_text << "\n" << figure_note << "\n";
  if (!o.notes.empty()) {
    std::ifstream in(o.notes);
    if (!in) throw UsageError("bench crosscheck: --notes " + o.notes + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    md_text << "\n## Notes\n\n" << text.str() << "\n";
  }
  md_text << "\nFiles: `crosscheck.csv` (the table, numeric), `profiles_minimal_dem.csv`, `profiles_liggghts.csv`, "
             "`scene.toml`, `figures/`.\n";
  write_text_atomically(dir / "report.md", md_text.str());
  out.commit();

  if (o.json) {
    nlohmann::ordered_json j;
    j["report"] = o.output;
    j["work"] = work.path().string();
    j["minimal_dem_seconds"] = md.seconds;
    j["liggghts_seconds"] = lg.seconds;
    j["total_seconds"] = total_seconds;
    j["agree"] = agree;
    j["comparable"] = comparable;
    j["rows"] = nlohmann::json::array();
    for (const Row& r : rows)
      j["rows"].push_back({{"quantity", r.quantity}, {"z", std::isfinite(r.z) ? nlohmann::json(r.z) : nlohmann::json(nullptr)},
                           {"minimal_dem", r.a}, {"minimal_dem_err", r.a_err}, {"liggghts", r.b}, {"liggghts_err", r.b_err},
                           {"verdict", r.verdict()}});
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << report::to_markdown(table) << "\n"
            << "bench crosscheck: " << agree << " of " << comparable << " comparisons agree (|Δ| <= 2 σ_c); minimal_dem "
            << report::format_value(md.seconds, 4) << " s, LIGGGHTS " << report::format_value(lg.seconds, 4) << " s ("
            << (o.sequential ? "sequential" : "side by side") << "), total " << report::format_value(total_seconds, 4)
            << " s -> " << o.output << "/report.md" << (temporary && !o.keep ? "" : "; work kept in " + work.path().string())
            << "\n";
}

}  // namespace

void register_bench_crosscheck(CLI::App& bench) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand("crosscheck", "minimal_dem against LIGGGHTS on the downscaled CS scene (same analysis, verdict per quantity)");
  cmd->add_option("--settle", opt->settle, "settling time (no drive)")->capture_default_str();
  cmd->add_option("--run-time", opt->run_time, "driven time")->capture_default_str();
  cmd->add_option("--output-interval", opt->output_interval, "time between frames")->capture_default_str();
  cmd->add_option("--window-after", opt->window_after, "driven time before the averaging window opens")->capture_default_str();
  cmd->add_option("--strain-kinematic", opt->strain_kinematic, "local strain for kinematic_ok (0 accepts all)")->capture_default_str();
  cmd->add_option("--strain-orientation", opt->strain_orientation, "local strain for orientation_ok (0 accepts all)")->capture_default_str();
  cmd->add_option("--order-parameter", opt->order, "S definition: planar | director3d | qtensor")->capture_default_str();
  cmd->add_option("--damping-velocity", opt->damping_velocity, "minimal_dem dashpot velocity: half_step (LIGGGHTS) | predicted")
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "scene seed (both engines)")->capture_default_str();
  cmd->add_option("--ranks", opt->ranks, "LIGGGHTS MPI ranks (1: plain liggghts; > 1: mpirun)")->capture_default_str();
  cmd->add_option("--threads", opt->threads, "minimal_dem OpenMP threads (0: 1 side by side, all cores when --sequential)")
      ->capture_default_str();
  cmd->add_flag("--sequential", opt->sequential, "run the engines one after the other (default: side by side)");
  cmd->add_option("--work", opt->work, "work directory (kept; default: a temporary one, removed unless --keep)");
  cmd->add_flag("--keep", opt->keep, "keep the temporary work directory");
  cmd->add_option("--notes", opt->notes, "Markdown file appended to report.md as its Notes section")->check(CLI::ExistingFile);
  cmd->add_flag("--reuse", opt->reuse, "analyse the runs already in --work again (no engine is run)");
  cmd->add_option("--liggghts", opt->liggghts, "LIGGGHTS executable")->capture_default_str();
  cmd->add_option("-o,--output", opt->output, "report directory (replaced as a whole)")->capture_default_str();
  cmd->add_flag("--json", opt->json, "print JSON");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace rodflow::tools
