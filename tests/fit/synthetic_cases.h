// Synthetic cases for the fit tests: profiles that obey the paper's Eq. 2,
// omega_paper = -(1 - S^b) gdot / 2, with Gaussian noise of known size on omega, S and gdot,
// and the stated errors equal to the noise sizes (so chi2/dof should be ~1 and the
// uncertainties should cover the true b at their nominal rate).
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "rodflow/fit/case_profile.h"

namespace rodflow::fit::test {

struct SyntheticSpec {
  double b = 2.6;
  int n_cases = 8;
  int slices = 12;
  double S_lo = 0.35, S_hi = 0.9;  // case-level S spread evenly across cases
  double omega_noise = 0.003;
  double S_noise = 0.01;
  double gdot_noise = 0.0;
  bool errors = true;
  // Which definition carries the true S; the others get S shifted (planar + 0.1, qtensor - 0.05).
  OrderParameter truth = OrderParameter::kPlanar;
};

inline std::vector<CaseProfile> make_synthetic_cases(const SyntheticSpec& spec, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<CaseProfile> cases;
  for (int c = 0; c < spec.n_cases; ++c) {
    CaseProfile p;
    p.name = "case" + std::to_string(c);
    p.source = p.name + ".synthetic";
    p.aspect_ratio = 1.5 + 0.25 * c;
    const double S_case = spec.n_cases > 1 ? spec.S_lo + (spec.S_hi - spec.S_lo) * c / (spec.n_cases - 1) : spec.S_lo;
    for (int i = 0; i < spec.slices; ++i) {
      const double gdot = 0.02 + 0.6 * std::exp(-0.35 * i);
      // S falls slightly at high shear rate (paper, Fig. 3b inset).
      const double S_true = std::clamp(S_case - 0.05 * gdot, 0.0, 0.999);
      const double omega = -(1 - std::pow(S_true, spec.b)) * gdot / 2;
      p.z.push_back(2.0 * i + 1);
      p.gdot.push_back(gdot + spec.gdot_noise * unit(rng));
      p.omega_paper.push_back(omega + spec.omega_noise * unit(rng));
      const double S_meas = std::clamp(S_true + spec.S_noise * unit(rng), 0.0, 1.0);
      for (OrderParameter d : kAllOrderParameters) {
        const double shift = d == spec.truth ? 0.0 : (d == OrderParameter::kPlanar ? 0.1 : -0.05);
        p.S_by[static_cast<int>(d)].push_back(std::clamp(S_meas + shift, 0.0, 1.0));
        if (spec.errors) p.S_by_err[static_cast<int>(d)].push_back(spec.S_noise);
      }
      p.theta_bar.push_back(10.0);
      if (spec.errors) {
        p.omega_err.push_back(spec.omega_noise);
        p.gdot_err.push_back(spec.gdot_noise);
      }
    }
    p.S = p.S_by[static_cast<int>(spec.truth)];
    p.S_err = p.S_by_err[static_cast<int>(spec.truth)];
    p.s_definition = to_string(spec.truth);
    p.validate();
    cases.push_back(std::move(p));
  }
  return cases;
}

}  // namespace rodflow::fit::test
