// Study 2 of `rodflow bench accuracy`: statistics against run length (see accuracy_statistics.h).
#include "rodflow/bench/accuracy_statistics.h"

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

// The shipped LIGGGHTS downscaled cell (Lx = 21, Ly = 10, 500 R = 2 clumps) run here.
OwnCase run_own_case(const StatisticsOptions& o, const fs::path& work) {
  scene::Scene s = downscaled_cell(scene::Kind::kCs, 2.0, 21.0, 10.0, 4.93, o.quick ? 10.0 : 40.0);
  s.n_particles = 500;
  s.output_interval = 0.1;
  s = scene::resolve(s);
  const nlohmann::json j = simulate_scene(s, work, "cs_R2", o.threads, "bench accuracy");
  OwnCase c;
  c.trajectory = j["trajectory"].get<std::string>();
  c.wall_rate = j["wall_seconds"].get<double>() / j["time"].get<double>();
  std::ostringstream os;
  os << "one downscaled CS case run here (R = 2, " << s.n_particles << " clumps, Lx = " << s.lx << ", Ly = " << s.ly
     << ", settle " << s.settle_time << " + shear " << s.run_time << ", frames every " << s.output_interval << ", dt = "
     << s.dt << "; " << format_value(j["wall_seconds"].get<double>(), 3) << " wall s)";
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

}  // namespace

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
    report::Series sS{c.empty() ? "" : name + " S_err", {}, {}, {}, report::SeriesStyle::kLinesPoints};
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
  std::vector<std::string> trajs = o.trajectories;
  std::string origin = "given with --trajectories";
  double wall_rate = NAN;
  if (trajs.empty()) trajs = campaign_trajectories(&origin);
  if (trajs.empty()) {
    const OwnCase own = run_own_case(o, work);
    trajs.push_back(own.trajectory);
    wall_rate = own.wall_rate;
    origin = own.origin;
  }
  const analysis::AnalysisOptions base = study_analysis();
  std::vector<WindowCase> cases;
  std::string skipped;
  for (const auto& p : trajs) {
    try {
      const double rate = std::isnan(wall_rate) ? summary_wall_rate(p) : wall_rate;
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
}

}  // namespace rodflow::bench
