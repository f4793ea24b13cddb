// rodflow report: the Markdown report, LaTeX and CSV tables and gnuplot figures of a fitted
// campaign (src/rodflow/report/report.h; docs/report.md; paper Figs. 2-5, Eq. 2):
//   rodflow report --fit fit.json CASE.analysis.h5... -o reports/NAME/
//                  [--fit-derivative central=fit_central.json ...] [--title T] [--json]
// Prints one summary line (or the summary as JSON). Bad input: one line naming the file, exit 1;
// bad options: exit 2.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/report/report.h"

namespace rodflow::tools {
namespace {

struct Options {
  std::string fit;
  std::vector<std::string> derivative_fits;  // METHOD=FILE
  std::vector<std::string> cases;
  std::string output;
  std::string title;
  bool json = false;
};

void run_report(const Options& opt) {
  report::ReportOptions ro;
  require_input_file(opt.fit);
  for (const auto& c : opt.cases) require_input_file(c);
  ro.fit = opt.fit;
  for (const std::string& s : opt.derivative_fits) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw UsageError("--fit-derivative: '" + s + "' is not METHOD=fit.json (METHOD: inslice, central, spline)");
    analysis::DerivativeMethod method;
    if (!analysis::from_string(s.substr(0, eq), &method))
      throw UsageError("--fit-derivative: '" + s.substr(0, eq) + "' is not inslice, central or spline");
    ro.derivative_fits.emplace_back(method, s.substr(eq + 1));
    require_input_file(ro.derivative_fits.back().second);
  }
  for (const auto& c : opt.cases) ro.cases.emplace_back(c);
  ro.output = opt.output;
  // A failed report leaves no trace: the output's folder is created (by the report) only on success.
  const auto folder = ro.output.parent_path();
  const bool new_folder = !folder.empty() && !std::filesystem::exists(folder);
  ro.title = opt.title;
  ro.command_line = command_line();
  const report::ReportSummary s = report::write_report(ro);
  if (new_folder) notice_line("created directory " + folder.string() + " for " + ro.output.string());
  if (opt.json) {
    nlohmann::ordered_json j;
    j["output"] = s.output.string();
    j["fit_line"] = s.fit_line;
    j["n_cases"] = s.n_cases;
    j["figures"] = s.figures;
    j["figures_rendered"] = s.figures_rendered;
    j["notices"] = s.notices;
    j["files"] = s.files;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << s.BriefReport() << "\n";
  for (const auto& n : s.notices) std::cerr << "rodflow: notice: " << n << "\n";
}

}  // namespace

void register_report(CLI::App& root) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "report", "Markdown report, LaTeX/CSV tables and gnuplot figures (paper Figs. 2-5) of a fit and its cases");
  cmd->add_option("--fit", opt->fit, "fit result JSON written by `rodflow fit`")->required();
  cmd->add_option("cases", opt->cases, "the case analysis files (.h5) the fit was made from")->required();
  cmd->add_option("-o,--output", opt->output, "report directory, e.g. reports/NAME/ (replaced as a whole)")->required();
  cmd->add_option("--fit-derivative", opt->derivative_fits,
                  "METHOD=fit.json: the same fit on analyses with --derivative METHOD (repeatable): b's systematic "
                  "uncertainty")
      ->allow_extra_args(false);  // one METHOD=FILE per occurrence: the case files stay positional
  cmd->add_option("--title", opt->title, "report title");
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  cmd->callback([opt] { run_report(*opt); });
}

}  // namespace rodflow::tools
