// The claims' inputs (claims.h) from the report's cases (docs/report.md "Claims"): one
// ClaimRealisation per analysis file (group: the case table's group, the /parameters attribute
// `group`, else the case name), the main fit's b and its comparison relations, and the collapse fit of b (the same
// options as the main fit: S definition, orientation criterion; fit/collapse_fit.h) redone on
// the fitted cases of each flow: cs, ss (with gravity), ssh and ss_no_gravity.
#pragma once
#include <vector>

#include "rodflow/report/case_table.h"
#include "rodflow/report/claims.h"
#include "rodflow/report/fit_result.h"

namespace rodflow::report {

// rows[i] is case_row(cases[i], ...). Throws DataError when a fitted case's file cannot be read
// again for the per-flow fits.
ClaimInputs claim_inputs(const std::vector<ReportCase>& cases, const std::vector<CaseRow>& rows, const FitResult& fit);

}  // namespace rodflow::report
