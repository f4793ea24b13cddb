#include "rodflow/report/report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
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

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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
std::string md_table(const DataTable& t) { return md_table(t.display()); }

// b of this run beside the paper's (fit_result.h kPaperB, kPaperBNoGravity): the main fit, then
// each flow's refit that worked (claims.h ClaimInputs::by_flow).
DataTable paper_b_table(const ClaimInputs& in) {
  DataTable t;
  t.caption = "The collapse exponent b of alpha = 1 - S^b (paper Eq. 2): this run beside the paper (Pol, Artoni, "
              "Richard: 2.6 for CS, SS and SSH with gravity, about 2.9 for SS without gravity)";
  t.columns = {text_column("fit", "which cases were fitted: all of the fit, or one flow's refit", "subject"),
               value_error_column("b (this run)", "b", "1", "the fitted exponent and its error"),
               interval_column("95% CI", "b_ci95", "1", "95% interval of b"),
               number_column("realisations", "realisations", "1", "realisations in the fit"),
               number_column("b (paper)", "b_paper", "1", "the paper's value"),
               number_column("(b - b_paper) / err", "z_paper", "1", "distance to the paper's value in errors of b")};
  const auto row = [&](const std::string& name, const ExponentFit& f, double paper) {
    if (!f.ok) return;
    t.rows.push_back({text_cell(name), value_error_cell(f.b, f.b_err), interval_cell(f.ci_lo, f.ci_hi, f.b_err),
                      count_cell(f.realisations), number_cell(paper, 3),
                      number_cell(f.b_err > 0 ? (f.b - paper) / f.b_err : kNaN, 2)});
  };
  row("all fitted cases", in.all, kPaperB);
  const std::pair<const char*, const char*> flows[] = {
      {"cs", "CS"}, {"ss", "SS"}, {"ssh", "SSH"}, {"ss_no_gravity", "SS without gravity"}};
  for (const auto& [key, name] : flows)
    if (auto it = in.by_flow.find(key); it != in.by_flow.end())
      row(name, it->second, std::string(key) == "ss_no_gravity" ? kPaperBNoGravity : kPaperB);
  return t;
}

struct FigureText {
  std::string heading, caption;
};

// A figure split over several images (paper_figures.h) is fig2_velocity, fig2_velocity_2, ...:
// the base name, and the part's number ("" for the first).
std::string base_name(const std::string& name) {
  const auto u = name.find_last_of('_');
  if (u == std::string::npos || u + 1 == name.size()) return name;
  for (std::size_t i = u + 1; i < name.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return name;
  return name.substr(0, u);
}
std::string part_of(const std::string& name) {
  const std::string b = base_name(name);
  return b == name ? "" : ", part " + name.substr(b.size() + 1);
}

// A series with a point the axes can show.
bool drawable(const Series& s, const Figure& f) {
  if (s.key_only) return false;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!f.log_x || s.x[i] > 0) && (!f.log_y || s.y[i] > 0))
      return true;
  return false;
}
bool has_data(const Figure& f) {
  if (std::any_of(f.series.begin(), f.series.end(), [&](const Series& s) { return drawable(s, f); })) return true;
  return std::any_of(f.panels.begin(), f.panels.end(), [](const Figure& p) { return has_data(p); });
}
// Series without a drawable point are dropped (legend entries alone stay beside data).
void prune_empty_series(Figure& f) {
  f.series.erase(std::remove_if(f.series.begin(), f.series.end(),
                                [&](const Series& s) { return !s.key_only && !drawable(s, f); }),
                 f.series.end());
  for (Figure& p : f.panels) prune_empty_series(p);
}

FigureText figure_text(const std::string& full_name) {
  const std::string name = base_name(full_name);
  if (name == "fig2_velocity") return {"Velocity profiles (paper Fig. 2)", "v_x(z) per case, block-averaging errors."};
  if (name == "fig2_omega")
    return {"Rotation-rate profiles (paper Fig. 2)", "ω(z) per case and −γ̇(z)/2 (dashed), the value for spheres."};
  if (name == "fig3_pdf_theta") return {"Orientation pdf (paper Fig. 3a)", "pdf(θ) over the orientation_ok slices."};
  if (name == "fig3_omega_theta")
    return {"Rotation rate by orientation (paper Fig. 3b)",
            "ω_θ(θ) = <ω/γ̇> per θ bin, and Jeffery's curve for each case's R (dashed)."};
  if (name == "fig4_collapse")
    return {"Collapse (paper Fig. 4)",
            "Over the slices the fit used: left, each slice's α = −2ω/γ̇ against its S with the paper's curve "
            "α = 1 − S^2.6 (dashed) and this run's, 1 − S^b with the fitted b (solid); right, ω/α against γ̇ with "
            "α = 1 − S^b from the slice's S and the fitted b, and the line −γ̇/2 (dashed). Error bars: block errors "
            "of ω, γ̇ and S, propagated."};
  if (name == "fig4_collapse_log")
    return {"Collapse, log-log (paper Fig. 4 inset)", "|ω/α| against γ̇; dashed: γ̇/2."};
  if (name == "fig3a_inset_S_phi")
    return {"S and φ vs R (paper Fig. 3a inset)", "Global S (the fit's definition) and φ averaged over the slices used."};
  if (name == "fig5a_inset_S_strain")
    return {"S vs global strain (paper Fig. 5a inset)", "S of all bulk bodies per frame against γ_g = V t / L_z."};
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
  const DataTable t_cases = case_table(rows, fit.order_parameter);
  std::vector<SteadinessRow> steadiness;
  for (const auto& c : cases) steadiness.push_back(steadiness_row(c.name, c.analysis));
  const DataTable t_spread = spread_table(case_spread(rows), fit.order_parameter);
  const DataTable t_b = definition_table(fit);
  const DataTable t_rel = relations_table(fit);
  const ClaimInputs claim_in = claim_inputs(cases, rows, fit);
  const std::vector<ClaimResult> claims = evaluate_claims(claim_in);
  const DataTable t_claims = claims_table(claims);
  const DataTable t_claim_values = claim_values_table(claims);
  const DataTable t_paper = paper_b_table(claim_in);
  const bool systematic = !derivative_fits.empty();
  const DataTable t_deriv = systematic ? derivative_table(main_method, fit, derivative_fits) : DataTable{};
  DataTable t_inputs;
  t_inputs.caption = "Input files";
  t_inputs.columns = {text_column("role", "what the file is to the report"), text_column("file", "its path"),
                      text_column("sha256", "SHA-256 of its bytes"),
                      number_column("bytes", "bytes", "byte", "its size")};
  for (const auto& in : inputs)
    t_inputs.rows.push_back({text_cell(in.role), text_cell(in.path), text_cell(in.sha256),
                             count_cell(static_cast<std::int64_t>(in.bytes))});

  DirectoryOutput out(output);
  // An error inside the staging directory names the user's output, not the hidden temporary one.
  try {
    const fs::path dir = out.path();
    auto write = [&](const std::string& name, const std::string& text) {
      write_text_atomically(dir / name, text);
      summary.files.push_back(name);
    };
    // Each CSV with its units sidecar NAME.units.csv (data_table.h; docs/report.md "CSV files").
    auto write_table = [&](const std::string& stem, const DataTable& t) {
      write(stem + ".csv", to_csv(t));
      write(stem + ".units.csv", units_csv(t));
    };
    write_table("cases", t_cases);
    write_table("case_spread", t_spread);
    write_table("b_vs_paper", t_paper);
    write_table("b_by_definition", t_b);
    if (systematic) write_table("b_by_derivative", t_deriv);
    write_table("relations", t_rel);
    write_table("claims", t_claims);
    write_table("claim_values", t_claim_values);
    const DataTable t_forms = functional_forms_table(fit);
    if (!t_forms.rows.empty()) write_table("functional_forms", t_forms);
    write_table("inputs", t_inputs);
    write_table("steadiness", steadiness_csv_table(steadiness));
    std::string tex = "% rodflow " + std::string(kVersion) + " report tables (\\usepackage{booktabs}); generated " +
                      utc_timestamp() + "\n";
    tex += to_latex(t_paper.display(), "tab:b-paper") + "\n" + to_latex(t_cases.display(), "tab:cases") + "\n" +
           to_latex(t_spread.display(), "tab:case-spread") + "\n" + to_latex(t_b.display(), "tab:b") + "\n";
    if (systematic) tex += to_latex(t_deriv.display(), "tab:b-derivative") + "\n";
    tex += to_latex(t_rel.display(), "tab:relations") + "\n" + to_latex(t_claims.display(), "tab:claims");
    write("tables.tex", tex);

    // Figures.
    std::ostringstream figs;
    bool said_gnuplot = false;
    for (Figure f : paper_figures(cases, fit)) {
      prune_empty_series(f);
      const FigureText text = figure_text(f.name);
      figs << "### " << text.heading << part_of(f.name) << "\n\n";
      if (!has_data(f)) {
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
             << f.name << ".svg), [PDF](figures/" << f.name << ".pdf), [gnuplot script](figures/" << f.name << ".gp))\n\n";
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
    md << md_table(t_paper);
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
  } catch (const DataError& e) {
    throw DataError(out.in_user_terms(e.what()));
  }
  return summary;
}

}  // namespace rodflow::report
