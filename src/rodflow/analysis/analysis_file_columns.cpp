// The analysis file's column lists (analysis_file_columns.h).
#include "rodflow/analysis/analysis_file_columns.h"

namespace rodflow::analysis::file_columns {

std::vector<Column> drift_columns(const Profiles& p) { return {{"S_drift_z", &p.S_drift_z}, {"k_drift_z", &p.k_drift_z}}; }

ProfileColumns profile_columns(const Profiles& p) {
  return {{{"z", &p.z}, {"z_mean", &p.z_mean}, {"n", &p.n}, {"v", &p.v}, {"v_err", &p.v_err}, {"dvdz", &p.dvdz},
           {"dvdz_err", &p.dvdz_err}, {"gdot", &p.gdot}, {"gdot_err", &p.gdot_err}, {"omega_y", &p.omega_y},
           {"omega_paper", &p.omega_paper}, {"omega_err", &p.omega_err}, {"S", &p.S}, {"S_err", &p.S_err},
           {"S_planar", &p.S_planar}, {"S_planar_err", &p.S_planar_err}, {"S_director3d", &p.S_director3d},
           {"S_director3d_err", &p.S_director3d_err}, {"S_qtensor", &p.S_qtensor}, {"S_qtensor_err", &p.S_qtensor_err},
           {"theta_bar", &p.theta_bar}, {"theta_bar_err", &p.theta_bar_err}, {"phi", &p.phi}, {"phi_err", &p.phi_err},
           {"strain", &p.strain}, {"dvdz_inslice", &p.dvdz_inslice}, {"dvdz_inslice_err", &p.dvdz_inslice_err},
           {"dvdz_central", &p.dvdz_central}, {"dvdz_central_err", &p.dvdz_central_err},
           {"dvdz_spline", &p.dvdz_spline}, {"dvdz_spline_err", &p.dvdz_spline_err}, {"dvdz_creep", &p.dvdz_creep},
           {"v_rescaled", &p.v_rescaled}, {"talbot_rate", &p.talbot_rate}},
          {{"kinematic_ok", &p.kinematic_ok}, {"orientation_ok", &p.orientation_ok}, {"zone", &p.zone}},
          {{"drift_tested", &p.drift_tested}, {"steady_ok", &p.steady_ok}}};
}

std::vector<Column> orientation_columns(const OrientationResult& o) {
  return {{"theta_centre", &o.theta_centres}, {"pdf", &o.pdf}, {"pdf_err", &o.pdf_err},
          {"omega_theta", &o.omega_theta}, {"omega_theta_err", &o.omega_theta_err}, {"jeffery", &o.jeffery},
          {"counts", &o.counts}};
}

std::vector<Column> transient_columns(const Transient& t) {
  return {{"time", &t.time}, {"gamma_g", &t.gamma_g}, {"gamma_min", &t.gamma_min}, {"S", &t.S},
          {"S_planar", &t.S_planar}, {"S_director3d", &t.S_director3d}, {"S_qtensor", &t.S_qtensor},
          {"height", &t.height}};
}

std::vector<Column> transverse_columns(const TransverseProfile& t) {
  return {{"y", &t.y}, {"n", &t.n}, {"v", &t.v}, {"omega_y", &t.omega_y}, {"v_rescaled", &t.v_rescaled},
          {"omega_rescaled", &t.omega_rescaled}};
}

std::vector<std::pair<std::string, double>> zone_values(const ZoneResult& z) {
  return {{"shear_lo", z.shear_lo}, {"shear_hi", z.shear_hi}, {"creep_lo", z.creep_lo}, {"creep_hi", z.creep_hi},
          {"creep_lambda", z.creep_lambda}, {"creep_lambda_err", z.creep_lambda_err}, {"creep_vc", z.creep_vc},
          {"creep_zc", z.creep_zc}, {"creep_rms_log", z.creep_rms_log}, {"slip_velocity", z.slip_velocity},
          {"drive_velocity", z.drive_velocity}, {"localized", z.localized ? 1.0 : 0.0}};
}

std::vector<std::pair<std::string, double>> global_values(const GlobalResult& g) {
  return {{"S", g.S}, {"S_err", g.S_err}, {"S_planar", g.S_planar}, {"S_planar_err", g.S_planar_err},
          {"S_director3d", g.S_director3d}, {"S_director3d_err", g.S_director3d_err}, {"S_qtensor", g.S_qtensor},
          {"S_qtensor_err", g.S_qtensor_err}, {"theta_bar", g.theta_bar}, {"theta_bar_err", g.theta_bar_err},
          {"s2d", g.s2d}, {"k", g.k}, {"k_err", g.k_err}, {"k_chi2_dof", g.k_chi2_dof},
          {"aspect_ratio", g.aspect_ratio}, {"jeffery_orbit_average", g.jeffery_orbit_average},
          {"talbot_rate", g.talbot_rate}, {"kinematic_slices", static_cast<double>(g.kinematic_slices)},
          {"orientation_slices", static_cast<double>(g.orientation_slices)},
          {"window_frames", static_cast<double>(g.window_frames)}, {"bodies", static_cast<double>(g.bodies)},
          {"drift_tested_slices", static_cast<double>(g.drift.tested)},
          {"drift_flagged_slices", static_cast<double>(g.drift.flagged)},
          {"drift_admitted_tested_slices", static_cast<double>(g.drift.admitted_tested)},
          {"drift_admitted_flagged_slices", static_cast<double>(g.drift.admitted_flagged)},
          {"drift_max_abs_z", g.drift.max_abs_z}, {"drift_admitted_max_abs_z", g.drift.admitted_max_abs_z}};
}

}  // namespace rodflow::analysis::file_columns
