// The fit result of `rodflow fit` (docs/fit-result.md) and the JSON file it is written to: the
// collapse exponent b of the paper's Eq. 2 (omega = -(alpha/2) gdot, alpha = 1 - S^b; Fig. 4)
// for each definition of S (the chosen one first), each case's slope k of omega_paper = -k gdot
// with the S it is compared with, the Jeffery/Talbot comparison relations, the options and the
// provenance. NaN numbers are written as null. report/fit_result.h reads the same file back.
#pragma once
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rodflow/fit/case_profile.h"
#include "rodflow/fit/collapse_fit.h"
#include "rodflow/fit/relations.h"

namespace rodflow::fit {

// Every fit of one `rodflow fit` run.
struct FitRun {
  std::vector<CaseProfile> cases;
  CollapseFitOptions options;
  std::vector<CollapseFitSummary> by_definition;  // chosen definition first
  std::vector<RelationSummary> relations;
};

// The collapse fit for every S definition, then the comparison relations at the chosen b.
// Throws DataError when the fit for the chosen definition fails.
FitRun run_collapse_fits(std::vector<CaseProfile> cases, const CollapseFitOptions& options);

// The order parameter a case's slope is compared with: the analysis file's global S; for tables
// without one, the mean of the chosen definition's slice values over the slices the collapse fit
// used (points of that case), with the standard error of that mean (NaN for one slice).
struct CaseOrderEstimate {
  double S = CaseProfile::kUnknown;
  double S_err = CaseProfile::kUnknown;
  std::string source = "none";  // global | slice_mean | none
};
CaseOrderEstimate case_order_estimate(const CaseProfile& profile, std::span<const CollapsePoint> points,
                                      int case_index);

// The options as the user gave them, echoed in the file.
struct FitRequest {
  std::string order_parameter, loss, residual;
  double loss_scale = 1.0;
  double fixed_b = 0.0;  // echoed when the run evaluated at a fixed b
  int bootstrap = 0;
  std::uint64_t seed = 0;
};

struct FitInputRecord {
  std::string path, sha256;
  std::uint64_t bytes = 0;
};

struct FitProvenance {
  std::string rodflow_version, command_line, created;
  std::optional<FitInputRecord> manifest;  // path and sha256 only
  std::vector<FitInputRecord> inputs;
};

nlohmann::ordered_json fit_result_json(const FitRun& run, const FitRequest& request, const FitProvenance& provenance);
// Writes json (2-space indentation, newline at the end) atomically.
void write_fit_result(const std::filesystem::path& path, const nlohmann::ordered_json& json);

}  // namespace rodflow::fit
