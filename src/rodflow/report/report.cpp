#include "rodflow/report/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "rodflow/analysis/analysis_file.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/report/case_spread.h"
#include "rodflow/report/case_table.h"
#include "rodflow/report/claim_inputs.h"
#include "rodflow/report/claims.h"
#include "rodflow/report/directory_output.h"
#include "rodflow/report/fit_result.h"
#include "rodflow/report/paper_figures.h"
#include "rodflow/report/steadiness.h"
#include "rodflow/report/table.h"
#include "rodflow/version.h"

namespace rodflow::report {
namespace fs = std::filesystem;

namespace {

fs::path without_trailing_separator(fs::path p) {
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}

struct InputRecord {
  std::string role, path, sha256;
  std::uintmax_t bytes = 0;
};

InputRecord record(const std::string& role, const fs::path& p) {
  return {role, p.string(), sha256_file(p), fs::file_size(p)};
}

std::string md_table(const Table& t) { return to_markdown(t) + "\n"; }

struct FigureText {
  std::string heading, caption;
};

FigureText figure_text(const std::string& name) {
  if (name == "fig2_velocity") return {"Velocity profiles (paper Fig. 2)", "v_x(z) per case, block-averaging errors."};
  if (name == "fig2_omega")
    return {"Rotation-rate profiles (paper Fig. 2)", "omega_paper(z) per case and -gdot(z)/2, the value for spheres."};
  if (name == "fig3_pdf_theta") return {"Orientation pdf (paper Fig. 3a)", "pdf(theta) over the orientation_ok slices."};
  if (name == "fig3_omega_theta")
    return {"Rotation rate by orientation (paper Fig. 3b)",
            "omega_theta(theta) = <omega_paper/gdot> per theta bin, and Jeffery's curve for each case's R."};
  if (name == "fig4_collapse")
    return {"Collapse (paper Fig. 4)",
            "omega_paper/alpha vs gdot over the slices the fit used, alpha = 1 - S^b with each slice's S and the "
            "fitted b; dashed: -gdot/2."};
  if (name == "fig4_collapse_log")
    return {"Collapse, log-log (paper Fig. 4 inset)", "|omega_paper/alpha| vs gdot; dashed: gdot/2."};
  if (name == "fig3a_inset_S_phi")
    return {"S and phi vs R (paper Fig. 3a inset)", "Global S (the fit's definition) and phi averaged over the slices used."};
  if (name == "fig5a_inset_S_strain")
    return {"S vs global strain (paper Fig. 5a inset)", "S of all bulk bodies per frame against gamma_g = V t / L_z."};
  return {name, ""};
}

std::string code(const std::string& s) {
  // Inline code span that survives backticks in the text.
  const std::string fence = s.find('`') == std::string::npos ? "`" : "``";
  return fence + (fence.size() > 1 ? " " : "") + s + (fence.size() > 1 ? " " : "") + fence;
}

}  // namespace

bool ReportOptions::IsValid(std::string* why) const {
  auto bad = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (fit.empty()) return bad("fit: no fit result file");
  if (cases.empty()) return bad("cases: no analysis files (.h5) the fit was made from");
  if (output.empty()) return bad("output: no report directory");
  if (without_trailing_separator(output).filename() == "." || without_trailing_separator(output).filename() == "..")
    return bad("output: '" + output.string() + "' does not name a directory");
  std::set<analysis::DerivativeMethod> methods;
  for (const auto& [m, f] : derivative_fits) {
    if (!methods.insert(m).second) return bad("derivative_fits: " + analysis::to_string(m) + " is given twice");
    if (f.empty()) return bad("derivative_fits: " + analysis::to_string(m) + " has no file");
  }
  return true;
}

std::string ReportSummary::BriefReport() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "report of %d case%s, %d figures (%d rendered) -> ", n_cases, n_cases == 1 ? "" : "s",
                figures, figures_rendered);
  return buf + output.string();
}

ReportSummary write_report(const ReportOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw UsageError(why);
  const fs::path output = without_trailing_separator(options.output);
  ReportSummary summary;
  summary.output = output;

  // Inputs.
  std::vector<InputRecord> inputs;
  const FitResult fit = read_fit_result(options.fit);
  inputs.push_back(record("fit", options.fit));
  std::vector<std::pair<std::string, FitResult>> derivative_fits;
  for (const auto& [method, f] : options.derivative_fits) {
    const std::string m = analysis::to_string(method);
    derivative_fits.emplace_back(m, read_fit_result(f));
    inputs.push_back(record("fit (--derivative " + m + ")", f));
    if (derivative_fits.back().second.order_parameter != fit.order_parameter)
      throw DataError(f.string() + ": S definition " + derivative_fits.back().second.order_parameter + ", " +
                      options.fit.string() + " has " + fit.order_parameter + " (b is not comparable)");
  }
  std::vector<ReportCase> cases;
  cases.reserve(options.cases.size());
  std::set<std::string> methods;
  for (const fs::path& p : options.cases) {
    ReportCase c;
    c.analysis = analysis::read_analysis_file(p);
    c.name = case_name(c.analysis);
    c.sha256 = sha256_file(p);
    for (const auto& other : cases)
      if (other.name == c.name)
        throw DataError(p.string() + ": case name '" + c.name + "' is also the name of " + other.analysis.path.string());
    c.fit = fit.find_case(c.name);
    if (!c.fit)
      summary.notices.push_back("case " + c.name + " (" + p.string() + ") is not in " + options.fit.string() +
                                ": its k is the analysis file's");
    if (c.fit && !fit.inputs.empty() && std::none_of(fit.inputs.begin(), fit.inputs.end(),
                                            [&](const FitInputFile& in) { return in.sha256 == c.sha256; }))
      summary.notices.push_back(p.string() + " is not one of the files " + options.fit.string() +
                                " was fitted on (sha256 differs): the tables mix two states");
    methods.insert(analysis::to_string(c.analysis.result.options.derivative));
    inputs.push_back(record("case " + c.name, p));
    cases.push_back(std::move(c));
  }
  for (const CaseFit& cf : fit.cases)
    if (std::none_of(cases.begin(), cases.end(), [&](const ReportCase& c) { return c.name == cf.name; }))
      summary.notices.push_back("case " + cf.name + " of " + options.fit.string() + " has no analysis file here");
  const std::string main_method = methods.size() == 1 ? *methods.begin() : "mixed";
  if (methods.size() > 1) summary.notices.push_back("the cases were analysed with different --derivative methods");
  summary.fit_line = fit.summary;
  summary.n_cases = static_cast<int>(cases.size());

  // Tables.
  std::vector<CaseRow> rows;
  for (const auto& c : cases) rows.push_back(case_row(c, fit.order_parameter, fit.require_orientation_ok));
  const Table t_cases = case_table(rows, fit.order_parameter);
  std::vector<SteadinessRow> steadiness;
  for (const auto& c : cases) steadiness.push_back(steadiness_row(c.name, c.analysis));
  const Table t_spread = spread_table(case_spread(rows), fit.order_parameter);
  const Table t_b = definition_table(fit);
  const Table t_rel = relations_table(fit);
  const Table t_claims = claims_table(evaluate_claims(claim_inputs(cases, rows, fit)));
  const bool systematic = !derivative_fits.empty();
  const Table t_deriv = systematic ? derivative_table(main_method, fit, derivative_fits) : Table{};
  Table t_inputs;
  t_inputs.caption = "Input files";
  t_inputs.header = {"role", "file", "sha256", "bytes"};
  for (const auto& in : inputs) t_inputs.rows.push_back({in.role, in.path, in.sha256, std::to_string(in.bytes)});

  DirectoryOutput out(output);
  const fs::path dir = out.path();
  auto write = [&](const std::string& name, const std::string& text) {
    write_text_atomically(dir / name, text);
    summary.files.push_back(name);
  };
  write("cases.csv", to_csv(t_cases));
  write("case_spread.csv", to_csv(t_spread));
  write("b_by_definition.csv", to_csv(t_b));
  if (systematic) write("b_by_derivative.csv", to_csv(t_deriv));
  write("relations.csv", to_csv(t_rel));
  write("claims.csv", to_csv(t_claims));
  const Table t_forms = functional_forms_table(fit);
  if (!t_forms.rows.empty()) write("functional_forms.csv", to_csv(t_forms));
  write("inputs.csv", to_csv(t_inputs));
  write("steadiness.csv", to_csv(steadiness_csv_table(steadiness)));
  std::string tex = "% rodflow " + std::string(kVersion) + " report tables (\\usepackage{booktabs}); generated " +
                    utc_timestamp() + "\n";
  tex += to_latex(t_cases, "tab:cases") + "\n" + to_latex(t_spread, "tab:case-spread") + "\n" +
         to_latex(t_b, "tab:b") + "\n";
  if (systematic) tex += to_latex(t_deriv, "tab:b-derivative") + "\n";
  tex += to_latex(t_rel, "tab:relations") + "\n" + to_latex(t_claims, "tab:claims");
  write("tables.tex", tex);

  // Figures.
  std::ostringstream figs;
  bool said_gnuplot = false;
  for (Figure f : paper_figures(cases, fit)) {
    f.series.erase(std::remove_if(f.series.begin(), f.series.end(), [&](const Series& s) {
                     for (std::size_t i = 0; i < s.x.size(); ++i)
                       if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!f.log_x || s.x[i] > 0) &&
                           (!f.log_y || s.y[i] > 0))
                         return false;
                     return true;
                   }),
                   f.series.end());
    const FigureText text = figure_text(f.name);
    figs << "### " << text.heading << "\n\n";
    if (f.series.empty()) {
      figs << "*No data for this figure in these cases.*\n\n";
      summary.notices.push_back("figure " + f.name + ": no data");
      continue;
    }
    const RenderResult rr = render(f, dir / "figures");
    ++summary.figures;
    for (const auto& file : rr.files) summary.files.push_back("figures/" + file.filename().string());
    if (rr.rendered) {
      ++summary.figures_rendered;
      figs << "![" << text.heading << "](figures/" << f.name << ".png)\n\n" << text.caption << " ([SVG](figures/"
           << f.name << ".svg), [gnuplot script](figures/" << f.name << ".gp))\n\n";
    } else {
      const bool no_gnuplot = rr.message.rfind("gnuplot not installed", 0) == 0;
      figs << "*" << (no_gnuplot ? "gnuplot is not installed" : "gnuplot failed") << ": only the script [figures/"
           << f.name << ".gp](figures/" << f.name << ".gp) was written; render it with `gnuplot`.* " << text.caption
           << "\n\n";
      if (!no_gnuplot) summary.notices.push_back("figure " + f.name + ": gnuplot failed on its script");
      else if (!said_gnuplot) {
        summary.notices.push_back("gnuplot is not installed: figures written as gnuplot scripts only");
        said_gnuplot = true;
      }
    }
  }

  // The main page.
  const std::string title = options.title.empty() ? "rodflow report: " + output.filename().string() : options.title;
  std::ostringstream md;
  md << "# " << title << "\n\n";
  md << "Report of " << cases.size() << " case" << (cases.size() == 1 ? "" : "s") << " written by rodflow " << kVersion
     << " on " << utc_timestamp()
     << ". Every number below is computed at this run from the fit result and the case analysis files listed under "
        "Provenance (paper: Pol, Artoni, Richard, \"Collective alignment controls rotation frustration in granular "
        "flows of elongated particles\").\n\n";
  md << "## Collapse fit (paper Eq. 2: omega = -(alpha/2) gdot, alpha = 1 - S^b)\n\n";
  md << "The fit line, as `rodflow fit` printed it:\n\n```\n" << fit.summary << "\n```\n\n";
  md << "Statistical and systematic parts, combined, beside the paper's values:\n\n```\n"
     << fit_line_with_systematics(fit, main_method, derivative_fits) << "\n```\n\n";
  if (fit.spheres.available) md << "Spheres (R = 1, no information on b): " << fit.spheres.summary << ".\n\n";
  md << md_table(t_b);
  if (!t_forms.rows.empty()) md << md_table(t_forms) << functional_forms_sentence(fit) << "\n\n";
  if (systematic) md << md_table(t_deriv);
  md << "### Comparison relations (paper Sec. III: spheres, Jeffery, Talbot et al.)\n\n" << md_table(t_rel);
  md << "## The paper's claims, one by one\n\n" << md_table(t_claims);
  md << "## Cases\n\n" << md_table(t_cases);
  md << "## Realisation spread\n\n" << md_table(t_spread);
  md << steadiness_section(steadiness);
  md << "## Figures\n\n" << figs.str();
  if (!summary.notices.empty()) {
    md << "## Notes\n\n";
    for (const auto& n : summary.notices) md << "- " << n << "\n";
    md << "\n";
  }
  md << "## Provenance\n\n";
  md << "- rodflow version: " << kVersion << "\n";
  md << "- date: " << utc_timestamp() << "\n";
  md << "- command line: " << code(options.command_line.empty() ? "(library call)" : options.command_line) << "\n";
  md << "- report options: output " << code(output.string()) << ", title " << code(title) << "\n";
  md << "- fit: rodflow " << fit.rodflow_version << ", " << fit.created << ", " << code(fit.command_line) << "\n";
  md << "- fit options: " << code(fit.options_json) << "\n";
  for (const auto& [m, f] : derivative_fits)
    md << "- fit for --derivative " << m << ": " << code(f.command_line) << "\n";
  for (const auto& c : cases) {
    const auto& p = c.analysis.provenance;
    md << "- analysis of " << c.name << ": rodflow " << p.code_version << ", " << p.created << ", "
       << code(p.command_line) << " (trajectory " << code(p.trajectory) << ", " << c.analysis.trajectory_source
       << ")\n";
  }
  md << "\n" << md_table(t_inputs);
  write("report.md", md.str());

  out.commit();
  return summary;
}

}  // namespace rodflow::report
