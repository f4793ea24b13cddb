// The spread between a case's realisations (issue 13 items 1 and 8; docs/report.md): the case
// table's rows (case_table.h) grouped by `group` (the case a realisation realises: the analysis
// file's /parameters group, else its own name), and per group and quantity — the global S (the
// fit's definition), phi (mean over the slices used), theta_bar and the analysis's slope k of
// omega_paper = -k gdot (paper Eq. 2 with alpha = 2k) — the number of replicas, their mean, the
// between-replica standard deviation (n - 1 in the denominator) and the standard error of the mean
// (sd / sqrt(n)), beside the mean of the replicas' block-averaged errors of the same quantity. A
// ratio sd / block error well above 1 says the block errors understate the realisation spread.
#pragma once
#include <string>
#include <vector>

#include "rodflow/report/case_table.h"
#include "rodflow/report/table.h"

namespace rodflow::report {

// One quantity over the replicas of a group that have a finite value of it.
struct QuantitySpread {
  int n = 0;
  double mean = 0;
  double sd = 0;          // between replicas; NaN when n < 2
  double sem = 0;         // sd / sqrt(n); NaN when n < 2
  double block_error = 0;  // mean of the replicas' stated (block-averaged) errors; NaN when none is finite
};

struct GroupSpread {
  std::string group;
  int replicas = 0;  // rows in the group
  QuantitySpread S, phi, theta_bar, k;
};

// Mean, sd, sem and mean error of values[i] (errors[i] its stated error), NaN values left out.
QuantitySpread quantity_spread(const std::vector<double>& values, const std::vector<double>& errors);

// The groups in the order of their first row.
std::vector<GroupSpread> case_spread(const std::vector<CaseRow>& rows);

// One row per group and quantity (case_spread.csv, the report's "Realisation spread" table); the
// CSV names each row's unit (S, phi, k: 1; theta_bar: deg).
DataTable spread_table(const std::vector<GroupSpread>& groups, const std::string& definition);

}  // namespace rodflow::report
