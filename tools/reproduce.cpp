// rodflow reproduce [--campaign quick|paper|FILE.toml] [-o reports/DIR] [--work DIR] [--dry-run]:
// the main job (issue 5 item 5; DESIGN.md §1, §7). Reads a campaign manifest
// (src/rodflow/campaign/, docs/campaign.md) and runs every case through the subcommands
// themselves, spawned as child processes of this binary (/proc/self/exe), so that the result is
// byte-for-byte what the same commands typed by hand give:
//   minimal_dem case:  <work>/<case>.scene.toml (scene library, as `rodflow scene`), then
//                      `rodflow simulate` (skipped when <case>.h5 is complete and records the same
//                      scene sha256), then `rodflow analyze`;
//   shipped dump:      `rodflow import liggghts`, then `rodflow analyze`;
//   then `rodflow fit` over the cases with fit = true and `rodflow report` over all of them.
// The report directory is staged in <work>/report, copied into a temporary sibling of -o with a
// "Campaign" section added to report.md (manifest sha256, each case's wall time and cost in
// grain-sphere steps) and campaign.csv, then renamed into place as a whole (DirectoryOutput).
// Progress (case i/N, stage, elapsed, ETA = remaining grain-sphere steps / measured rate) goes to
// stderr; stdout gets the fit line, the case table and one summary line (or JSON).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "rodflow/campaign/manifest.h"
#include "rodflow/campaign/plan.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/report/directory_output.h"
#include "rodflow/version.h"

extern char** environ;

namespace rodflow::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct Options {
  std::string campaign = "quick";
  std::string output;  // default reports/<campaign>
  std::string work;    // default runs/<campaign>
  int threads = -1;
  double rate = 4e6;  // grain-sphere steps per second before any run is measured (dense CS beds, 2 cores)
  bool dry_run = false;
  bool resimulate = false;
  bool json = false;
};

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) s = 0;
  const long t = std::lround(s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// Runs this binary with args, stdout to out_file, stderr inherited. Throws DataError on failure.
void run_self(const std::vector<std::string>& args, const fs::path& out_file, const std::string& what) {
  // The running binary itself, even when a rebuild has replaced the file since it started.
  const std::string exe = "/proc/self/exe";
  std::vector<std::string> argv_s{"rodflow"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw DataError(what + ": cannot start " + exe);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw DataError(what + ": waitpid failed");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string cmd = "rodflow";
    for (const auto& a : args) cmd += " " + a;
    throw DataError(what + ": `" + cmd + "` failed (" +
                    (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status)) : std::string("killed")) +
                    "; its output: " + out_file.string() + ")");
  }
}

ordered_json read_json(const fs::path& p, const std::string& what) {
  try {
    return ordered_json::parse(read_text(p));
  } catch (const std::exception& e) {
    throw DataError(p.string() + ": " + what + ": not JSON (" + e.what() + ")");
  }
}

struct CaseRun {
  std::string source;  // simulated | reused | imported
  double produce_seconds = 0, analyze_seconds = 0;
  double rate = 0;  // measured grain-sphere steps/s (simulated, or the earlier run of a reused one)
  double earlier_seconds = 0;  // reused: the wall time of the run that simulated it
  ordered_json analysis;
};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Prints a CSV table (the report's cases.csv) as aligned columns.
void print_csv_table(const fs::path& csv, std::ostream& os) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(csv));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"') quoted = !quoted;
      else if (ch == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else cell += ch;
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  std::vector<std::size_t> width;
  auto length = [](const std::string& s) {  // UTF-8 code points
    std::size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (width.size() <= i) width.push_back(0);
      width[i] = std::max(width[i], length(r[i]));
    }
  for (const auto& r : rows) {
    std::string out;
    for (std::size_t i = 0; i < r.size(); ++i) out += r[i] + std::string(width[i] - length(r[i]) + 2, ' ');
    while (!out.empty() && out.back() == ' ') out.pop_back();
    os << "  " << out << "\n";
  }
}

void run_reproduce(const Options& opt) {
  const Stopwatch clock;
  const fs::path data_dir = campaign::data_directory();
  const fs::path manifest_path = campaign::find_manifest(opt.campaign, data_dir);
  const campaign::Manifest m = campaign::read_manifest(manifest_path, data_dir);
  const fs::path work = opt.work.empty() ? fs::path("runs") / m.name : fs::path(opt.work);
  const fs::path output = opt.output.empty() ? fs::path("reports") / m.name : fs::path(opt.output);
  if (!(opt.rate > 0)) throw UsageError("--rate must be positive");

  std::vector<campaign::CasePlan> plans;
  double total_cost = 0;
  for (const auto& c : m.cases) {
    plans.push_back(campaign::plan_case(m, c, work));
    total_cost += plans.back().cost;
  }
  const std::size_t n = plans.size();

  if (opt.dry_run) {
    ordered_json jc = ordered_json::array();
    if (!opt.json)
      std::printf("campaign %s (%s): %zu cases, manifest %s (sha256 %.12s)\n", m.name.c_str(), m.title.c_str(), n,
                  manifest_path.c_str(), m.sha256.c_str());
    double pending = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = plans[i];
      const auto& c = *p.spec;
      std::string state = "import";
      if (c.simulated) {
        const auto r = campaign::check_trajectory(p);
        state = opt.resimulate || r.state != campaign::Reuse::kReusable ? "simulate" : "reuse";
        if (r.state == campaign::Reuse::kForeign) state = "blocked: " + p.trajectory.string() + " " + r.reason;
        if (state == "simulate") pending += p.cost;
      }
      ordered_json e;
      e["name"] = c.name;
      e["kind"] = c.simulated ? c.preset : "dump";
      e["in_fit"] = c.in_fit;
      e["action"] = state;
      if (c.simulated) {
        e["aspect_ratio"] = p.aspect_ratio;
        e["bodies"] = p.bodies;
        e["grain_spheres"] = p.bodies * p.spheres_per_body;
        e["steps"] = p.steps;
        e["frames"] = p.frames;
        e["grain_sphere_steps"] = p.cost;
        e["estimated_seconds"] = p.cost / opt.rate;
      } else {
        e["dump_bytes"] = p.dump_bytes;
      }
      jc.push_back(e);
      if (!opt.json) {
        if (c.simulated)
          std::printf("  %2zu %-22s %-4s R = %-4g N_p = %-5lld steps = %-9lld %.3g sphere-steps  ~%s  %s%s\n", i + 1,
                      c.name.c_str(), c.preset.c_str(), p.aspect_ratio, static_cast<long long>(p.bodies),
                      static_cast<long long>(p.steps), p.cost, hms(p.cost / opt.rate).c_str(), state.c_str(),
                      c.in_fit ? "" : " (not in the fit)");
        else
          std::printf("  %2zu %-22s dump %zu file(s), %.3g MB  %s%s\n", i + 1, c.name.c_str(), c.dumps.size(),
                      p.dump_bytes / 1e6, state.c_str(), c.in_fit ? "" : " (not in the fit)");
      }
    }
    if (opt.json) {
      ordered_json j;
      j["campaign"] = m.name;
      j["manifest"] = {{"path", manifest_path.string()}, {"sha256", m.sha256}};
      j["cases"] = jc;
      j["grain_sphere_steps"] = total_cost;
      j["pending_grain_sphere_steps"] = pending;
      j["rate"] = opt.rate;
      j["estimated_seconds"] = pending / opt.rate;
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("total %.4g grain-sphere steps (%.4g to simulate): about %s at %.3g grain-sphere steps/s -> %s\n",
                  total_cost, pending, hms(pending / opt.rate).c_str(), opt.rate, output.c_str());
    }
    return;
  }

  fs::create_directories(work);
  // Remaining simulation cost, for the ETA; analyses are small next to it.
  double remaining = 0;
  std::vector<bool> to_simulate(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = plans[i];
    if (!p.spec->simulated) continue;
    const auto r = campaign::check_trajectory(p);
    if (r.state == campaign::Reuse::kForeign)
      throw DataError(p.trajectory.string() + ": " + r.reason +
                      "; it is not a work file of this campaign: move it away or choose another --work");
    to_simulate[i] = opt.resimulate || r.state != campaign::Reuse::kReusable;
    if (to_simulate[i]) remaining += p.cost;
    if (r.state == campaign::Reuse::kStale)
      std::fprintf(stderr, "rodflow reproduce: %s will be re-simulated: %s\n", p.trajectory.c_str(), r.reason.c_str());
  }
  double rate = opt.rate, measured_cost = 0, measured_seconds = 0;
  auto progress = [&](std::size_t i, const std::string& stage) {
    std::fprintf(stderr, "[reproduce %zu/%zu] %s: %s  elapsed %s  ETA %s\n", i + 1, n, plans[i].spec->name.c_str(),
                 stage.c_str(), hms(clock.seconds()).c_str(), hms(remaining / rate).c_str());
  };
  std::vector<std::string> thread_args;
  if (opt.threads >= 0) thread_args = {"--threads", std::to_string(opt.threads)};

  std::vector<CaseRun> runs(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = plans[i];
    const auto& c = *p.spec;
    CaseRun& run = runs[i];
    const std::string what = m.path.string() + ": case '" + c.name + "'";
    if (c.simulated) {
      if (!fs::exists(p.scene_file) || read_text(p.scene_file) != p.scene_toml)
        write_text_atomically(p.scene_file, p.scene_toml);
      if (to_simulate[i]) {
        char stage[160];
        std::snprintf(stage, sizeof stage, "simulate (%s, R = %g, %lld bodies, %lld steps, %.3g grain-sphere steps)",
                      c.preset.c_str(), p.aspect_ratio, static_cast<long long>(p.bodies),
                      static_cast<long long>(p.steps), p.cost);
        progress(i, stage);
        const Stopwatch sw;
        std::vector<std::string> args{"simulate", p.scene_file.string(), "-o", p.trajectory.string(), "--json"};
        args.insert(args.end(), thread_args.begin(), thread_args.end());
        const fs::path log = work / (c.name + ".simulate.json");
        run_self(args, log, what);
        run.produce_seconds = sw.seconds();
        run.source = "simulated";
        const ordered_json j = read_json(log, "rodflow simulate --json");
        run.rate = j.value("grain_sphere_steps_per_second", 0.0);
        measured_cost += p.cost;
        measured_seconds += run.produce_seconds;
        remaining -= p.cost;
        rate = measured_cost / std::max(1e-9, measured_seconds);  // includes set-up and output
      } else {
        progress(i, "reuse " + p.trajectory.string() + " (complete, same scene sha256)");
        run.source = "reused";
        // What the run that made it cost, when its `rodflow simulate --json` output is there.
        try {
          const ordered_json j = ordered_json::parse(read_text(work / (c.name + ".simulate.json")));
          run.earlier_seconds = j.value("wall_seconds", 0.0);
          run.rate = j.value("grain_sphere_steps_per_second", 0.0);
        } catch (const std::exception&) {
          run.earlier_seconds = 0;
        }
      }
    } else {
      progress(i, "import " + std::to_string(c.dumps.size()) + " dump file(s)");
      const Stopwatch sw;
      std::vector<std::string> args{"import", "liggghts"};
      for (const auto& d : c.dumps) args.push_back(d.string());
      args.insert(args.end(), {"-o", p.trajectory.string(), "--json"});
      const auto extra = campaign::to_arguments(c.import);
      args.insert(args.end(), extra.begin(), extra.end());
      run_self(args, work / (c.name + ".import.json"), what);
      run.produce_seconds = sw.seconds();
      run.source = "imported";
    }
    progress(i, "analyze");
    const Stopwatch sw;
    std::vector<std::string> args{"analyze", p.trajectory.string(), "-o", p.analysis.string(), "--json"};
    const auto extra = campaign::to_arguments(c.analysis);
    args.insert(args.end(), extra.begin(), extra.end());
    const fs::path log = work / (c.name + ".analyze.json");
    run_self(args, log, what);
    run.analyze_seconds = sw.seconds();
    run.analysis = read_json(log, "rodflow analyze --json");
  }

  // Fit over the cases with fit = true, report over all.
  std::fprintf(stderr, "[reproduce] fit and report  elapsed %s\n", hms(clock.seconds()).c_str());
  const Stopwatch fit_clock;
  const fs::path fit_json = work / "fit.json";
  std::vector<std::string> fit_args{"fit"};
  for (const auto& p : plans)
    if (p.spec->in_fit) fit_args.push_back(p.analysis.string());
  fit_args.insert(fit_args.end(), {"-o", fit_json.string()});
  const auto fit_extra = campaign::to_arguments(m.fit);
  fit_args.insert(fit_args.end(), fit_extra.begin(), fit_extra.end());
  run_self(fit_args, work / "fit.out", m.path.string() + ": fit");
  const ordered_json fit = read_json(fit_json, "rodflow fit");
  // The systematic uncertainty of b from the shear-rate derivative (paper: not stated): the fit
  // cases analysed again with each other --derivative method and fitted alike; the report puts
  // these b beside the main one.
  std::string main_method = "inslice";
  for (std::size_t i = 0; i < plans.size(); ++i)
    if (plans[i].spec->in_fit && runs[i].analysis.contains("derivative") && runs[i].analysis["derivative"].is_string()) {
      main_method = runs[i].analysis["derivative"].get<std::string>();
      break;
    }
  std::vector<std::string> derivative_fits;
  for (const char* method : {"inslice", "central", "spline"}) {
    if (method == main_method || std::none_of(plans.begin(), plans.end(), [](const auto& p) { return p.spec->in_fit; }))
      continue;
    std::fprintf(stderr, "[reproduce] b with --derivative %s  elapsed %s\n", method, hms(clock.seconds()).c_str());
    std::vector<std::string> args{"fit"};
    for (const auto& p : plans) {
      if (!p.spec->in_fit) continue;
      const fs::path out = work / (p.spec->name + "." + method + ".analysis.h5");
      std::vector<std::string> a{"analyze", p.trajectory.string(), "-o", out.string(), "--json"};
      const auto extra = campaign::to_arguments(p.spec->analysis);
      for (std::size_t k = 0; k < extra.size(); ++k) {
        if (extra[k] == "--derivative") {  // replaced by this method
          ++k;
          continue;
        }
        a.push_back(extra[k]);
      }
      a.insert(a.end(), {"--derivative", method});
      run_self(a, work / (p.spec->name + "." + method + ".analyze.json"), p.spec->name + ": analyze --derivative " + method);
      args.push_back(out.string());
    }
    const fs::path out = work / (std::string("fit.") + method + ".json");
    args.insert(args.end(), {"-o", out.string()});
    args.insert(args.end(), fit_extra.begin(), fit_extra.end());
    run_self(args, work / (std::string("fit.") + method + ".out"), m.path.string() + ": fit --derivative " + method);
    derivative_fits.push_back(std::string(method) + "=" + out.string());
  }
  const double fit_seconds = fit_clock.seconds();

  const Stopwatch report_clock;
  const fs::path staged = work / "report";
  std::vector<std::string> report_args{"report", "--fit", fit_json.string()};
  for (const auto& p : plans) report_args.push_back(p.analysis.string());
  for (const auto& d : derivative_fits) report_args.insert(report_args.end(), {"--fit-derivative", d});
  report_args.insert(report_args.end(), {"-o", staged.string(), "--title", m.title, "--json"});
  run_self(report_args, work / "report.json", m.path.string() + ": report");
  const ordered_json report_summary = read_json(work / "report.json", "rodflow report --json");
  const double report_seconds = report_clock.seconds();

  // The campaign's own page section and table, then the directory into place as a whole.
  const double wall = clock.seconds();
  std::ostringstream csv, md;
  csv << "case,kind,in_fit,source,aspect_ratio,bodies,grain_spheres,steps,grain_sphere_steps,produce_seconds,"
         "analyze_seconds,grain_sphere_steps_per_second,earlier_simulate_seconds\n";
  md << "\n## Campaign\n\n";
  md << "Written by `rodflow reproduce`: every case ran through the subcommands (`rodflow scene` library, `rodflow "
        "simulate`, `rodflow import liggghts`, `rodflow analyze`, `rodflow fit`, `rodflow report`) spawned from the "
        "same binary; their outputs are in the work directory.\n\n";
  md << "- campaign: `" << m.name << "` (" << m.title << ")\n";
  md << "- manifest: `" << manifest_path.string() << "`, sha256 `" << m.sha256 << "`\n";
  md << "- work directory: `" << work.string() << "`\n";
  md << "- command line: `" << command_line() << "`\n";
  md << "- wall time: " << fmt("%.1f", wall) << " s in all (fit " << fmt("%.1f", fit_seconds) << " s, report "
     << fmt("%.1f", report_seconds) << " s)\n";
  double sum_cost = 0, simulated_cost = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum_cost += plans[i].cost;
    if (runs[i].source == "simulated") simulated_cost += plans[i].cost;
  }
  md << "- cost: " << fmt("%.4g", sum_cost) << " grain-sphere steps in the campaign, " << fmt("%.4g", simulated_cost)
     << " simulated at this run\n\n";
  md << "| case | kind | in fit | trajectory | R | N_p | steps | grain-sphere steps | simulate/import s | analyze s | "
        "grain-sphere steps/s |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = plans[i];
    const auto& c = *p.spec;
    const auto& r = runs[i];
    const std::string kind = c.simulated ? c.preset : "dump";
    const std::string R = c.simulated ? fmt("%g", p.aspect_ratio) : "";
    const std::string bodies = c.simulated ? std::to_string(p.bodies) : "";
    const std::string steps = c.simulated ? std::to_string(p.steps) : "";
    const std::string cost = c.simulated ? fmt("%.4g", p.cost) : "";
    const std::string rate_s = r.rate > 0 ? fmt("%.3g", r.rate) : "";
    const std::string produce =
        r.source != "reused" ? fmt("%.1f", r.produce_seconds)
                             : (r.earlier_seconds > 0 ? "0 (reused; simulated in " + fmt("%.1f", r.earlier_seconds) + ")"
                                                      : "0 (reused)");
    md << "| " << c.name << " | " << kind << " | " << (c.in_fit ? "yes" : "no") << " | " << r.source << " | " << R
       << " | " << bodies << " | " << steps << " | " << cost << " | " << produce << " | "
       << fmt("%.1f", r.analyze_seconds) << " | " << rate_s << " |\n";
    csv << c.name << "," << kind << "," << (c.in_fit ? 1 : 0) << "," << r.source << "," << R << "," << bodies << ","
        << (c.simulated ? std::to_string(p.bodies * p.spheres_per_body) : "") << "," << steps << "," << cost << ","
        << fmt("%.3f", r.source == "reused" ? 0.0 : r.produce_seconds) << "," << fmt("%.3f", r.analyze_seconds) << ","
        << rate_s << "," << (r.earlier_seconds > 0 ? fmt("%.3f", r.earlier_seconds) : "") << "\n";
  }
  md << "\nThe manifest as run:\n\n```toml\n" << read_text(manifest_path) << "```\n";

  report::DirectoryOutput out(output);
  fs::copy(staged, out.path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  write_text_atomically(out.path() / "report.md", read_text(staged / "report.md") + md.str());
  write_text_atomically(out.path() / "campaign.csv", csv.str());
  out.commit();

  std::size_t simulated = 0, reused = 0, imported = 0;
  for (const auto& r : runs) {
    simulated += r.source == "simulated";
    reused += r.source == "reused";
    imported += r.source == "imported";
  }
  if (opt.json) {
    ordered_json j;
    j["campaign"] = m.name;
    j["output"] = output.string();
    j["work"] = work.string();
    j["manifest"] = {{"path", manifest_path.string()}, {"sha256", m.sha256}};
    j["fit_line"] = fit.value("summary", "");
    j["b"] = fit.value("b", 0.0);
    j["b_ci95"] = fit["b_ci95"];
    j["simulated"] = simulated;
    j["reused"] = reused;
    j["imported"] = imported;
    ordered_json jc = ordered_json::array();
    for (std::size_t i = 0; i < n; ++i)
      jc.push_back({{"name", plans[i].spec->name},
                    {"source", runs[i].source},
                    {"in_fit", plans[i].spec->in_fit},
                    {"grain_sphere_steps", plans[i].cost},
                    {"produce_seconds", runs[i].produce_seconds},
                    {"analyze_seconds", runs[i].analyze_seconds},
                    {"S", runs[i].analysis.value("S", ordered_json())},
                    {"k", runs[i].analysis.value("k", ordered_json())},
                    {"kinematic_slices", runs[i].analysis.value("kinematic_slices", 0)},
                    {"orientation_slices", runs[i].analysis.value("orientation_slices", 0)}});
    j["cases"] = jc;
    j["figures"] = report_summary.value("figures", 0);
    j["figures_rendered"] = report_summary.value("figures_rendered", 0);
    j["wall_seconds"] = wall;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << fit.value("summary", "") << "\n";
  print_csv_table(output / "cases.csv", std::cout);
  std::printf("reproduce %s: %zu cases (%zu simulated, %zu reused, %zu imported), %.4g grain-sphere steps simulated, "
              "%d figures (%d rendered), %.1f s -> %s\n",
              m.name.c_str(), n, simulated, reused, imported, simulated_cost, report_summary.value("figures", 0),
              report_summary.value("figures_rendered", 0), wall, output.c_str());
}

}  // namespace

void register_reproduce(CLI::App& root) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "reproduce", "Run a campaign (simulate/import, analyze, fit, report): the paper's reproduction");
  cmd->add_option("--campaign", opt->campaign, "quick | paper | FILE.toml (docs/campaign.md)")->capture_default_str();
  cmd->add_option("-o,--output", opt->output, "report directory (default reports/<campaign>/; replaced as a whole)");
  cmd->add_option("--work", opt->work, "work directory for scenes, trajectories, analyses (default runs/<campaign>/)");
  cmd->add_option("--threads", opt->threads, "OpenMP threads of each simulation (default: the scene's)");
  cmd->add_option("--rate", opt->rate, "grain-sphere steps/s assumed for the ETA until a run is measured")
      ->capture_default_str();
  cmd->add_flag("--dry-run", opt->dry_run, "list the cases, what would run and the estimated cost; run nothing");
  cmd->add_flag("--resimulate", opt->resimulate, "simulate every case even when its trajectory is reusable");
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  cmd->callback([opt] { run_reproduce(*opt); });
}

}  // namespace rodflow::tools
