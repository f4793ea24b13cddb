// The report's tables (issue 5 item 4; docs/report.md), built from the case analysis
// files (analysis_file.h) and the fit result (fit_result.h):
//   - the case table, one row per case (a campaign's realisation: its group, the case it
//     realises, /parameters group else its own name; replica; scene seed): scene kind, R, mu_p,
//     mu_w, L_y, M_tilde, V_tilde, psi,
//     S +- err and theta_bar (global, every body of the orientation_ok slices: paper Fig. 3a),
//     phi (mean over the slices used), k +- err of omega_paper = -k gdot (paper Eq. 2 with
//     alpha = 2k; from the fit result, Birge-scaled error), alpha = 2k, and the slices used;
//   - b for each S definition (chosen one first) with its 95% interval (paper Eq. 2, Fig. 4);
//   - b for each shear-rate derivative method (`rodflow analyze --derivative`): the systematic
//     uncertainty beside the statistical one;
//   - the comparison relations (spheres, Eq. 2, Jeffery, Talbot: the paper's Sec. III says the
//     Talbot relations do not collapse the data) as the fit evaluated them.
// "Slices used" are the ones the collapse fit takes (collapse_fit.h): kinematic_ok, orientation_ok
// unless the fit was run with --all-orientations or the case is spheres (R = 1, whose S the fit
// takes as 0, so any S), finite omega_paper and gdot > 0, and 0 <= S <= 1. Their count in the
// table is the fit result's own (cases[].points) for a case in the fit, the rule above otherwise.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "rodflow/analysis/analysis_file.h"
#include "rodflow/report/fit_result.h"
#include "rodflow/report/data_table.h"
#include "rodflow/report/table.h"

namespace rodflow::report {

// One case of the report: its analysis file, name, hash and entry in the fit result.
struct ReportCase {
  analysis::AnalysisFile analysis;
  std::string name;    // as `rodflow fit` names it (case_name())
  std::string sha256;  // of the analysis file
  const CaseFit* fit = nullptr;
};

// The scene's "name" attribute, else the file name without ".analysis.h5" (".h5").
std::string case_name(const analysis::AnalysisFile& file);

// The profile of S for a definition name (planar | director3d | qtensor); DataError when unknown.
const std::vector<double>& slice_order(const analysis::Profiles& p, const std::string& definition);
double global_order(const analysis::GlobalResult& g, const std::string& definition, double* error);

// Slices the collapse fit uses (see the header comment).
std::vector<bool> used_slices(const analysis::CaseResult& r, const std::string& definition,
                              bool require_orientation_ok);

struct CaseRow {
  std::string name, kind;
  std::string group;  // the case this row realises: /parameters group, else name
  int replica = 0;    // 1-based; 0: not a replica
  double seed = 0;    // the scene's insertion seed; NaN: not in the scene (imports)
  double R = 0, mu_p = 0, mu_w = 0, ly = 0, m_tilde = 0, v_tilde = 0, psi_deg = 0;  // NaN: not in the scene
  double S = 0, S_err = 0, theta_bar = 0, theta_bar_err = 0, phi = 0;
  double phi_err = 0;  // of the mean over the slices used: sqrt(sum phi_err^2) / n
  double k = 0, k_err = 0, alpha = 0, alpha_err = 0;
  double k_analysis = 0, k_analysis_err = 0;  // the analysis file's own slope (/global k, k_err)
  std::string k_source;  // "fit" or "analysis" (the case is not in the fit result)
  int slices_used = 0, slices_total = 0;
};

CaseRow case_row(const ReportCase& c, const std::string& definition, bool require_orientation_ok);

// Each table is shown formatted in report.md and tables.tex and written as numbers to its CSV
// (data_table.h: value and error in separate columns, empty cells for missing values, units).
DataTable case_table(const std::vector<CaseRow>& rows, const std::string& definition);
DataTable definition_table(const FitResult& fit);
// methods[i] = {derivative method, its fit}; main_method labels the main fit's row.
DataTable derivative_table(const std::string& main_method, const FitResult& main,
                           const std::vector<std::pair<std::string, FitResult>>& methods);
DataTable relations_table(const FitResult& fit);

}  // namespace rodflow::report
