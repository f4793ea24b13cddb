// What the per-case analysis produces (case_analysis.h): slice profiles, orientation statistics,
// global values, the transient, zones and transverse profiles. Column meanings, units and signs:
// docs/analysis-file.md and docs/conventions.md.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "rodflow/analysis/analysis_options.h"
#include "rodflow/analysis/zones.h"

namespace rodflow::analysis {

struct Profiles {
  std::vector<double> z, z_mean, n, v, v_err, dvdz, dvdz_err, gdot, gdot_err, omega_y, omega_paper, omega_err;
  std::vector<double> S, S_err, S_planar, S_planar_err, S_director3d, S_director3d_err, S_qtensor, S_qtensor_err;
  std::vector<double> theta_bar, theta_bar_err, phi, phi_err, strain;
  std::vector<double> dvdz_inslice, dvdz_inslice_err, dvdz_central, dvdz_central_err, dvdz_spline, dvdz_spline_err;
  std::vector<double> dvdz_creep, v_rescaled;
  // Talbot et al. (2024) <omega>/gdot from the slice's S2D = (4 S_planar - 1)/3 and theta_bar.
  std::vector<double> talbot_rate;
  std::vector<int> kinematic_ok, orientation_ok, zone;
  // The drift test (drift_test.h): z of second minus first half of the window for S and k, and
  // the verdicts (uint8 0/1).
  std::vector<double> S_drift_z, k_drift_z;
  std::vector<std::uint8_t> drift_tested, steady_ok;
};

struct OrientationResult {
  std::vector<double> theta_edges, theta_centres, pdf, pdf_err, omega_theta, omega_theta_err, jeffery, counts;
};

// The drift test over the slices (drift_test.h): tested and flagged (tested, not steady) slices,
// the largest finite |z|; the same over the admitted slices (kinematic_ok or orientation_ok).
struct DriftSummary {
  std::size_t tested = 0, flagged = 0, admitted_tested = 0, admitted_flagged = 0;
  double max_abs_z = std::numeric_limits<double>::quiet_NaN();
  double admitted_max_abs_z = std::numeric_limits<double>::quiet_NaN();
};

struct GlobalResult {
  double S = 0, S_err = 0, S_planar = 0, S_planar_err = 0, S_director3d = 0, S_director3d_err = 0;
  double S_qtensor = 0, S_qtensor_err = 0, theta_bar = 0, theta_bar_err = 0, s2d = 0;
  double k = 0, k_err = 0, k_chi2_dof = 0;
  double aspect_ratio = 1, jeffery_orbit_average = 0, talbot_rate = 0;
  std::size_t kinematic_slices = 0, orientation_slices = 0, window_frames = 0, bodies = 0;
  DriftSummary drift;
};

struct Transient {
  std::vector<double> time, gamma_g, gamma_min, S, S_planar, S_director3d, S_qtensor, height;
};

struct TransverseProfile {
  std::string zone;  // "shear" | "creep"
  std::vector<double> y, n, v, omega_y, v_rescaled, omega_rescaled;
};

struct CaseResult {
  AnalysisOptions options;
  CaseSetup setup;
  Profiles profiles;
  OrientationResult orientation;
  GlobalResult global;
  Transient transient;
  ZoneResult zones;
  std::vector<TransverseProfile> transverse;
};

}  // namespace rodflow::analysis
