// rodflow fit: the per-case slopes and the global collapse fit of the paper's Eq. 2,
// omega = -(alpha/2) gdot with alpha = 1 - S^b (src/rodflow/fit/), from rodflow analysis files
// (CASE.analysis.h5) and/or CSV profile tables (docs/fit-csv.md), optionally listed in a manifest
// (fit/fit_inputs.h). Writes the fit result JSON (docs/fit-result.md, fit/fit_result_file.h)
// atomically and prints the fit line
//   b = 2.61 ± 0.05 (95% CI 2.50–2.72, jackknife-t over 12 realisations), chi2/dof 1.3, ...
// followed by b for the other S definitions, the spheres' k against 1/2, the functional forms'
// AIC and the comparison relations. Bad input: one line
// naming the file, exit 1; bad options: exit 2.
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/fit/fit_inputs.h"
#include "rodflow/fit/fit_result_file.h"
#include "rodflow/version.h"

namespace rodflow::tools {
namespace {

struct Options {
  std::vector<std::string> inputs;
  std::string manifest;
  std::string output;
  std::string order_parameter = "planar";
  std::string loss = "none";
  double loss_scale = 1.0;
  std::string residual = "absolute";
  double fixed_b = 0.0;  // 0: fit
  std::string ci_method = "jackknife-t";
  int bootstrap = 1000;
  std::uint64_t seed = 1;
  bool all_orientations = false;
  bool keep_drifting = false;
  bool json = false;
  bool verbose = false;
};

void run_fit(const Options& opt) {
  fit::CollapseFitOptions co;
  if (!fit::from_string(opt.order_parameter, &co.order_parameter))
    throw UsageError("--order-parameter: '" + opt.order_parameter + "' is not planar, director3d or qtensor");
  if (!fit::from_string(opt.loss, &co.loss)) throw UsageError("--loss: '" + opt.loss + "' is not none, huber or cauchy");
  if (!fit::from_string(opt.residual, &co.residual))
    throw UsageError("--residual: '" + opt.residual + "' is not absolute, relative or log");
  if (!fit::from_string(opt.ci_method, &co.interval) ||
      (co.interval != fit::CiMethod::kJackknifeT && co.interval != fit::CiMethod::kBootstrapT))
    throw UsageError("--ci-method: '" + opt.ci_method + "' is not jackknife-t or bootstrap-t");
  co.loss_scale = opt.loss_scale;
  if (opt.fixed_b != 0.0) co.fixed_b = opt.fixed_b;
  co.bootstrap_samples = opt.bootstrap;
  co.seed = opt.seed;
  co.require_orientation_ok = !opt.all_orientations;
  co.keep_drifting = opt.keep_drifting;
  std::string why;
  if (!co.IsValid(&why)) throw UsageError(why);

  std::vector<fit::CaseInput> inputs;
  if (!opt.manifest.empty()) inputs = fit::read_fit_manifest(opt.manifest);
  for (const auto& f : opt.inputs) inputs.push_back({f, "", fit::CaseProfile::kUnknown});
  if (inputs.empty()) throw UsageError("no cases: give analysis files (.h5), CSV tables (.csv) or --manifest");

  fit::LoadedCases loaded = fit::load_cases(inputs);
  const fit::FitRun run = fit::run_collapse_fits(std::move(loaded.cases), co);
  const fit::FitRequest request{opt.order_parameter, opt.loss,      opt.residual, opt.loss_scale,
                                opt.fixed_b,         opt.bootstrap, opt.seed};
  fit::FitProvenance provenance{kVersion, command_line(), utc_timestamp(), std::nullopt, loaded.inputs};
  if (!opt.manifest.empty()) provenance.manifest = fit::FitInputRecord{opt.manifest, sha256_file(opt.manifest), 0};
  const nlohmann::ordered_json j = fit::fit_result_json(run, request, provenance);
  fit::write_fit_result(opt.output, j);

  const auto& by_def = run.by_definition;
  const fit::CollapseFitSummary& best = by_def.front();
  const auto& relations = run.relations;
  if (opt.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << best.BriefReport() << "\n";
  for (std::size_t i = 1; i < by_def.size(); ++i)
    std::cout << "  " << fit::to_string(by_def[i].order_parameter) << ": " << by_def[i].BriefReport() << "\n";
  std::cout << "  " << best.spheres.BriefReport() << "\n";
  if (best.forms.preferred) {
    std::cout << "  functional forms (AIC weight):";
    for (const auto& f : best.forms.forms)
      std::cout << " " << fit::form_formula(f.form) << " " << (f.ok ? std::to_string(f.aic_weight).substr(0, 5) : "n/a");
    std::cout << "; preferred " << fit::form_formula(*best.forms.preferred)
              << (best.forms.decisive() ? "" : " (not decisive: dAIC to the next < 2)") << "\n";
  }
  std::cout << "  relations chi2/dof:";
  for (const auto& r : relations) {
    char buf[64];
    if (r.available)
      std::snprintf(buf, sizeof buf, " %s %.3g (collapse rms %.2g)", r.name.c_str(), r.chi2_dof, r.collapse_rms);
    else
      std::snprintf(buf, sizeof buf, " %s n/a", r.name.c_str());
    std::cout << buf;
  }
  std::cout << "\n";
  if (opt.verbose) {
    for (const auto& s : by_def) std::cerr << s.FullReport();
    return;
  }
  for (const auto& note : best.notes) std::cerr << "note: " << note << "\n";
}

}  // namespace

void register_fit(CLI::App& root) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "fit", "Fit omega = -k gdot per case and one b in alpha = 1 - S^b for all cases (paper Eq. 2)");
  cmd->add_option("cases", opt->inputs, "analysis files (.h5) and/or CSV profile tables (.csv, docs/fit-csv.md)");
  cmd->add_option("--manifest", opt->manifest, "TOML list of cases: cases = [...] and/or [[case]] file/name/aspect_ratio")
      ->check(CLI::ExistingFile);
  cmd->add_option("--order-parameter", opt->order_parameter, "S definition for b: planar | director3d | qtensor")
      ->capture_default_str();
  cmd->add_option("--loss", opt->loss, "robust loss: none | huber | cauchy")->capture_default_str();
  cmd->add_option("--loss-scale", opt->loss_scale, "scale of the robust loss, in units of the normalised residual")
      ->capture_default_str();
  cmd->add_option("--residual", opt->residual, "absolute | relative | log (Fig. 4 inset)")->capture_default_str();
  cmd->add_option("--fixed-b", opt->fixed_b, "evaluate at this b instead of fitting");
  cmd->add_option("--ci-method", opt->ci_method,
                  "error and 95% interval of b over realisations: jackknife-t | bootstrap-t")
      ->capture_default_str();
  cmd->add_option("--bootstrap", opt->bootstrap, "bootstrap-t samples (0: interval from the covariance)")
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "bootstrap seed")->capture_default_str();
  cmd->add_flag("--keep-drifting", opt->keep_drifting, "use slices that fail the drift test (steady_ok = 0)");
  cmd->add_flag("--all-orientations", opt->all_orientations,
                "use slices that are kinematic_ok but not orientation_ok in the collapse fit");
  cmd->add_option("-o,--output", opt->output, "fit result JSON (docs/fit-result.md)")->required();
  cmd->add_flag("--json", opt->json, "print the JSON instead of the summary");
  cmd->add_flag("--verbose,-v", opt->verbose, "print the full report of each fit on stderr");
  cmd->callback([opt] { run_fit(*opt); });
}

}  // namespace rodflow::tools
