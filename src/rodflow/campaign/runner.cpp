// `rodflow reproduce` as a library entry point: the plan, the dry run and the campaign run
// through child processes of this binary (runner.h).
#include "rodflow/campaign/runner.h"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <thread>

#include "rodflow/campaign/cost_estimate.h"
#include "rodflow/campaign/job_pool.h"
#include "rodflow/campaign/realisation_commands.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/child_process.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/report/directory_output.h"

namespace rodflow::campaign {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json_file(const fs::path& p, const std::string& what) {
  try {
    return nlohmann::json::parse(read_input_file(p));
  } catch (const nlohmann::json::exception& e) {
    throw DataError(p.string() + ": " + what + ": not JSON (" + e.what() + ")");
  }
}

// Runs `rodflow ARGS...` (this binary), its stdout to out_file, its stderr inherited.
void run_self(const Args& args, const fs::path& out_file, const std::string& what) {
  Args argv{"rodflow"};
  argv.insert(argv.end(), args.begin(), args.end());
  process::ChildOptions o;
  o.program = "/proc/self/exe";  // the running binary itself, even if a rebuild has replaced its file since
  o.stdout_file = out_file;
  process::run_checked(argv, what, o);
}

// The progress options of a simulate, deck --run or import child.
Args child_progress_args(const RunnerOptions& o) {
  if (o.child_progress == ProgressMode::kQuiet) return {"--quiet"};
  char interval[32];
  std::snprintf(interval, sizeof interval, "%g", o.progress_interval);
  return {"--progress-interval", interval};
}

void run_self(const SelfCommand& cmd, const std::string& what) { run_self(cmd.args, cmd.stdout_file, what); }

// The engine's record of a simulated realisation's run into `run` (wall seconds, cores, rate);
// false when there is none.
bool take_engine_record(const CasePlan& p, CaseRun& run) {
  const std::optional<EngineRecord> r = read_engine_record(p);
  if (!r) return false;
  run.cores = r->cores;
  run.rate = r->rate;
  run.produce_seconds = r->wall_seconds;
  run.core_seconds = r->core_seconds();
  return true;
}

// What an earlier run that wrote this realisation's trajectory cost, from its JSON summary.
void read_earlier_run(const CasePlan& p, CaseRun& run) {
  CaseRun earlier;
  if (take_engine_record(p, earlier)) {
    run.earlier_seconds = earlier.produce_seconds;
    run.rate = earlier.rate;
    run.cores = earlier.cores;
  }
}

// The trajectory of one realisation: simulated now (minimal_dem, or LIGGGHTS and the import of its
// dumps), reused, or imported.
void produce(const CasePlan& p, bool run_producer, const ProduceOptions& options, const std::string& what, CaseRun& run) {
  if (p.spec->simulated && !run_producer) {
    run.source = Source::kReused;
    read_earlier_run(p, run);
    return;
  }
  std::vector<double> seconds;
  for (const SelfCommand& cmd : produce_commands(p, options)) {
    const Stopwatch sw;
    run_self(cmd, what);
    seconds.push_back(sw.seconds());
  }
  if (!p.spec->simulated) {
    run.source = Source::kImported;
    run.produce_seconds = seconds.front();
    run.import_seconds = seconds.front();
    return;
  }
  run.source = Source::kSimulated;
  if (!take_engine_record(p, run))
    throw DataError(what + ": " + produce_log(p).string() + ": not the JSON summary of its run");
  if (p.liggghts()) {
    run.import_seconds = seconds.back();  // the LIGGGHTS run itself is timed around its launcher
  } else {
    run.produce_seconds = seconds.front();  // as the campaign saw it: set-up and output included
    run.core_seconds = run.produce_seconds * run.cores;
  }
}

// --report-only: what the realisation's jobs left in the work directory. Throws DataError naming
// the first file missing.
void read_finished(const CasePlan& p, const std::string& what, CaseRun& run) {
  for (const fs::path& f : {p.trajectory, p.analysis, analyze_log(p)})
    if (!fs::is_regular_file(f))
      throw DataError(what + ": not done (no " + f.string() + "): run it first (rodflow reproduce --status)");
  if (p.spec->simulated) {
    const auto r = check_trajectory(p);
    if (r.state != Reuse::kReusable) throw DataError(what + ": " + p.trajectory.string() + ": " + r.reason);
    run.source = Source::kSimulated;
    if (!take_engine_record(p, run))
      throw DataError(what + ": " + produce_log(p).string() + ": not the JSON summary of its run");
    if (p.liggghts())
      run.import_seconds = read_json_file(import_log(p), "rodflow import --json").value("seconds", 0.0);
  } else {
    run.source = Source::kImported;
    run.produce_seconds = read_json_file(import_log(p), "rodflow import --json").value("seconds", 0.0);
    run.import_seconds = run.produce_seconds;
  }
  run.analysis = read_json_file(analyze_log(p), "rodflow analyze --json");
  run.analyze_seconds = run.analysis.value("seconds", 0.0);
}

// The analysis options of a case with --derivative replaced by method.
Args with_derivative(const Options& analysis, const std::string& method) {
  const Args extra = to_arguments(analysis);
  Args a;
  for (std::size_t k = 0; k < extra.size(); ++k) {
    if (extra[k] == "--derivative") {
      ++k;
      continue;
    }
    a.push_back(extra[k]);
  }
  append(a, {"--derivative", method});
  return a;
}

// b's systematic uncertainty from the shear-rate derivative (paper: not stated): the fit
// realisations analysed again with each other --derivative method (up to `jobs` at once) and
// fitted alike. Returns METHOD=fit.json.
Args derivative_fits(const CampaignPlan& plan, const std::vector<CaseRun>& runs, const Args& fit_extra, int jobs,
                     const std::function<void(const std::string&)>& say) {
  const auto& all = plan.realisations;
  std::string main_method = "inslice";
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].spec->in_fit && runs[i].analysis.contains("derivative") && runs[i].analysis["derivative"].is_string()) {
      main_method = runs[i].analysis["derivative"].get<std::string>();
      break;
    }
  std::vector<const CasePlan*> in_fit;
  for (const auto& p : all)
    if (p.spec->in_fit) in_fit.push_back(&p);
  Args fits;
  for (const char* method : {"inslice", "central", "spline"}) {
    if (method == main_method || in_fit.empty()) continue;
    say(std::string("[reproduce] b with --derivative ") + method);
    const auto out_of = [&](const CasePlan& p) { return plan.work / (p.name + "." + method + ".analysis.h5"); };
    run_jobs(in_fit.size(), jobs, [&](std::size_t i) {
      const CasePlan& p = *in_fit[i];
      run_self(analyze_command(p, out_of(p), with_derivative(p.spec->analysis, method),
                               plan.work / (p.name + "." + method + ".analyze.json")),
               p.name + ": analyze --derivative " + method);
    });
    Args args{"fit"};
    for (const CasePlan* p : in_fit) args.push_back(out_of(*p).string());
    const fs::path out = plan.work / (std::string("fit.") + method + ".json");
    append(args, {"-o", out.string()});
    append(args, fit_extra);
    run_self(args, plan.work / (std::string("fit.") + method + ".out"),
             plan.manifest.path.string() + ": fit --derivative " + method);
    fits.push_back(std::string(method) + "=" + out.string());
  }
  return fits;
}

}  // namespace

bool RunnerOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (campaign.empty()) return fail("campaign: a name or a manifest file is needed");
  if (rate && (!(*rate > 0) || !std::isfinite(*rate))) return fail("rate must be positive (--rate)");
  if (threads && *threads < 0) return fail("threads must be >= 0");
  if (jobs < 1 || jobs > kMaxJobs) return fail("jobs must be in 1.." + std::to_string(kMaxJobs) + " (--jobs)");
  if (!(status_period >= 0) || !std::isfinite(status_period)) return fail("status_period must be >= 0 seconds");
  if (child_progress == ProgressMode::kLive) return fail("child_progress must be lines or quiet (children share stderr)");
  if (!(progress_interval > 0) || !std::isfinite(progress_interval))
    return fail("progress_interval must be a positive number of seconds (--progress-interval)");
  return true;
}

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

std::optional<int> simulation_threads(const RunnerOptions& o, int cores) {
  if (o.threads) return o.threads;
  if (o.jobs > 1) return std::max(1, cores / o.jobs);
  return std::nullopt;
}

void plan_campaign(const RunnerOptions& o, CampaignPlan& plan) {
  std::string why;
  if (!o.IsValid(&why)) throw UsageError(why);
  const fs::path data_dir = data_directory();
  plan.manifest_path = find_manifest(o.campaign, data_dir);
  plan.manifest = read_manifest(plan.manifest_path, data_dir);
  plan.work = o.work ? *o.work : fs::path("runs") / plan.manifest.name;
  plan.output = o.output ? *o.output : fs::path("reports") / plan.manifest.name;
  plan.realisations.clear();
  plan.total_cost = 0;
  for (const auto& c : plan.manifest.cases)
    for (CasePlan& p : plan_realisations(plan.manifest, c, plan.work)) {
      plan.total_cost += p.cost;
      plan.realisations.push_back(std::move(p));
    }
}

int cpus_of(const CasePlan& p, const RunnerOptions& o, int cores) {
  if (p.liggghts()) return p.spec->ranks;  // one core per rank, whichever executor
  if (o.executor == Executor::kSlurm) return p.spec->resources.cpus.value_or(1);
  return simulation_threads(o, cores).value_or(std::max(1, cores / std::max(1, o.jobs)));
}

DryRun dry_run(const CampaignPlan& plan, const RunnerOptions& o) {
  DryRun d;
  d.cores = available_cores();
  d.rate = estimate_rate(plan.realisations, o.rate, d.cores, o.speed_cache);
  d.liggghts_rate = estimate_rate(plan.realisations, o.rate, d.cores, o.speed_cache, Engine::kLiggghts);
  for (const auto& p : plan.realisations) {
    std::string state = "import";
    DryRunCase dc;
    dc.cpus = cpus_of(p, o, d.cores);
    if (p.spec->simulated) {
      d.liggghts = d.liggghts || p.liggghts();
      const auto r = check_trajectory(p);
      state = o.resimulate || r.state != Reuse::kReusable ? "simulate" : "reuse";
      if (r.state == Reuse::kForeign) state = "blocked: " + p.trajectory.string() + " " + r.reason;
      dc.core_hours = core_hours(d.rate_of(p), p.cost);
      if (state == "simulate") {
        d.pending_cost += p.cost;
        if (p.liggghts()) d.pending_liggghts_cost += p.cost;
        dc.seconds = estimated_seconds(d.rate_of(p), p.cost, dc.cpus);
      }
    }
    dc.action = state;
    d.cases.push_back(dc);
  }
  return d;
}

std::string to_string(Executor e) { return e == Executor::kSlurm ? "slurm" : "local"; }

Executor executor_from_string(const std::string& text) {
  if (text == "local") return Executor::kLocal;
  if (text == "slurm") return Executor::kSlurm;
  throw UsageError("--executor " + text + ": expected local or slurm");
}

std::size_t CampaignSummary::count(Source source) const {
  return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [&](const CaseRun& r) { return r.source == source; }));
}

std::vector<std::size_t> costliest_first(const std::vector<CasePlan>& realisations, const std::vector<bool>& to_simulate) {
  std::vector<std::size_t> order(realisations.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto cost = [&](std::size_t i) { return to_simulate[i] ? realisations[i].cost : 0.0; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  return order;
}

std::vector<std::size_t> launch_order(const std::vector<CasePlan>& realisations, const std::vector<bool>& to_simulate,
                                      int jobs) {
  if (jobs > 1) return costliest_first(realisations, to_simulate);
  std::vector<std::size_t> order(realisations.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  return order;
}

CampaignSummary reproduce(const CampaignPlan& plan, const RunnerOptions& o) {
  const Stopwatch clock;
  const Manifest& m = plan.manifest;
  const fs::path& work = plan.work;
  const auto& all = plan.realisations;
  const std::size_t n = all.size();
  std::mutex lock;  // progress lines and the ETA's counters, shared by the jobs
  auto say = [&](const std::string& line) {
    const std::lock_guard<std::mutex> hold(lock);
    if (o.progress) o.progress(line);
  };
  fs::create_directories(work);
  // Remaining simulation cost, for the ETA; analyses are small next to it.
  double remaining = 0;
  std::vector<bool> to_simulate(n, false);
  for (std::size_t i = 0; i < n && !o.report_only; ++i) {
    const auto& p = all[i];
    if (!p.spec->simulated) continue;
    const auto r = check_trajectory(p);
    if (r.state == Reuse::kForeign)
      throw DataError(p.trajectory.string() + ": " + r.reason +
                      "; it is not a work file of this campaign: move it away or choose another --work");
    to_simulate[i] = o.resimulate || r.state != Reuse::kReusable;
    if (to_simulate[i]) remaining += p.cost;
    if (r.state == Reuse::kStale) say("rodflow reproduce: " + p.trajectory.string() + " will be re-simulated: " + r.reason);
  }
  // Before a run is measured, the machine's estimated rate (cost_estimate.h) on all its cores;
  // after, the measured rate of one job times the jobs running together.
  const int cores = available_cores();
  const RateEstimate expected = estimate_rate(all, o.rate, cores, o.speed_cache);
  double measured_cost = 0, measured_seconds = 0;
  auto eta = [&] {
    const double rate =
        measured_seconds > 0 ? measured_cost / measured_seconds * o.jobs : expected.per_core() * cores;
    return hms(remaining / rate);
  };
  auto progress = [&](std::size_t i, const std::string& stage) {
    std::string line;
    {
      const std::lock_guard<std::mutex> hold(lock);
      line = "[reproduce " + std::to_string(i + 1) + "/" + std::to_string(n) + "] " + all[i].name + ": " + stage +
             "  elapsed " + hms(clock.seconds()) + "  ETA " + eta();
    }
    say(line);
  };
  const std::optional<int> threads = simulation_threads(o, cores);
  ProduceOptions produce_options;  // the local executor's: threads; LIGGGHTS under mpirun (one rank alone)
  produce_options.threads = threads;
  produce_options.progress = child_progress_args(o);

  CampaignSummary s;
  s.runs.resize(n);
  std::size_t done = 0, running = 0;  // realisations; under lock
  std::optional<Ticker> ticker;
  if (o.status && o.status_period > 0)
    ticker.emplace(o.status_period, [&] {
      std::string line;
      {
        const std::lock_guard<std::mutex> hold(lock);
        line = "[reproduce] " + std::to_string(done) + " done, " + std::to_string(running) + " running, " +
               std::to_string(n - done - running) + " left  elapsed " + hms(clock.seconds()) + "  ETA " + eta();
        o.status(line);
      }
    });
  if (o.report_only)
    for (std::size_t i = 0; i < n; ++i)
      read_finished(all[i], m.path.string() + ": case '" + all[i].name + "'", s.runs[i]);
  const std::vector<std::size_t> order = launch_order(all, to_simulate, o.jobs);
  run_jobs(o.report_only ? 0 : n, o.jobs, [&](std::size_t j) {
    const std::size_t i = order[j];
    {
      const std::lock_guard<std::mutex> hold(lock);
      ++running;
    }
    struct Finished {  // counted done whether it succeeds or throws (a failure ends the campaign)
      std::mutex& lock;
      std::size_t &done, &running;
      ~Finished() {
        const std::lock_guard<std::mutex> hold(lock);
        --running;
        ++done;
      }
    } finished{lock, done, running};
    const CasePlan& p = all[i];
    const Case& c = *p.spec;
    CaseRun& run = s.runs[i];
    const std::string what = m.path.string() + ": case '" + p.name + "'";
    if (c.simulated) {
      if (!fs::exists(p.scene_file) || read_input_file(p.scene_file) != p.scene_toml)
        write_text_atomically(p.scene_file, p.scene_toml);
      char stage[240];
      const std::string engine = p.liggghts() ? "liggghts on " + std::to_string(c.ranks) + " rank(s)" : "simulate";
      if (to_simulate[i])
        std::snprintf(stage, sizeof stage,
                      "%s (%s, R = %g, seed %lld, %lld bodies, %lld steps, %.3g grain-sphere steps)", engine.c_str(),
                      c.preset.c_str(), p.aspect_ratio, static_cast<long long>(p.seed), static_cast<long long>(p.bodies),
                      static_cast<long long>(p.steps), p.cost);
      progress(i, to_simulate[i] ? std::string(stage) : "reuse " + p.trajectory.string() + " (complete, same scene sha256)");
      produce(p, to_simulate[i], produce_options, what, run);
      if (to_simulate[i]) {
        const std::lock_guard<std::mutex> hold(lock);
        measured_cost += p.cost;
        measured_seconds += run.produce_seconds;  // includes set-up and output
        remaining -= p.cost;
      }
    } else {
      progress(i, "import " + std::to_string(c.dumps.size()) + " dump file(s)");
      produce(p, true, produce_options, what, run);
    }
    progress(i, "analyze");
    const Stopwatch sw;
    const SelfCommand analyze = analyze_command(p);
    run_self(analyze, what);
    run.analyze_seconds = sw.seconds();
    run.analysis = read_json_file(analyze.stdout_file, "rodflow analyze --json");
  });

  ticker.reset();
  // Fit over the realisations with fit = true, report over all.
  say("[reproduce] fit and report  elapsed " + hms(clock.seconds()));
  const Stopwatch fit_clock;
  const fs::path fit_json = work / "fit.json";
  Args fit_args{"fit"};
  for (const auto& p : all)
    if (p.spec->in_fit) fit_args.push_back(p.analysis.string());
  append(fit_args, {"-o", fit_json.string()});
  const Args fit_extra = to_arguments(m.fit);
  append(fit_args, fit_extra);
  run_self(fit_args, work / "fit.out", m.path.string() + ": fit");
  s.fit = read_json_file(fit_json, "rodflow fit");
  const Args derivatives = derivative_fits(plan, s.runs, fit_extra, o.jobs, [&](const std::string& line) {
    say(line + "  elapsed " + hms(clock.seconds()));
  });
  const double fit_seconds = fit_clock.seconds();

  const Stopwatch report_clock;
  const fs::path staged = work / "report";
  Args report_args{"report", "--fit", fit_json.string()};
  for (const auto& p : all) report_args.push_back(p.analysis.string());
  for (const auto& d : derivatives) append(report_args, {"--fit-derivative", d});
  append(report_args, {"-o", staged.string(), "--title", m.title, "--json"});
  run_self(report_args, work / "report.json", m.path.string() + ": report");
  s.report = read_json_file(work / "report.json", "rodflow report --json");
  const double report_seconds = report_clock.seconds();

  // The campaign's own page section and table, then the directory into place as a whole.
  s.wall_seconds = clock.seconds();
  const CampaignRecord record{&m,           plan.manifest_path, work,    o.command_line,       s.wall_seconds,
                              fit_seconds,  report_seconds,     o.jobs,  threads,              &plan.realisations,
                              &s.runs,      o.report_only};
  s.simulated_cost = simulated_cost(record);
  s.report_only = o.report_only;
  report::DirectoryOutput out(plan.output);
  fs::copy(staged, out.path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  write_text_atomically(out.path() / "report.md",
                        read_input_file(staged / "report.md") +
                            campaign_section(record, read_input_file(plan.manifest_path)));
  const report::DataTable table = campaign_table(record);
  write_text_atomically(out.path() / "campaign.csv", report::to_csv(table));
  write_text_atomically(out.path() / "campaign.units.csv", report::units_csv(table));
  out.commit();
  return s;
}

}  // namespace rodflow::campaign
