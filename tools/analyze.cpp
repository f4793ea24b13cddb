// rodflow analyze TRAJ -o OUT.h5 (or DUMP... -o OUT.h5: LIGGGHTS dumps imported in memory, no
// trajectory file unless --save-trajectory): the per-case analysis of one case's frames
// (pipeline/case_input.h) into the analysis file of docs/analysis-file.md (atomic), optional CSV
// tables, and a one-line summary (or JSON) with the global S, theta_bar, k, the number of usable
// slices and the drift test's summary (analysis/drift_test.h). Notices (defaults taken because
// the trajectory lacks a scene key) go to stderr.
#include <cmath>
#include <optional>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/analysis/analysis_file.h"
#include "rodflow/analysis/profile_listing.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/io/liggghts_import.h"
#include "rodflow/pipeline/case_input.h"
#include "rodflow/scene/scene.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/version.h"

namespace rodflow::tools {
namespace {

// Dump input: several inputs, a pattern, or one file that reads as a dump (io::is_dump_file);
// else one trajectory.
bool is_dump_input(const std::vector<std::string>& inputs) {
  if (inputs.size() > 1) return true;
  const std::filesystem::path p = inputs.front();
  std::error_code ec;
  if (!std::filesystem::exists(p, ec)) return p.filename().string().find_first_of("*?[") != std::string::npos;
  return io::is_dump_file(p);
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void register_analyze(CLI::App& root) {
  struct Options {
    std::vector<std::string> inputs;  // a trajectory, or dump files and patterns
    std::string output, csv, scene, save_trajectory, window = "auto", order = "planar", derivative = "inslice";
    DumpFlags dump;
    std::string strain_kinematic = "auto", strain_orientation = "auto";
    double shear_start = std::numeric_limits<double>::quiet_NaN();  // unset
    analysis::AnalysisOptions a;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("analyze", "Slice profiles, orientation statistics, zones and transient of one trajectory");
  cmd->add_option("input", opt->inputs,
                  "trajectory .h5 (minimal_dem or an import), or LIGGGHTS dump files (plain or .gz, or quoted "
                  "patterns such as 'run/dump.cs.*.txt'), read as `rodflow import liggghts` reads them, in memory")
      ->required();
  cmd->add_option("-o,--output", opt->output, "analysis file (.h5), written atomically")->required();
  cmd->add_option("--slice", opt->a.slice, "slice thickness, d")->capture_default_str();
  cmd->add_option("--bulk", opt->a.bulk, "sidewall margin of the bulk filter, d (ignored without sidewalls)")->capture_default_str();
  cmd->add_option("--shear-start", opt->shear_start,
                  "time the drive started (default: the trajectory's scene, else --scene's settle_time, else from the "
                  "wall motion: the first frame in which a wall moves along x)");
  cmd->add_option("--scene", opt->scene,
                  "scene TOML supplying keys the trajectory lacks (settle_time, aspect_ratio, ly, v_tilde, mu_p, mu_w, "
                  "m_tilde, psi_deg, seed, kind); for dump input also as `rodflow import liggghts --scene`");
  cmd->add_option("--save-trajectory", opt->save_trajectory,
                  "dump input: also write the trajectory, exactly as `rodflow import liggghts -o` would (atomically)");
  add_dump_options(cmd, opt->dump);
  cmd->add_option("--window-start", opt->window, "start of the averaging window: a time, or auto")->capture_default_str();
  cmd->add_option("--window-strain", opt->a.auto_window_strain, "auto window: global strain to reach first")->capture_default_str();
  cmd->add_option("--strain-kinematic", opt->strain_kinematic,
                  "local strain for kinematic_ok (0 accepts all), or auto: the paper's 5 when a slice reaches it, else "
                  "half the largest local strain of the run")
      ->capture_default_str();
  cmd->add_option("--strain-orientation", opt->strain_orientation,
                  "local strain for orientation_ok (0 accepts all), or auto: the paper's 10 when a slice reaches it, "
                  "else half the largest local strain (not below the kinematic threshold)")
      ->capture_default_str();
  cmd->add_option("--order-parameter", opt->order, "S definition: planar | director3d | qtensor")->capture_default_str();
  cmd->add_option("--derivative", opt->derivative, "dv_x/dz: inslice | central | spline")->capture_default_str();
  cmd->add_option("--theta-bins", opt->a.theta_bins, "bins of pdf(theta) over (-90, 90] (even)")->capture_default_str();
  cmd->add_option("--transverse-bin", opt->a.transverse_bin, "bin width of the transverse profiles, d")->capture_default_str();
  cmd->add_option("--min-bodies", opt->a.min_bodies, "bodies per frame a slice needs to be used")->capture_default_str();
  cmd->add_option("--min-blocks", opt->a.min_blocks, "fewest time blocks behind an error bar (caps the block length)")
      ->capture_default_str();
  cmd->add_option("--drift-threshold", opt->a.drift_threshold,
                  "drift test: a slice drifts when |z| of second minus first window half exceeds this, for S or k")
      ->capture_default_str();
  cmd->add_option("--group", opt->a.group, "the case this trajectory is a realisation of (recorded in /parameters)");
  cmd->add_option("--replica", opt->a.replica, "its replica number, 1-based (recorded in /parameters; needs --group)");
  cmd->add_option("--csv", opt->csv, "also write the tables as CSV into this directory");
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  cmd->callback([opt] {
    const Stopwatch clock;
    analysis::AnalysisOptions o = opt->a;
    if (!analysis::from_string(opt->order, &o.order))
      throw UsageError("unknown order parameter '" + opt->order + "' (expected planar, director3d or qtensor)");
    if (!analysis::from_string(opt->derivative, &o.derivative))
      throw UsageError("unknown derivative '" + opt->derivative + "' (expected inslice, central or spline)");
    if (!std::isnan(opt->shear_start)) o.shear_start = opt->shear_start;
    // "auto" or a number.
    const auto number_or_auto = [](const std::string& text, const char* option, std::optional<double>* out) {
      if (text == "auto") return;
      try {
        std::size_t used = 0;
        *out = std::stod(text, &used);
        if (used != text.size()) throw std::invalid_argument("trailing text");
      } catch (const std::exception&) {
        throw UsageError(std::string(option) + " must be a number or 'auto' (got '" + text + "')");
      }
    };
    number_or_auto(opt->window, "--window-start", &o.window_start);
    number_or_auto(opt->strain_kinematic, "--strain-kinematic", &o.strain_kinematic);
    number_or_auto(opt->strain_orientation, "--strain-orientation", &o.strain_orientation);
    std::string why;
    if (!o.IsValid(&why)) throw UsageError(why);
    const bool dumps = is_dump_input(opt->inputs);
    if (!dumps && (opt->dump.any_given() || !opt->save_trajectory.empty()))
      throw UsageError("--save-trajectory and the dump options (--dt, --units, --spheres-per-clump, ...) apply to "
                       "LIGGGHTS dump input; " + opt->inputs.front() + " is a trajectory");
    std::string input = opt->inputs.front();
    io::ImportOptions dump_options;
    if (dumps) {
      dump_options = opt->dump.import_options(opt->inputs, opt->scene);
      dump_options.output = opt->save_trajectory;
      if (!dump_options.IsValid(&why)) throw UsageError(why);
      for (const auto& p : dump_options.inputs) require_input_file(p);
      input.clear();
      for (const auto& p : dump_options.inputs) input += (input.empty() ? "" : " ") + p.string();
    } else {
      require_input_file(input);
    }
    if (!opt->scene.empty()) require_input_file(opt->scene);
    prepare_output_directory(opt->output, notice_line);
    if (!opt->save_trajectory.empty()) prepare_output_directory(opt->save_trajectory, notice_line);
    const OutputLock lock(opt->output);  // one writer per output, from the start of the run
    if (!opt->scene.empty()) (void)scene::load_file(opt->scene);  // validated exactly as simulate validates it
    pipeline::CaseInput in;
    if (dumps) {
      dump_options.warn = [](const std::string& m) { std::fprintf(stderr, "rodflow: %s\n", m.c_str()); };
      in.dumps = dump_options;
    } else {
      in.trajectory = input;
    }
    in.scene = opt->scene;
    analysis::AnalysisFileWriter output(opt->output);  // opened while the case is analysed
    const pipeline::CaseOutcome outcome = pipeline::analyze_case(in, o);
    const analysis::CaseResult& r = outcome.result;
    const schema::TrajectoryHeader& header = outcome.header;
    for (const auto& n : r.setup.notices) std::fprintf(stderr, "rodflow: notice: %s\n", n.c_str());
    output.write(r, header, {input, command_line(), kVersion, utc_timestamp()});
    if (!opt->csv.empty()) analysis::write_analysis_csv(opt->csv, r);
    const auto& g = r.global;
    const double seconds = clock.seconds();
    if (opt->json) {
      nlohmann::ordered_json j;
      j["trajectory"] = input;
      j["output"] = opt->output;
      if (!o.group.empty()) j["group"] = o.group;
      if (o.replica > 0) j["replica"] = o.replica;
      j["order_parameter"] = opt->order;
      j["derivative"] = opt->derivative;
      j["S"] = number_or_null(g.S);
      j["S_err"] = number_or_null(g.S_err);
      j["S_planar"] = number_or_null(g.S_planar);
      j["S_director3d"] = number_or_null(g.S_director3d);
      j["S_qtensor"] = number_or_null(g.S_qtensor);
      j["theta_bar"] = number_or_null(g.theta_bar);
      j["theta_bar_err"] = number_or_null(g.theta_bar_err);
      j["k"] = number_or_null(g.k);
      j["k_err"] = number_or_null(g.k_err);
      j["slices"] = r.profiles.z.size();
      j["kinematic_slices"] = g.kinematic_slices;
      j["orientation_slices"] = g.orientation_slices;
      j["window_frames"] = g.window_frames;
      j["drift"] = {{"threshold", o.drift_threshold},
                    {"tested_slices", g.drift.tested},
                    {"flagged_slices", g.drift.flagged},
                    {"max_abs_z", number_or_null(g.drift.max_abs_z)},
                    {"admitted_tested_slices", g.drift.admitted_tested},
                    {"admitted_flagged_slices", g.drift.admitted_flagged},
                    {"admitted_max_abs_z", number_or_null(g.drift.admitted_max_abs_z)}};
      j["shear_start"] = r.setup.shear_start;
      j["shear_start_source"] = analysis::to_string(r.setup.shear_start_source);
      j["window_start"] = r.setup.window_start;
      j["strain_kinematic"] = {{"threshold", r.setup.strain_kinematic},
                               {"source", analysis::to_string(r.setup.strain_kinematic_source)}};
      j["strain_orientation"] = {{"threshold", r.setup.strain_orientation},
                                 {"source", analysis::to_string(r.setup.strain_orientation_source)}};
      j["max_strain"] = number_or_null(r.setup.max_strain);
      j["localized"] = r.zones.localized;
      j["creep_lambda"] = number_or_null(r.zones.creep_lambda);
      j["slip_velocity"] = number_or_null(r.zones.slip_velocity);
      j["seconds"] = seconds;
      j["notices"] = r.setup.notices;
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("S = %.4f +- %.4f (%s), theta_bar = %.2f +- %.2f deg, k = %.4f +- %.4f over %zu kinematic slices "
                "(%zu orientation, %zu in all), %zu frames in the window -> %s\n",
                g.S, g.S_err, opt->order.c_str(), g.theta_bar, g.theta_bar_err, g.k, g.k_err, g.kinematic_slices,
                g.orientation_slices, r.profiles.z.size(), g.window_frames, opt->output.c_str());
    std::printf("drift test (|z| > %g between the window halves): %zu of %zu tested slices flagged, max |z| = %.2f; "
                "admitted slices: %zu of %zu flagged, max |z| = %.2f\n",
                o.drift_threshold, g.drift.flagged, g.drift.tested, g.drift.max_abs_z, g.drift.admitted_flagged,
                g.drift.admitted_tested, g.drift.admitted_max_abs_z);
    std::fputs(analysis::profile_listing(r).c_str(), stdout);
  });
}

}  // namespace rodflow::tools
