// The slice profiles of a case analysis as an aligned text table, for `rodflow analyze` to print
// (the analysis file and --csv hold the same numbers in full): per slice z, the bodies per frame,
// v_x, gdot, omega_paper, S (the chosen definition), theta_bar, phi with their block errors, the
// local strain at the window start and which strain thresholds it reached (strain_criterion.h).
// Units: z in d, v in sqrt(g d), rates in sqrt(g/d), theta in degrees (docs/conventions.md).
#pragma once
#include <string>

#include "rodflow/analysis/case_result.h"

namespace rodflow::analysis {

// A heading line (window, shear start, the thresholds and how each was chosen), a header row and
// one row per slice; "-" for a slice without data; newline-terminated.
std::string profile_listing(const CaseResult& result);

}  // namespace rodflow::analysis
