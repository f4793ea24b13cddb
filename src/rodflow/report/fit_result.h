// The fit result JSON written by `rodflow fit` (docs/fit-result.md; written by
// fit/fit_result_file.h) read back for the report: the collapse exponent b of the paper's Eq. 2
// (alpha = 1 - S^b, Fig. 4) with its error and 95% interval (one method over realisations,
// ci_method), b for each S definition (chosen one first), each realisation's slope k of
// omega_paper = -k gdot, the spheres' k against 1/2, the functional forms compared by AIC, the
// Jeffery/Talbot comparison relations, options and provenance. `summary` is the fit line exactly
// as `rodflow fit` printed it. Numbers written as null (NaN in the fit) read as NaN; keys added
// after the first format are optional. A missing key or a file that is not JSON is a DataError
// naming the file.
//
// Also the report's statements built from it alone: the fit line with its systematic part (the
// spread of b over the shear-rate derivative methods) and the paper's values beside it, and the
// functional-form table.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rodflow/report/data_table.h"
#include "rodflow/report/table.h"

namespace rodflow::report {

struct DefinitionFit {
  std::string definition;  // planar | director3d | qtensor
  bool ok = false;
  double b = 0, b_err = 0;
  std::array<double, 2> ci95{0, 0};
  double chi2_dof = 0;
  int n_cases = 0, n_points = 0;
  std::string summary;  // its BriefReport line
};

struct CaseFit {
  std::string name, file;
  std::string group;  // the case it realises ("" in files before realisations: the name)
  int replica = 0;
  double aspect_ratio = 0, k = 0, k_err = 0, k_err_scaled = 0, alpha = 0, alpha_err = 0;
  double S = 0, S_err = 0, S_implied = 0, S_implied_err = 0, residual_rms = 0;
  int k_points = 0, points = 0;  // slices in the slope fit / in the collapse fit
};

struct RelationFit {
  std::string name;  // spheres | eq2 | jeffery | talbot
  bool available = false;
  int n_cases = 0, n_points = 0;
  double chi2_dof = 0, collapse_rms = 0, case_spread = 0;
  std::string note;
};

struct SphereFit {
  bool available = false;
  double k = 0, k_err = 0;
  std::array<double, 2> ci95{0, 0};
  int n_realisations = 0;
  std::string summary;  // "spheres k = 0.497 ± 0.004 (...; 1/2 expected)"
};

struct FormRow {
  std::string form, alpha, parameter;  // "power", "1 - S^b", "b"
  bool ok = false;
  double value = 0, error = 0, chi2 = 0, aic = 0, aic_weight = 0;
  int dof = 0;
};

struct FitInputFile {
  std::string path, sha256;
};

struct FitResult {
  std::filesystem::path path;
  double b = 0, b_err = 0;  // b_err: the interval's half-width / 1.96
  std::array<double, 2> ci95{0, 0};
  std::string ci_method;
  double b_err_covariance = 0;  // Ceres diagnostic (NaN in older files)
  double chi2_dof = 0;
  int n_cases = 0, n_points = 0;
  int n_realisations = 0;  // 0 in files before realisations
  std::string order_parameter;
  bool fixed_b = false;
  std::string summary;  // the fit line, verbatim
  std::vector<DefinitionFit> by_definition;  // chosen definition first
  std::vector<CaseFit> cases;
  std::vector<RelationFit> relations;
  SphereFit spheres;
  std::vector<FormRow> forms;  // empty when not compared
  std::string preferred_form;  // "" when none
  double delta_aic_next = 0;   // AIC of the runner-up minus the least (NaN: unknown)
  bool require_orientation_ok = true;  // options.require_orientation_ok
  bool keep_drifting = false;          // options.keep_drifting (absent in older files: false)
  std::string options_json;            // options, compact JSON
  std::string rodflow_version, command_line, created;
  std::vector<FitInputFile> inputs;

  const CaseFit* find_case(const std::string& name) const;  // nullptr when absent
};

FitResult read_fit_result(const std::filesystem::path& path);

// The paper's values of b (Pol, Artoni, Richard, Sec. IV): 2.6 for CS, SS and SSH with gravity,
// about 2.9 for SS without gravity (preliminary, results not shown).
inline constexpr double kPaperB = 2.6, kPaperBNoGravity = 2.9;

// The statistical error (main.b_err, its method), the systematic one (half the spread of b over
// the shear-rate derivative methods, main's (main_method) among them; absent without derivative fits) and both
// combined in quadrature with a 95% interval b ± 1.96 combined, and the paper's values with their
// distance in combined errors:
//   "b = 2.31 ± 0.28 (stat., jackknife-t) ± 0.05 (syst., 3 shear-rate derivatives) = 2.31 ± 0.28
//    combined (95% 1.76–2.86); paper: 2.6 (CS, SS, SSH with gravity: +1.0 combined errors away),
//    2.9 (SS without gravity: +2.1)"
std::string fit_line_with_systematics(const FitResult& main, const std::string& main_method,
                                      const std::vector<std::pair<std::string, FitResult>>& by_derivative);

// One row per functional form: alpha, parameter ± error, chi2, dof, AIC, Akaike weight, preferred.
DataTable functional_forms_table(const FitResult& fit);
// "The data prefer alpha = 1 - S^b (Akaike weight 0.81); alpha = ...: dAIC 4.2." when the runner-up
// is 2 or more above, else "The data do not single out one form (dAIC < 2): ..."; "" when the
// forms were not compared.
std::string functional_forms_sentence(const FitResult& fit);

}  // namespace rodflow::report
