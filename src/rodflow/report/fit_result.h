// The fit result JSON written by `rodflow fit` (docs/fit-result.md; written by
// fit/fit_result_file.h) read back for the report: the collapse exponent b of the paper's Eq. 2
// (alpha = 1 - S^b, Fig. 4) with its covariance error and 95% interval, b for each S definition
// (chosen one first), each case's slope k of omega_paper = -k gdot, the Jeffery/Talbot
// comparison relations, options and provenance. `summary` is the fit line exactly as
// `rodflow fit` printed it. Numbers written as null (NaN in the fit) read as NaN. A missing key
// or a file that is not JSON is a DataError naming the file.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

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

struct FitInputFile {
  std::string path, sha256;
};

struct FitResult {
  std::filesystem::path path;
  double b = 0, b_err = 0;
  std::array<double, 2> ci95{0, 0};
  std::string ci_method;
  double chi2_dof = 0;
  int n_cases = 0, n_points = 0;
  std::string order_parameter;
  bool fixed_b = false;
  std::string summary;  // the fit line, verbatim
  std::vector<DefinitionFit> by_definition;  // chosen definition first
  std::vector<CaseFit> cases;
  std::vector<RelationFit> relations;
  bool require_orientation_ok = true;  // options.require_orientation_ok
  std::string options_json;            // options, compact JSON
  std::string rodflow_version, command_line, created;
  std::vector<FitInputFile> inputs;

  const CaseFit* find_case(const std::string& name) const;  // nullptr when absent
};

FitResult read_fit_result(const std::filesystem::path& path);

}  // namespace rodflow::report
