// Study 2 of `rodflow bench accuracy`: statistics against run length (see accuracy_statistics.h).
#include "rodflow/bench/accuracy_statistics.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "rodflow/bench/engine_run.h"
#include "rodflow/bench/report_section.h"
#include "rodflow/bench/stability.h"
#include "rodflow/common/error.h"
#include "rodflow/version.h"

namespace rodflow::bench {

namespace fs = std::filesystem;
using report::format_value;

namespace {

// The quick campaign's trajectories (not its .analysis.h5 files) in runs/quick below the working
// directory; empty when there are none. *origin says where they came from.
std::vector<std::string> campaign_trajectories(std::string* origin) {
  for (const fs::path& dir : {fs::path("runs/quick")}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<std::string> trajs;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".h5" && e.path().stem().extension() != ".analysis") trajs.push_back(e.path().string());
    if (!trajs.empty()) {
      *origin = "the quick campaign (" + dir.string() + ")";
      return trajs;
    }
  }
  return {};
}

struct OwnCase {
  std::string trajectory, origin;
  double wall_rate = NAN;  // wall seconds per simulated time unit
};

// The shipped LIGGGHTS downscaled cell (Lx = 21, Ly = 10, 500 R = 2 clumps) run here; another
// cell length lx keeps the bed (500 lx / 21 clumps); replica k > 0 is seed k, named cs_R2.r<k>
// (with the length in the name when it is not 21).
OwnCase run_own_case(const StatisticsOptions& o, const fs::path& work, double lx = 21.0, int replica = 0) {
  scene::Scene s = downscaled_cell(scene::Kind::kCs, 2.0, lx, 10.0, 4.93, o.quick ? 10.0 : 40.0);
  s.n_particles = std::llround(500.0 * lx / 21.0);
  s.output_interval = 0.1;
  if (replica > 0) s.seed = replica;
  s = scene::resolve(s);
  std::string name = "cs_R2";
  if (lx != 21.0) name += "_Lx" + format_value(lx, 4);
  if (replica > 0) name += ".r" + std::to_string(replica);
  const nlohmann::json j = simulate_scene(s, work, name, o.threads, "bench accuracy");
  OwnCase c;
  c.trajectory = j["trajectory"].get<std::string>();
  c.wall_rate = j["wall_seconds"].get<double>() / j["time"].get<double>();
  std::ostringstream os;
  os << name << " run here (CS, R = 2, " << s.n_particles << " clumps, Lx = " << s.lx << ", Ly = " << s.ly
     << ", seed " << s.seed << ", settle " << s.settle_time << " + shear " << s.run_time << ", frames every "
     << s.output_interval << ", dt = " << s.dt << "; " << format_value(j["wall_seconds"].get<double>(), 3)
     << " wall s)";
  c.origin = os.str();
  return c;
}

// The campaign's `rodflow simulate --json` summary beside a trajectory gives its wall rate (NaN: none).
double summary_wall_rate(const fs::path& trajectory) {
  const fs::path summary = fs::path(trajectory).replace_extension(".simulate.json");
  if (!fs::exists(summary)) return NAN;
  std::ifstream in(summary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_object() && j.contains("wall_seconds") && j.contains("time") && j["wall_seconds"].is_number() &&
      j["time"].is_number())
    return j["wall_seconds"].get<double>() / j["time"].get<double>();
  return NAN;
}

analysis::AnalysisOptions study_analysis() {
  analysis::AnalysisOptions base;
  base.strain_kinematic = 1.0;  // downscaled, short runs: the paper's 5 and 10 leave no slice
  base.strain_orientation = 2.0;
  return base;
}

// Mean and sample standard deviation of the finite values (NaN when none / fewer than 2).
void mean_and_spread(const std::vector<double>& x, double* mean, double* sd) {
  double sum = 0, n = 0;
  for (double v : x)
    if (std::isfinite(v)) sum += v, n += 1;
  *mean = n > 0 ? sum / n : NAN;
  double ss = 0;
  for (double v : x)
    if (std::isfinite(v)) ss += (v - *mean) * (v - *mean);
  *sd = n > 1 ? std::sqrt(ss / (n - 1)) : NAN;
}

double finite_mean(const std::vector<double>& x) {
  double m = 0, sd = 0;
  mean_and_spread(x, &m, &sd);
  return m;
}

}  // namespace

bool StatisticsOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  // 20 realisations already give the spread to about 16%; more only multiply the cost.
  if (replicas < 1 || replicas > 20) return fail("replicas must be 1 ... 20");
  if (cell_lengths.empty()) return fail("cell_lengths must list at least one Lx");
  for (double lx : cell_lengths)
    if (!(lx >= 5.0 && lx <= 200.0)) return fail("cell_lengths must be in [5, 200] d (the cell needs a few rod lengths)");
  if (threads < 0) return fail("threads must be >= 0");
  return true;
}

std::string realisation_group(const std::string& name) {
  const std::size_t dot = name.rfind(".r");
  if (dot == std::string::npos || dot + 2 >= name.size()) return name;
  for (std::size_t i = dot + 2; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return name;
  return name.substr(0, dot);
}

std::vector<RealisationGroup> group_realisations(const std::vector<WindowCase>& cases, double threads) {
  std::vector<RealisationGroup> groups;
  for (const WindowCase& c : cases) {
    if (c.empty()) continue;
    const std::string g = realisation_group(c[0].case_name);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const RealisationGroup& x) { return x.name == g; });
    if (it == groups.end()) it = groups.insert(groups.end(), RealisationGroup{g, {}, threads});
    it->replicas.push_back(c);
  }
  return groups;
}

std::vector<SpreadRow> realisation_spread(const std::vector<RealisationGroup>& groups, const std::vector<double>& fractions) {
  std::vector<SpreadRow> rows;
  for (const RealisationGroup& g : groups) {
    if (g.replicas.size() < 2) continue;
    for (double f : fractions) {
      std::vector<double> S, S_err, k, k_err, cost;
      for (const WindowCase& c : g.replicas)
        for (const WindowRow& r : c) {
          if (r.fraction != f) continue;
          S.push_back(r.global.S);
          S_err.push_back(r.global.S_err);
          k.push_back(r.global.k);
          k_err.push_back(r.global.k_err);
          cost.push_back(r.wall_seconds * g.threads);
        }
      if (S.empty()) continue;
      SpreadRow row;
      row.group = g.name;
      row.fraction = f;
      row.replicas = S.size();
      row.S_count = static_cast<std::size_t>(std::count_if(S.begin(), S.end(), [](double v) { return std::isfinite(v); }));
      row.k_count = static_cast<std::size_t>(std::count_if(k.begin(), k.end(), [](double v) { return std::isfinite(v); }));
      mean_and_spread(S, &row.S_mean, &row.S_spread);
      mean_and_spread(k, &row.k_mean, &row.k_spread);
      row.S_block_err = finite_mean(S_err);
      row.k_block_err = finite_mean(k_err);
      row.core_seconds = finite_mean(cost);
      rows.push_back(row);
    }
  }
  return rows;
}

report::Table spread_table(const std::vector<SpreadRow>& rows) {
  report::Table t;
  t.caption = "Realisations: spread between independent seeds against the block-averaged error of one realisation";
  t.header = {"group", "fraction", "realisations (with S, k)", "S mean", "S spread (sd)", "S block error", "k mean",
              "k spread (sd)", "k block error", "spread / block error (S, k)", "core s per realisation"};
  const auto num = [](double v, int digits = 3) { return std::isfinite(v) ? format_value(v, digits) : std::string("n/a"); };
  for (const SpreadRow& r : rows)
    t.rows.push_back({r.group, num(r.fraction),
                      std::to_string(r.replicas) + " (" + std::to_string(r.S_count) + ", " + std::to_string(r.k_count) + ")",
                      num(r.S_mean, 4), num(r.S_spread, 2),
                      num(r.S_block_err, 2), num(r.k_mean, 4), num(r.k_spread, 2), num(r.k_block_err, 2),
                      num(r.S_spread / r.S_block_err, 2) + ", " + num(r.k_spread / r.k_block_err, 2),
                      num(r.core_seconds, 3)});
  return t;
}

std::vector<fit::CollapseFitSummary> collapse_per_fraction(const std::vector<WindowCase>& cases,
                                                           const std::vector<double>& fractions) {
  std::vector<fit::CollapseFitSummary> b(fractions.size());
  if (cases.size() < 2) return b;
  fit::CollapseFitOptions fo;
  fo.bootstrap_samples = 200;
  for (std::size_t k = 0; k < fractions.size(); ++k) {
    std::vector<fit::CaseProfile> profiles;
    for (const auto& c : cases)
      for (const auto& r : c)
        if (r.fraction == fractions[k]) profiles.push_back(case_profile(r.result, r.case_name));
    if (profiles.size() >= 2) b[k] = fit::CollapseFit(fo).compute(profiles);
  }
  return b;
}

report::Table statistics_table(const std::vector<WindowCase>& cases, const std::vector<double>& fractions,
                               const std::vector<fit::CollapseFitSummary>& b) {
  report::Table t;
  t.caption = "Statistics against the averaging window (steady start to start + fraction of the steady part)";
  t.header = {"case", "fraction", "window", "frames", "run time needed", "wall s", "S", "theta_bar (deg)", "k",
              "kinematic slices", "analysis s", "b (all cases)"};
  for (const auto& c : cases)
    for (const auto& r : c) {
      std::string bcell = "–";
      for (std::size_t k = 0; k < fractions.size() && k < b.size(); ++k)
        if (fractions[k] == r.fraction && b[k].ok) bcell = b[k].BriefReport();
      const auto& g = r.global;
      t.rows.push_back({r.case_name, format_value(r.fraction, 3),
                        format_value(r.window_start, 4) + "–" + format_value(r.window_end, 4), std::to_string(r.frames),
                        format_value(r.run_time_needed, 4),
                        std::isfinite(r.wall_seconds) ? format_value(r.wall_seconds, 3) : "n/a", value_cell(g.S, g.S_err),
                        value_cell(g.theta_bar, g.theta_bar_err), value_cell(g.k, g.k_err),
                        std::to_string(g.kinematic_slices), format_value(r.analysis_seconds, 3), bcell});
    }
  return t;
}

report::Figure statistics_figure(const std::vector<WindowCase>& cases) {
  report::Figure f;
  f.name = "statistics_errors";
  f.title = "Statistical error against run cost";
  // The axis is wall time when every case with one has it (imported dumps have none and are left
  // out of the figure then); the table gives each row's own.
  bool wall_known = false;
  for (const auto& c : cases)
    for (const auto& r : c) wall_known = wall_known || std::isfinite(r.wall_seconds);
  f.x_label = wall_known ? "wall seconds of the run" : "simulated time of the run (wall time not recorded in the trajectories)";
  f.y_label = "standard error";
  f.log_x = f.log_y = true;
  for (const auto& c : cases) {
    const std::string name = c.empty() ? "" : c[0].case_name;
    report::Series sS = report::titled_series(c.empty() ? "" : name + " S_err", report::SeriesStyle::kLinesPoints);
    report::Series sk = sS, st = sS;
    sk.title = c.empty() ? "" : name + " k_err";
    st.title = c.empty() ? "" : name + " theta_bar_err / 100 deg";
    for (const auto& r : c) {
      const double x = wall_known ? r.wall_seconds : r.run_time_needed;  // NaN: not plotted
      auto push = [&](report::Series& s, double y) {
        if (std::isfinite(x) && std::isfinite(y) && y > 0) {
          s.x.push_back(x);
          s.y.push_back(y);
        }
      };
      push(sS, r.global.S_err);
      push(sk, r.global.k_err);
      push(st, r.global.theta_bar_err / 100.0);
    }
    f.series.insert(f.series.end(), {sS, st, sk});
  }
  return f;
}

void statistics_study(const StatisticsOptions& o, const fs::path& work, const fs::path& dir, std::ostream& md) {
  std::string why;
  if (!o.IsValid(&why)) throw UsageError("bench accuracy: " + why);
  std::vector<std::string> trajs = o.trajectories;
  std::string origin = "given with --trajectories";
  std::vector<double> wall_rates;  // per trajectory run here (NaN: from its .simulate.json)
  if (trajs.empty() && o.replicas == 1 && o.cell_lengths == StatisticsOptions{}.cell_lengths)
    trajs = campaign_trajectories(&origin);
  // OpenMP threads of the runs here (for core-seconds); campaign runs: all cores, their default.
  const double threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  if (trajs.empty()) {
    origin.clear();
    for (double lx : o.cell_lengths)
      for (int k = o.replicas > 1 ? 1 : 0; k <= (o.replicas > 1 ? o.replicas : 0); ++k) {
        const OwnCase own = run_own_case(o, work, lx, k);
        trajs.push_back(own.trajectory);
        wall_rates.push_back(own.wall_rate);
        origin += (origin.empty() ? "" : "; ") + own.origin;
      }
  }
  const analysis::AnalysisOptions base = study_analysis();
  std::vector<WindowCase> cases;
  std::string skipped;
  for (std::size_t i = 0; i < trajs.size(); ++i) {
    const std::string& p = trajs[i];
    try {
      const double rate = i < wall_rates.size() ? wall_rates[i] : summary_wall_rate(p);
      cases.push_back(window_study(p, kWindowFractions, base, rate));
    } catch (const Error& e) {  // e.g. a campaign trajectory still being written
      if (!o.trajectories.empty()) throw;
      skipped += std::string(" Skipped ") + e.what() + ".";
    }
  }
  if (cases.empty()) {
    std::fprintf(stderr, "bench accuracy: no usable campaign trajectory:%s\n", skipped.c_str());
    const OwnCase own = run_own_case(o, work);
    cases.push_back(window_study(own.trajectory, kWindowFractions, base, own.wall_rate));
    origin = own.origin + "." + skipped;
  } else if (!skipped.empty()) {
    origin += "." + skipped;
  }
  const std::vector<fit::CollapseFitSummary> b = collapse_per_fraction(cases, kWindowFractions);
  md << "## 2. Statistics against run length\n\n"
     << "Trajectories: " << origin << ". Each row analyses the window from the steady start (the analysis's automatic "
        "window start: global strain 10 or the driven run's midpoint) to start + fraction x (steady part), i.e. what a "
        "run stopped at the window's end gives; 'run time needed' counts from the first frame (settling included). "
        "Errors are block averages over time (analysis/block_average.h). Strain thresholds lowered to 1 (kinematic) "
        "and 2 (orientation) for these short downscaled runs."
     << (cases.size() < 2 ? " b needs >= 2 cases: pass several --trajectories (e.g. the quick campaign's)." : "") << "\n\n";
  add_table(dir, md, statistics_table(cases, kWindowFractions, b), "statistics.csv");
  add_figure(dir, md, statistics_figure(cases));
  const std::vector<SpreadRow> spread = realisation_spread(group_realisations(cases, threads), kWindowFractions);
  if (spread.empty()) return;
  md << "### Realisations\n\n"
     << "Cases named <case>.r<k> are realisations of one scene (independent seeds). Per group and window: the mean "
        "of S and k over the realisations, their spread between realisations (sample sd) beside the mean "
        "block-averaged error of one realisation (a ratio well above 1 means the block errors understate the "
        "realisation spread), and the core-seconds (wall seconds x "
     << threads << " threads) a run stopped at the window's end costs.\n\n";
  add_table(dir, md, spread_table(spread), "statistics_realisations.csv");
}

}  // namespace rodflow::bench
