// Shear and creep zones of a velocity profile (paper Sec. III, Fig. 2a; App. A), the slip velocity
// at the driving wall and the exponential creep fit.
//
// Criterion (the paper follows Richard et al., Granular Matter 22 (2020) 74, and Pol et al.,
// Phys. Rev. Fluids 8 (2023); here made explicit): order the slices by distance zeta from the
// driving wall. The creep zone is the longest run of slices reaching the far end of the profile
// (slices whose v is not significantly positive, v <= 2 v_err, belong to it but are not fitted)
// on which
//   (a) ln v is linear in zeta: the rms residual of the weighted log-linear fit is <= tol_log;
//   (b) v is not linear in zeta: a straight-line fit of v leaves an rms relative residual at
//       least `linear_ratio` times the log fit's (a linear profile, which goes to zero at the far
//       wall, also looks exponential over its last few slices);
//   (c) v decays away from the wall (lambda > 0), with at least min_points fitted slices and at
//       least one shear slice between it and the wall.
// The shear zone is the rest, from the driving wall. When no run qualifies there is no
// localisation and the whole height is the shear zone (App. A). The fit is
//   v = v_c exp(-(zeta - zeta_c)/lambda), zeta_c the first creep slice;
// its derivative dv/dz = -/+ v/lambda (bottom/top drive) is reported in the creep zone.
// Slip velocity v_s = V - v(slice nearest the driving wall); rescaled v/(V - v_s) (Fig. 2a inset).
#pragma once
#include <span>
#include <vector>

namespace rodflow::analysis {

struct ZoneOptions {
  double tol_log = 0.1;
  double linear_ratio = 2.0;
  std::size_t min_points = 3;
};

struct ZoneResult {
  bool localized = false;
  // In z (d above the bottom reference); [lo, hi) with slice edges.
  double shear_lo = 0.0, shear_hi = 0.0;
  double creep_lo = 0.0, creep_hi = 0.0;  // empty (equal) when not localized
  double creep_lambda = 0.0, creep_lambda_err = 0.0;  // NaN when not localized
  double creep_vc = 0.0, creep_zc = 0.0;
  double creep_rms_log = 0.0;
  double slip_velocity = 0.0;  // NaN without a driving wall velocity
  double drive_velocity = 0.0;
  std::vector<int> zone;              // per slice: 0 shear, 1 creep, -1 unusable
  std::vector<double> dvdz_creep;     // per slice: from the fit in the creep zone, else NaN
  std::vector<double> v_rescaled;     // v / (V - v_s)
};

// z: slice centres (increasing), edges: z_k +- h/2; usable: slices with data; V: driving wall
// velocity (NaN when unknown); bottom_drive: which wall drives.
ZoneResult find_zones(std::span<const double> z, double thickness, std::span<const double> v,
                      std::span<const double> v_err, std::span<const int> usable, double V, bool bottom_drive,
                      const ZoneOptions& options = {});

}  // namespace rodflow::analysis
