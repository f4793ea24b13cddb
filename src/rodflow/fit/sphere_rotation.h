// Spheres (R = 1) against the paper's omega_paper = -gdot/2 (Eq. 2 with S = 0, alpha = 1): they
// carry no information on b, so the collapse fit leaves them out of its degrees of freedom and
// resampling units and reports their slope k of omega_paper = -k gdot against 1/2 instead: per
// sphere realisation (case_fit.h: weighted line through the origin over the kinematic_ok slices,
// Birge-scaled error), and pooled over realisations as the mean of the realisations' k with the
// standard error of that mean (their scatter) and a Student-t 95% interval on n - 1 dof; with one
// realisation the pooled value is its k with its slope error and a normal interval.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "rodflow/fit/case_profile.h"

namespace rodflow::fit {

struct SphereRealisation {
  std::string name, group;
  int replica = 0;
  bool ok = false;
  int points = 0;
  double k = CaseProfile::kUnknown, k_err = CaseProfile::kUnknown;  // k_err Birge-scaled
};

struct SphereRotation {
  std::vector<SphereRealisation> realisations;  // every case with R = 1
  int n_used = 0;                               // realisations with a k
  double k = CaseProfile::kUnknown;             // pooled
  double k_err = CaseProfile::kUnknown;         // its standard error
  std::array<double, 2> ci95 = {CaseProfile::kUnknown, CaseProfile::kUnknown};
  double pull = CaseProfile::kUnknown;          // (k - 1/2) / k_err
  std::string method;  // "mean-t" (over realisations), "slope" (one realisation) or "" (none)
  bool available() const { return n_used > 0; }
  // "spheres k = 0.497 ± 0.004 (95% CI 0.488–0.506, 3 realisations; 1/2 expected)"
  std::string BriefReport() const;
};

SphereRotation sphere_rotation(const std::vector<CaseProfile>& cases);

// The two-sided 95% Student-t quantile on dof degrees of freedom (GSL; 1.96 as dof -> inf).
double student_t_quantile95(int dof);

}  // namespace rodflow::fit
