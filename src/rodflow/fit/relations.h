// Rotation-rate relations evaluated on the same slices as the collapse fit, to show in numbers
// what the paper says in words (Sec. III: the Talbot et al. relations "do not allow us to
// collapse the data onto a master curve"). Each relation predicts omega/gdot for a slice:
//   spheres   -1/2                                              (alpha = 1)
//   eq2       -(1 - S^b)/2, b the fitted (or fixed) exponent    (paper Eq. 2)
//   jeffery   -R/(R^2 + 1), the Jeffery-orbit average for a prolate spheroid of aspect ratio R
//             (Jeffery 1922, doi:10.1098/rspa.1922.0078)
//   talbot    -(1/2)(1 - beta S2D cos 2 theta_bar), beta = (R^2 - 1)/(R^2 + 1), the exact
//             mean rate of the noisy 2D Jeffery equation (Talbot et al., Phys. Rev. E 110 (2024),
//             arXiv:2403.06795), with S2D = |<exp 2i theta>| = (4 S_planar - 1)/3 from the planar
//             order parameter (S_planar = 1/4 + (3/4) S2D, docs/conventions.md) and theta_bar the slice's
//             axial mean orientation [deg].
// For each relation: chi2/dof of (omega - pred gdot)/sigma with sigma^2 = omega_err^2 +
// (pred gdot_err)^2 (+ the S term for eq2 and talbot) and no fitted parameter; the collapse
// residual c = omega / (pred gdot) - 1 (0 on the master curve of Fig. 4) as an RMS over slices;
// and each case's mean c, whose spread across cases says whether the relation collapses them.
#pragma once
#include <string>
#include <vector>

#include "rodflow/fit/case_profile.h"
#include "rodflow/fit/collapse_fit.h"

namespace rodflow::fit {

double jeffery_orbit_ratio(double R);
double talbot_ratio(double R, double S2D, double theta_bar_deg);
double s2d_from_planar(double S_planar);
double eq2_ratio(double S, double b);

struct RelationSummary {
  std::string name;
  bool available = false;  // false when no case has what the relation needs
  std::string note;        // what was missing, or ""
  int n_cases = 0;         // cases it could be evaluated on
  int n_points = 0;
  double chi2_dof = CaseProfile::kUnknown;
  double collapse_rms = CaseProfile::kUnknown;  // RMS over slices of omega/(pred gdot) - 1
  double case_spread = CaseProfile::kUnknown;   // sd over cases of the case mean of c
  std::vector<double> case_mean;                // per case (NaN where not evaluated)
};

// Evaluates the four relations on the slices collapse_points(cases, options) selects (the
// options' order parameter feeds eq2; talbot always uses the planar S). b is the exponent for eq2.
std::vector<RelationSummary> compare_relations(const std::vector<CaseProfile>& cases,
                                               const CollapseFitOptions& options, double b);

}  // namespace rodflow::fit
