// `rodflow bench crosscheck`: run both engines, import, analyse, compare, report (see crosscheck.h).
#include "rodflow/bench/crosscheck.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "rodflow/analysis/block_average.h"
#include "rodflow/bench/crosscheck_runs.h"
#include "rodflow/bench/work_directory.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/child_process.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/io/liggghts_deck.h"
#include "rodflow/io/liggghts_import.h"
#include "rodflow/io/liggghts_run.h"
#include "rodflow/report/directory_output.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/version.h"

namespace rodflow::bench {

namespace fs = std::filesystem;

namespace {

constexpr const char* kWhat = "bench crosscheck";
constexpr int kParallelRuns = 2;  // engine runs at a time unless sequential (one core each)

// Lines of the LIGGGHTS screen output worth quoting: the banner and the deck's own prints, each
// after `prefix`.
void add_liggghts_notes(const fs::path& screen, const std::string& prefix, std::vector<std::string>& notes) {
  std::ifstream in(screen);
  for (std::string l; std::getline(in, l);)
    if (l.rfind("LIGGGHTS (Version", 0) == 0 || l.rfind("rodflow:", 0) == 0) notes.push_back(prefix + l);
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
  double rest_time = NAN, rest_kinetic_energy = NAN;  // the frame nearest to the start of shear
};

// The frame nearest to time t and the grains' kinetic energy (the kinetic_energy and
// rotational_energy observables) per body there; NaN when the file has no such observables.
std::pair<double, double> kinetic_energy_near(const schema::TrajectoryReader& reader, double t) {
  const auto& times = reader.times();
  std::size_t best = 0;
  for (std::size_t i = 1; i < times.size(); ++i)
    if (std::abs(times[i] - t) < std::abs(times[best] - t)) best = i;
  const auto& names = reader.header().observables;
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t ke = at("kinetic_energy"), re = at("rotational_energy");
  if (ke == names.size() || re == names.size() || reader.header().bodies() == 0) return {times[best], NAN};
  const schema::Frame f = reader.read(best);
  return {times[best], (f.observables[ke] + f.observables[re]) / static_cast<double>(reader.header().bodies())};
}

// The analysis of the frames with t <= t_end (every run is averaged over the same window), with
// the mean height of the top wall above the bottom one over the window and the bed's kinetic
// energy at the start of shear.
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
  std::tie(out.rest_time, out.rest_kinetic_energy) = kinetic_energy_near(reader, options.shear_start.value_or(0.0));
  out.seconds = clock.seconds();
  return out;
}

std::string read_notes(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream in(path);
  if (!in) throw UsageError(std::string(kWhat) + ": --notes " + path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Imports one LIGGGHTS realisation's dumps into its trajectory; returns the import's one-line
// summary and adds the dump count and warnings to run.
std::string import_realisation(const RealisationFiles& f, const io::Deck& deck, double dt,
                               const std::string& command_line, CrosscheckRun& run) {
  io::ImportOptions imp;
  imp.inputs = io::match_files(f.liggghts_dir / deck.dump_pattern);
  if (imp.inputs.empty())
    throw DataError(std::string(kWhat) + ": LIGGGHTS wrote no dump " + (f.liggghts_dir / deck.dump_pattern).string());
  imp.output = f.liggghts_trajectory;
  imp.dt = dt;
  imp.scene = f.scene;
  imp.command_line = command_line;
  imp.warn = [&](const std::string& m) { run.import_warnings.push_back(f.liggghts + ": " + m); };
  run.dump_files += imp.inputs.size();
  return io::import_liggghts(imp).one_line();
}

}  // namespace

bool CrosscheckOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (replicas < 1) return fail("replicas must be >= 1");
  if (!(settle > 0)) return fail("settle must be > 0");
  if (!(rest_kinetic_energy > 0)) return fail("rest_kinetic_energy must be > 0");
  if (!(run_time > 0)) return fail("run_time must be > 0");
  if (!(output_interval > 0) || output_interval > run_time) return fail("output_interval must be in (0, run_time]");
  if (!(window_after >= 0) || window_after >= run_time) return fail("window_after must be in [0, run_time)");
  if (seed < 0) return fail("seed must be >= 0");
  if (ranks < 1) return fail("ranks must be >= 1");
  if (threads < 0) return fail("threads must be >= 0");
  if (reuse && work.empty()) return fail("reuse needs a work directory (work)");
  return true;
}

scene::Scene crosscheck_scene(const CrosscheckOptions& o, int realisation) {
  scene::Scene s = scene::preset(scene::Kind::kCs);
  s.lx = 21.0;
  s.n_particles = 500;
  s.kn = 5e6;
  s.mu_p = s.mu_w = 0.3;
  s.dt = 2e-5;
  s.settle_time = o.settle;
  s.run_time = o.run_time;
  s.output_interval = o.output_interval;
  s.seed = o.seed + realisation - 1;
  s.damping_velocity = o.damping_velocity;
  s = scene::resolve(s);
  scene::validate(s, "bench crosscheck scene");
  return s;
}

CrosscheckOutcome run_crosscheck(const CrosscheckOptions& o, const std::string& command_line) {
  const Stopwatch total_clock;
  std::string why;
  if (!o.IsValid(&why)) throw UsageError(std::string(kWhat) + ": " + why);
  io::LaunchOptions launch;
  launch.program = o.liggghts;
  launch.ranks = o.ranks;
  launch.launcher = io::default_launcher(o.ranks);
  launch.oversubscribe = true;  // a benchmark may be asked for more ranks than free cores
  if (!o.reuse) io::require_liggghts(launch, kWhat);
  const std::string notes = read_notes(o.notes);

  CrosscheckRun run;
  run.command_line = command_line;
  run.version = kVersion;
  run.timestamp = utc_timestamp();
  run.scene = crosscheck_scene(o);
  run.replicas = o.replicas;
  run.rest_threshold = o.rest_kinetic_energy;
  run.workers = o.sequential ? 1 : kParallelRuns;
  run.reused = o.reuse;
  const int n = o.replicas;

  const WorkDirectory work(o.work, "rodflow-crosscheck", o.keep);
  const fs::path engines_file = work.path() / "engines.json";
  io::DeckOptions deck_options;
  deck_options.name = "cs";
  deck_options.ranks = o.ranks;
  const int md_threads = o.threads > 0 ? o.threads : (o.sequential ? 0 : 1);
  std::vector<RealisationFiles> files;
  std::vector<io::Deck> decks;
  auto minimal_dem_argv = [&](const RealisationFiles& f) {
    return std::vector<std::string>{process::self_executable().string(), "simulate", f.scene.string(), "-o",
                                    f.minimal_dem_trajectory.string(), "--threads", std::to_string(md_threads)};
  };
  for (int k = 1; k <= n; ++k) {
    const RealisationFiles& f = files.emplace_back(realisation_files(work.path(), k, n));
    const scene::Scene s = crosscheck_scene(o, k);
    write_text_atomically(f.scene, scene::to_toml(s));
    decks.push_back(io::make_liggghts_deck(s, deck_options));
  }
  const std::vector<std::string> lig_argv = io::liggghts_argv(launch, decks[0].main_input, "log.cs");
  run.minimal_dem.command = "rodflow simulate " + files[0].scene.filename().string() + " --threads " + std::to_string(md_threads);
  run.liggghts.command = process::command_line(lig_argv);

  std::map<std::string, double> seconds;
  if (o.reuse) {
    // Analyse the trajectories and dumps of an earlier run in this work directory again.
    for (const RealisationFiles& f : files)
      if (!fs::exists(f.minimal_dem_trajectory) || !fs::exists(f.liggghts_dir / "log.cs"))
        throw DataError(std::string(kWhat) + " --reuse: no earlier run of " + f.minimal_dem + " and " + f.liggghts +
                        " in " + work.path().string() + " (" + f.minimal_dem_trajectory.filename().string() + ", " +
                        (f.liggghts_dir / "log.cs").string() + ")");
    seconds = read_engines_record(engines_file, std::string(kWhat) + " --reuse");
  } else {
    for (std::size_t k = 0; k < files.size(); ++k) {
      fs::remove_all(files[k].liggghts_dir);  // stale dumps of an earlier run would be imported
      io::write_deck(decks[k], files[k].liggghts_dir);
      fs::remove(files[k].minimal_dem_trajectory);
      fs::remove(files[k].liggghts_trajectory);
    }
    fs::remove(engines_file);
    std::fprintf(stderr, "%s: work directory %s; %d realisation%s per engine, %s\n", kWhat, work.path().c_str(), n,
                 n == 1 ? "" : "s", o.sequential ? "one run at a time" : "two runs at a time (one core each)");
    // The longer LIGGGHTS runs first, so that the two slots finish close together. (combined_log
    // empties the logs: only here, never on --reuse.)
    std::vector<EngineJob> jobs;
    for (const RealisationFiles& f : files)
      jobs.push_back({f.liggghts, lig_argv, io::combined_log(f.liggghts_dir / "screen.txt", f.liggghts_dir),
                      f.liggghts_dir / "screen.txt"});
    for (const RealisationFiles& f : files)
      jobs.push_back({f.minimal_dem, minimal_dem_argv(f), io::combined_log(f.minimal_dem_log), f.minimal_dem_log});
    seconds = run_jobs(jobs, run.workers, kWhat);
    write_engines_record(engines_file, seconds,
                         {{"replicas", n}, {"workers", run.workers}, {"minimal_dem_threads", md_threads}, {"ranks", o.ranks}});
  }

  for (std::size_t k = 0; k < files.size(); ++k) {
    const RealisationFiles& f = files[k];
    run.import_summaries.push_back(import_realisation(f, decks[k], run.scene.dt, command_line, run));
    add_liggghts_notes(f.liggghts_dir / "screen.txt", n == 1 ? "" : f.liggghts + ": ", run.liggghts_notes);
  }

  analysis::AnalysisOptions& ao = run.analysis;
  ao.shear_start = run.scene.settle_time;
  ao.window_start = run.scene.settle_time + o.window_after;
  ao.strain_kinematic = o.strain_kinematic;
  ao.strain_orientation = o.strain_orientation;
  ao.order = o.order;
  if (!ao.IsValid(&why)) throw UsageError(std::string(kWhat) + ": " + why);
  // A shorter run (a LIGGGHTS run stopped early, --reuse) is compared over the common window.
  run.window_end = std::numeric_limits<double>::infinity();
  for (const RealisationFiles& f : files)
    run.window_end = std::min({run.window_end, last_time(f.minimal_dem_trajectory), last_time(f.liggghts_trajectory)});
  std::vector<analysis::CaseResult> md_results, lig_results;
  RealisationEstimate md_height, lig_height;
  for (const RealisationFiles& f : files) {
    const std::int64_t seed = o.seed + f.index - 1;
    for (auto [name, trajectory, fallback, engine, results, height] :
         {std::tuple{f.minimal_dem, f.minimal_dem_trajectory, simulate_logged_seconds(f.minimal_dem_log), &run.minimal_dem,
                     &md_results, &md_height},
          std::tuple{f.liggghts, f.liggghts_trajectory, liggghts_logged_seconds(f.liggghts_dir / "log.cs"), &run.liggghts,
                     &lig_results, &lig_height}}) {
      const Analyzed x = analyze(trajectory, ao, run.window_end);
      RealisationSummary r;
      r.name = name;
      r.seed = seed;
      r.wall_seconds = seconds.count(name) ? seconds.at(name) : fallback;
      r.frames = x.frames;
      r.window_frames = x.result.global.window_frames;
      r.analysis_seconds = x.seconds;
      r.rest_time = x.rest_time;
      r.rest_kinetic_energy = x.rest_kinetic_energy;
      engine->realisations.push_back(r);
      results->push_back(x.result);
      height->values.push_back(x.top_height);
      height->block_errors.push_back(x.top_height_err);
    }
  }
  run.rows = compare_realisations(md_results, lig_results);
  run.rows.push_back({"top-wall height (global)", NAN, md_height, lig_height});
  run.notes = notes;

  report::DirectoryOutput out(o.output);
  const fs::path dir = out.path();
  write_text_atomically(dir / "crosscheck.csv", comparison_csv(run.rows));
  write_text_atomically(dir / "realisations.csv", realisations_csv(run));
  for (std::size_t k = 0; k < files.size(); ++k) {
    write_text_atomically(dir / ("profiles_" + files[k].minimal_dem + ".csv"), profiles_csv(md_results[k].profiles));
    write_text_atomically(dir / ("profiles_" + files[k].liggghts + ".csv"), profiles_csv(lig_results[k].profiles));
  }
  write_text_atomically(dir / "scene.toml", scene::to_toml(run.scene));
  for (const ProfileQuantity& q : compared_profiles()) {
    const report::Figure f = profile_figure(q, run.rows, *ao.window_start);
    const report::RenderResult rr = report::render(f, dir / "figures");
    if (!rr.rendered) run.figure_note = rr.message;
    run.figures.push_back(f.name);
  }
  run.total_seconds = total_clock.seconds();
  write_text_atomically(dir / "report.md", crosscheck_markdown(run));
  out.commit();
  for (const std::string& name : run.not_at_rest())
    std::fprintf(stderr, "%s: warning: %s was not at rest when the shear started (kinetic energy per grain above %g); "
                 "a longer --settle gives a bed at rest\n", kWhat, name.c_str(), o.rest_kinetic_energy);
  return {run, work.path().string(), work.kept()};
}

}  // namespace rodflow::bench
