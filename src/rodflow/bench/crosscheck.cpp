// `rodflow bench crosscheck`: run both engines, import, analyse, compare, report (see crosscheck.h).
#include "rodflow/bench/crosscheck.h"

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <exception>
#include <thread>

#include <nlohmann/json.hpp>

#include "rodflow/analysis/block_average.h"
#include "rodflow/bench/engine_run.h"
#include "rodflow/bench/work_directory.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/child_process.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/io/liggghts_deck.h"
#include "rodflow/io/liggghts_import.h"
#include "rodflow/report/directory_output.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/version.h"

namespace rodflow::bench {

namespace fs = std::filesystem;

namespace {

constexpr const char* kWhat = "bench crosscheck";

// Lines of the LIGGGHTS screen output worth quoting: the banner and the deck's own prints.
std::vector<std::string> liggghts_notes(const fs::path& screen) {
  std::ifstream in(screen);
  std::vector<std::string> notes;
  for (std::string l; std::getline(in, l);)
    if (l.rfind("LIGGGHTS (Version", 0) == 0 || l.rfind("rodflow:", 0) == 0) notes.push_back(l);
  return notes;
}

// minimal_dem's wall seconds from its summary line ("...; 12.3 s (...)"): the last match, NaN when absent.
double simulate_logged_seconds(const fs::path& log) {
  static const std::regex re(R"(; ([0-9.eE+-]+) s \()");
  std::ifstream in(log);
  double seconds = NAN;
  std::smatch m;
  for (std::string l; std::getline(in, l);)
    if (std::regex_search(l, m, re)) seconds = std::stod(m[1]);
  return seconds;
}

// The sum of LIGGGHTS's "Loop time" over its run segments, NaN when there is none.
double liggghts_logged_seconds(const fs::path& log) {
  const std::vector<LoopTime> loops = loop_times(log);
  if (loops.empty()) return NAN;
  double seconds = 0;
  for (const LoopTime& l : loops) seconds += l.seconds;
  return seconds;
}

double last_time(const fs::path& trajectory) {
  schema::TrajectoryReader reader(trajectory);
  if (reader.frames() == 0) throw DataError(trajectory.string() + ": no frames");
  return reader.times().back();
}

struct Analyzed {
  analysis::CaseResult result;
  double top_height = NAN, top_height_err = NAN;
  std::size_t frames = 0;
  double seconds = 0.0;
};

// The analysis of the frames with t <= t_end (both engines are averaged over the same window),
// with the mean height of the top wall above the bottom one over the window.
Analyzed analyze(const fs::path& trajectory, const analysis::AnalysisOptions& options, double t_end) {
  const Stopwatch clock;
  schema::TrajectoryReader reader(trajectory);
  const auto& all = reader.times();
  const std::size_t frames =
      static_cast<std::size_t>(std::upper_bound(all.begin(), all.end(), t_end + 1e-9) - all.begin());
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

// Both engines' runs in the work directory: wall seconds, and the JSON record that --reuse reads back.
struct EngineRuns {
  double minimal_dem_seconds = 0, liggghts_seconds = 0;
};

EngineRuns run_engines(const std::vector<std::string>& md_argv, const fs::path& md_log,
                       const std::vector<std::string>& lig_argv, const fs::path& lig_dir, bool sequential) {
  process::ChildResult md, lg;
  const process::ChildOptions md_options = combined_log(md_log), lig_options = combined_log(lig_dir / "screen.txt", lig_dir);
  if (sequential) {
    md = process::run(md_argv, md_options);
    lg = process::run(lig_argv, lig_options);
  } else {
    std::exception_ptr failure;
    std::thread t([&] {
      try {
        lg = process::run(lig_argv, lig_options);
      } catch (...) {
        failure = std::current_exception();
      }
    });
    md = process::run(md_argv, md_options);
    t.join();
    if (failure) std::rethrow_exception(failure);
  }
  const std::pair<const process::ChildResult*, const char*> engines[] = {{&md, "minimal_dem"}, {&lg, "LIGGGHTS"}};
  const fs::path logs[] = {md_log, lig_dir / "screen.txt"};
  for (int k = 0; k < 2; ++k)
    if (!engines[k].first->ok())
      throw DataError(std::string(kWhat) + ": " + engines[k].second + " failed (" +
                      (engines[k].first->signal ? "signal " + std::to_string(engines[k].first->signal)
                                                : "exit " + std::to_string(engines[k].first->exit_code)) +
                      "), log " + logs[k].string());
  return {md.wall_seconds, lg.wall_seconds};
}

EngineRuns reread_engines(const fs::path& engines_file, const fs::path& md_log, const fs::path& lig_log) {
  if (std::ifstream in(engines_file); in) {
    try {
      nlohmann::json j;
      in >> j;
      return {j.at("minimal_dem_seconds").get<double>(), j.at("liggghts_seconds").get<double>()};
    } catch (const std::exception& e) {
      throw DataError(std::string(kWhat) + " --reuse: " + engines_file.string() + ": " + e.what());
    }
  }
  return {simulate_logged_seconds(md_log), liggghts_logged_seconds(lig_log)};
}

std::string read_notes(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream in(path);
  if (!in) throw UsageError(std::string(kWhat) + ": --notes " + path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

bool CrosscheckOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(settle > 0)) return fail("settle must be > 0");
  if (!(run_time > 0)) return fail("run_time must be > 0");
  if (!(output_interval > 0) || output_interval > run_time) return fail("output_interval must be in (0, run_time]");
  if (!(window_after >= 0) || window_after >= run_time) return fail("window_after must be in [0, run_time)");
  if (ranks < 1) return fail("ranks must be >= 1");
  if (threads < 0) return fail("threads must be >= 0");
  if (reuse && work.empty()) return fail("reuse needs a work directory (work)");
  return true;
}

scene::Scene crosscheck_scene(const CrosscheckOptions& o) {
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
  s.damping_velocity = o.damping_velocity;
  s = scene::resolve(s);
  scene::validate(s, "bench crosscheck scene");
  return s;
}

CrosscheckOutcome run_crosscheck(const CrosscheckOptions& o, const std::string& command_line) {
  const Stopwatch total_clock;
  std::string why;
  if (!o.IsValid(&why)) throw UsageError(std::string(kWhat) + ": " + why);
  if (!o.reuse) require_liggghts(o.liggghts, o.ranks, kWhat);
  const std::string notes = read_notes(o.notes);

  CrosscheckRun run;
  run.command_line = command_line;
  run.version = kVersion;
  run.timestamp = utc_timestamp();
  run.scene = crosscheck_scene(o);
  const scene::Scene& s = run.scene;

  const WorkDirectory work(o.work, "rodflow-crosscheck", o.keep);
  const fs::path scene_file = work.path() / "scene.toml", lig_dir = work.path() / "liggghts";
  write_text_atomically(scene_file, scene::to_toml(s));
  io::DeckOptions deck_options;
  deck_options.name = "cs";
  deck_options.ranks = o.ranks;
  const io::Deck deck = io::make_liggghts_deck(s, deck_options);

  const int md_threads = o.threads > 0 ? o.threads : (o.sequential ? 0 : 1);
  const fs::path md_traj = work.path() / "minimal_dem.h5", lig_traj = work.path() / "liggghts.h5";
  const fs::path md_log = work.path() / "minimal_dem.log", engines_file = work.path() / "engines.json";
  fs::remove(lig_traj);
  const std::vector<std::string> md_argv = {process::self_executable().string(), "simulate", scene_file.string(), "-o",
                                            md_traj.string(), "--threads", std::to_string(md_threads)};
  const std::vector<std::string> lig_argv = liggghts_argv(o.liggghts, o.ranks, deck.main_input, "log.cs");
  run.minimal_dem.command = "rodflow simulate scene.toml --threads " + std::to_string(md_threads);
  run.liggghts.command = process::command_line(lig_argv);
  run.sequential = o.sequential;
  run.reused = o.reuse;
  EngineRuns engines;
  if (o.reuse) {
    // Analyse the trajectories and dumps of an earlier run in this work directory again.
    if (!fs::exists(md_traj) || !fs::exists(lig_dir / "log.cs"))
      throw DataError(std::string(kWhat) + " --reuse: no earlier run in " + work.path().string());
    engines = reread_engines(engines_file, md_log, lig_dir / "log.cs");
  } else {
    fs::remove_all(lig_dir);  // stale dumps of an earlier run would be imported
    io::write_deck(deck, lig_dir);
    fs::remove(md_traj);
    fs::remove(engines_file);
    std::fprintf(stderr, "%s: work directory %s; %s\n", kWhat, work.path().c_str(),
                 o.sequential ? "engines one after the other" : "engines side by side (one core each)");
    engines = run_engines(md_argv, md_log, lig_argv, lig_dir, o.sequential);
    const nlohmann::ordered_json j{{"minimal_dem_seconds", engines.minimal_dem_seconds},
                                   {"liggghts_seconds", engines.liggghts_seconds},
                                   {"side_by_side", !o.sequential},
                                   {"minimal_dem_threads", md_threads},
                                   {"ranks", o.ranks}};
    write_text_atomically(engines_file, j.dump(2) + "\n");
  }
  run.minimal_dem.wall_seconds = engines.minimal_dem_seconds;
  run.liggghts.wall_seconds = engines.liggghts_seconds;

  // Import the LIGGGHTS dumps.
  io::ImportOptions imp;
  for (const auto& entry : fs::directory_iterator(lig_dir)) {
    const std::string n = entry.path().filename().string();
    if (n.rfind("dump.cs.", 0) == 0 && n.size() > 4 && n.substr(n.size() - 4) == ".txt") imp.inputs.push_back(entry.path());
  }
  if (imp.inputs.empty())
    throw DataError(std::string(kWhat) + ": LIGGGHTS wrote no dump " + (lig_dir / deck.dump_pattern).string());
  imp.output = lig_traj;
  imp.dt = s.dt;
  imp.scene = scene_file;
  imp.command_line = command_line;
  imp.warn = [&](const std::string& m) { run.import_warnings.push_back(m); };
  run.import_summary = io::import_liggghts(imp).one_line();
  run.dump_files = imp.inputs.size();

  analysis::AnalysisOptions& ao = run.analysis;
  ao.shear_start = s.settle_time;
  ao.window_start = s.settle_time + o.window_after;
  ao.strain_kinematic = o.strain_kinematic;
  ao.strain_orientation = o.strain_orientation;
  ao.order = o.order;
  if (!ao.IsValid(&why)) throw UsageError(std::string(kWhat) + ": " + why);
  // A shorter run (a LIGGGHTS run stopped early, --reuse) is compared over the common window.
  run.window_end = std::min(last_time(md_traj), last_time(lig_traj));
  const Analyzed A = analyze(md_traj, ao, run.window_end), B = analyze(lig_traj, ao, run.window_end);
  for (auto [e, x] : {std::pair{&run.minimal_dem, &A}, std::pair{&run.liggghts, &B}}) {
    e->frames = x->frames;
    e->window_frames = x->result.global.window_frames;
    e->analysis_seconds = x->seconds;
  }
  run.rows = compare_analyses(A.result, B.result);
  run.rows.push_back({"top-wall height (global)", NAN, A.top_height, A.top_height_err, B.top_height, B.top_height_err});
  run.liggghts_notes = liggghts_notes(lig_dir / "screen.txt");
  run.notes = notes;

  report::DirectoryOutput out(o.output);
  const fs::path dir = out.path();
  write_text_atomically(dir / "crosscheck.csv", comparison_csv(run.rows));
  write_text_atomically(dir / "profiles_minimal_dem.csv", profiles_csv(A.result.profiles));
  write_text_atomically(dir / "profiles_liggghts.csv", profiles_csv(B.result.profiles));
  write_text_atomically(dir / "scene.toml", scene::to_toml(s));
  for (const ProfileQuantity& q : compared_profiles()) {
    const report::Figure f = profile_figure(q, A.result.profiles, B.result.profiles, *ao.window_start);
    const report::RenderResult rr = report::render(f, dir / "figures");
    if (!rr.rendered) run.figure_note = rr.message;
    run.figures.push_back(f.name);
  }
  run.total_seconds = total_clock.seconds();
  write_text_atomically(dir / "report.md", crosscheck_markdown(run));
  out.commit();
  return {run, work.path().string(), work.kept()};
}

}  // namespace rodflow::bench
