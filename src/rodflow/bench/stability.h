// The stiff and extreme matrix of issue 6 (item 2): downscaled confined-shear cells (paper
// Sec. II; SS of App. B for V~ = 10) pushed to k_n x 10, R = 4 and 6 clumps, mu_p = 1 and 0,
// M~ = 0.2 and 5, L_y = 5d, very heavy and very light top walls, and near-overlapping
// insertion, plus the setups that must be refused (dt above the stable limit, a top wall whose
// oscillation period is below 10 dt, bodies inserted overlapping). Each row is run with
// run_checked() (dem_checks.h) and passes when nothing is NaN or lost, the largest overlap is
// below kOverlapBound and the ledger within kLedgerBound — or, for the rows that expect it, when
// the scene is refused at setup with a reason.
#pragma once
#include <string>
#include <vector>

#include "rodflow/bench/dem_checks.h"
#include "rodflow/scene/scene.h"

namespace rodflow::bench {

inline constexpr double kOverlapBound = 0.02;  // d (issue 6)
// Ledger bound, relative to the energy scale of dem_checks.h: the conservative closure and the
// decrease of the implied dissipation must stay below 1% (the wall work is a first-order
// quadrature of the driving power; bench accuracy measures the closure against dt).
inline constexpr double kLedgerBound = 0.01;

enum class MatrixSize {
  kBench,  // rodflow bench stability: cells of ~200 clumps, settle 8 + shear 4 time units
  kTest    // ctest: 40 clumps in two inserted layers, settle 4 + shear 1 (short enough for the suite)
};

struct StabilityRow {
  std::string name;         // short label, e.g. "kn x 10"
  std::string description;  // what differs from the base cell
  scene::Scene scene;       // unresolved
  bool expect_refusal = false;
};

// A downscaled preset cell (kind cs or ss) of aspect ratio R: N clumps for a settled bed of
// `bed` d at solid fraction 0.6, a settling time long enough for the insertion lattice to land
// (falling at 0.5 d per unit time under g) plus `margin` time units, then run_time driven.
scene::Scene downscaled_cell(scene::Kind kind, double R, double lx, double ly, double bed, double run_time,
                             double margin = 2.0);

// The matrix, base cell first.
std::vector<StabilityRow> stability_matrix(MatrixSize size);

struct StabilityResult {
  StabilityRow row;
  RunVerdict verdict;
  bool ok = false;           // passed, or refused when a refusal is expected
  std::string verdict_text;  // "pass", "refused: <reason>", "FAIL: <why>"
};

StabilityResult run_row(const StabilityRow& row, const RunCheckOptions& options = {});

}  // namespace rodflow::bench
