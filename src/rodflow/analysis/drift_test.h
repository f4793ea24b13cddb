// The drift test of the averaging window, per slice: are the window's averages steady? (The
// paper averages over a steady state, Sec. II and App. B; a window that still drifts biases S and
// hence b of Eq. 2.) The window's complete base blocks (block_average.h) are split into a first
// and a second half of equal length; per slice, in each half and with block-averaged errors:
//   S  the chosen definition (paper Eq. 1, options.order);
//   k  = omega_y / (dv_x/dz) = -omega_paper / gdot, the paper's sign (omega_paper = -k gdot,
//      Fig. 2 and Eq. 2 with alpha = 2k: spheres give k = 1/2), dv_x/dz by options.derivative.
// Then z = (second - first) / sqrt(err_first^2 + err_second^2), NaN when it cannot be computed:
// a half with fewer than min_blocks base blocks, a value or error that is not finite, zero
// combined error (no noise to judge against), or, for k, a shear rate not resolved from zero
// (whole-window |dv_x/dz| < kResolvedShear dvdz_err).
//
// Verdict per slice (docs/analysis-file.md, "Drift test"):
//   drift_tested = 1 when at least one of the two z is finite;
//   steady_ok    = 1 when tested and every finite |z| <= options.drift_threshold (2), else 0:
//                  a slice that cannot be tested does not pass as steady; drift_tested tells a
//                  drifting slice (tested, steady_ok = 0) from an untested one.
// Under stationarity each z is close to a standard normal (a Student t with about twice
// min_blocks - 2 degrees of freedom), so |z| > 2 flags about 5% of steady slices per quantity and
// about 10% for either of the two.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rodflow/analysis/block_average.h"
#include "rodflow/analysis/case_result.h"
#include "rodflow/analysis/slice_profiles.h"

namespace rodflow::analysis {

// |dv_x/dz| must exceed this many of its errors for k's drift to be tested.
inline constexpr double kResolvedShear = 3.0;

// One component of an estimator in the two halves of the window.
struct HalfWindowComparison {
  BlockResult first, second;
  double z = 0.0;  // NaN when not computable (see above)
};

// f block-estimated on the first and second half of series's complete base blocks.
std::vector<HalfWindowComparison> compare_window_halves(const BlockSeries& series, const Estimator& f,
                                                        std::size_t min_blocks);

// z from two half-window estimates (NaN rules above; min_blocks as in compare_window_halves).
double drift_z_score(const BlockResult& first, const BlockResult& second);

// The verdict of one slice from its two z (either may be NaN).
struct DriftVerdict {
  bool tested = false;
  bool steady = false;
};
DriftVerdict drift_verdict(double S_z, double k_z, double threshold);

// Fills profiles' S_drift_z, k_drift_z, drift_tested, steady_ok and global's drift summary; needs
// the usable slices, z_mean, v, v_err, dvdz, dvdz_err, kinematic_ok and orientation_ok.
void test_slice_drift(const SliceSeries& series, const AnalysisOptions& options, Profiles* profiles,
                      GlobalResult* global);

}  // namespace rodflow::analysis
