// The per-case slope k of the paper's Fig. 2: omega_paper = -k gdot, a line through the origin over
// the kinematic_ok slices (strain_criterion.h), weighted by 1/omega_err^2 when every such slice
// has an error (stats/line_through_origin.h); k_err scaled by sqrt(chi2/dof) when that exceeds 1.
// Eq. 2 of the paper reads omega = -(alpha/2) gdot with alpha = 1 - S^b, so alpha = 2k.
#pragma once
#include "rodflow/analysis/case_result.h"

namespace rodflow::analysis {

// Sets k, k_err and k_chi2_dof of *global (NaN, with a notice, when no slice qualifies).
void fit_rotation_slope(const Profiles& profiles, GlobalResult* global, CaseSetup* setup);

}  // namespace rodflow::analysis
