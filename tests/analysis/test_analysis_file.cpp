// The analysis file (docs/analysis-file.md): write_analysis_file -> read_analysis_file gives
// back every dataset and attribute (a round trip with distinct values in every field), and bad
// files are DataErrors naming the file (not HDF5, not an analysis file, a missing dataset); a file
// written before the drift test (no drift columns or attributes) reads as untested, and the drift
// columns are stored as double z and uint8 verdicts. An AnalysisFileWriter (opened before the
// result, on another thread) destroyed without writing leaves the old file and no temporary.
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "rodflow/analysis/analysis_file.h"
#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::analysis {
namespace {

// Distinct values for every field: v[i] = base + i / 8, so a swapped or misnamed column shows.
std::vector<double> values(double base, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = base + 0.125 * static_cast<double>(i);
  return v;
}

CaseResult make_result() {
  CaseResult r;
  const std::size_t n = 5;
  Profiles& p = r.profiles;
  double base = 1.0;
  for (std::vector<double>* v :
       {&p.z, &p.z_mean, &p.n, &p.v, &p.v_err, &p.dvdz, &p.dvdz_err, &p.gdot, &p.gdot_err, &p.omega_y,
        &p.omega_paper, &p.omega_err, &p.S, &p.S_err, &p.S_planar, &p.S_planar_err, &p.S_director3d,
        &p.S_director3d_err, &p.S_qtensor, &p.S_qtensor_err, &p.theta_bar, &p.theta_bar_err, &p.phi, &p.phi_err,
        &p.strain, &p.dvdz_inslice, &p.dvdz_inslice_err, &p.dvdz_central, &p.dvdz_central_err, &p.dvdz_spline,
        &p.dvdz_spline_err, &p.dvdz_creep, &p.v_rescaled, &p.talbot_rate})
    *v = values(base += 10.0, n);
  p.dvdz_creep[1] = std::numeric_limits<double>::quiet_NaN();  // NaN survives
  p.kinematic_ok = {1, 0, 1, 1, 0};
  p.orientation_ok = {0, 0, 1, 1, 1};
  p.zone = {0, 0, 1, -1, 1};
  p.S_drift_z = {0.5, -2.5, std::numeric_limits<double>::quiet_NaN(), 1.25, 3.0};
  p.k_drift_z = {-0.75, 0.25, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(), 0.5};
  p.drift_tested = {1, 1, 0, 1, 1};
  p.steady_ok = {1, 0, 0, 1, 0};
  r.zones.zone = p.zone;
  r.zones.dvdz_creep = p.dvdz_creep;
  r.zones.v_rescaled = p.v_rescaled;
  OrientationResult& o = r.orientation;
  o.theta_edges = values(-90.0, 5);
  for (std::vector<double>* v :
       {&o.theta_centres, &o.pdf, &o.pdf_err, &o.omega_theta, &o.omega_theta_err, &o.jeffery, &o.counts})
    *v = values(base += 10.0, 4);
  GlobalResult& g = r.global;
  for (double* x : {&g.S, &g.S_err, &g.S_planar, &g.S_planar_err, &g.S_director3d, &g.S_director3d_err, &g.S_qtensor,
                    &g.S_qtensor_err, &g.theta_bar, &g.theta_bar_err, &g.s2d, &g.k, &g.k_err, &g.k_chi2_dof,
                    &g.aspect_ratio, &g.jeffery_orbit_average, &g.talbot_rate})
    *x = (base += 0.5);
  g.kinematic_slices = 3;
  g.orientation_slices = 4;
  g.window_frames = 17;
  g.bodies = 400;
  g.drift = {4, 2, 3, 1, 3.0, 2.5};
  Transient& t = r.transient;
  for (std::vector<double>* v : {&t.time, &t.gamma_g, &t.gamma_min, &t.S, &t.S_planar, &t.S_director3d, &t.S_qtensor,
                                 &t.height})
    *v = values(base += 10.0, 6);
  ZoneResult& z = r.zones;
  z.localized = true;
  for (double* x : {&z.shear_lo, &z.shear_hi, &z.creep_lo, &z.creep_hi, &z.creep_lambda, &z.creep_lambda_err,
                    &z.creep_vc, &z.creep_zc, &z.creep_rms_log, &z.slip_velocity, &z.drive_velocity})
    *x = (base += 0.25);
  for (const char* zone : {"creep", "shear"}) {
    TransverseProfile tp;
    tp.zone = zone;
    for (std::vector<double>* v : {&tp.y, &tp.n, &tp.v, &tp.omega_y, &tp.v_rescaled, &tp.omega_rescaled})
      *v = values(base += 10.0, 3);
    r.transverse.push_back(tp);
  }
  AnalysisOptions& op = r.options;
  op.slice = 2.5;
  op.bulk = 1.25;
  op.shear_start = 7.0;
  op.window_start.reset();
  op.auto_window_strain = 12.0;
  op.strain_kinematic = 3.0;
  op.strain_orientation.reset();  // automatic
  op.order = OrderParameter::kQtensor;
  op.derivative = DerivativeMethod::kSpline;
  op.theta_bins = 18;
  op.transverse_bin = 0.5;
  op.min_bodies = 2.0;
  op.min_blocks = 6;
  op.drift_threshold = 2.5;
  op.zones.tol_log = 0.2;
  op.zones.linear_ratio = 3.0;
  op.zones.min_points = 4;
  op.group = "cs_R2";  // a campaign's realisation: replica 3 of case cs_R2
  op.replica = 3;
  CaseSetup& s = r.setup;
  s.shear_start = 7.0;
  s.shear_start_source = ShearStartSource::kOption;
  s.window_start = 9.5;
  s.window_source = WindowSource::kAutoStrain;
  s.t_end = 12.0;
  s.sidewalls = true;
  s.lx = 21.0;
  s.ly = 10.0;
  s.bottom_drive = false;
  s.drive_velocity = -1.5;
  s.drive_velocity_source = DriveVelocitySource::kDrivingWall;
  s.aspect_ratio = 2.0;
  s.kind = "cs";
  s.blocks_capped = 3;
  s.strain_kinematic = 3.0;
  s.strain_kinematic_source = StrainThresholdSource::kOption;
  s.strain_orientation = 0.42;
  s.strain_orientation_source = StrainThresholdSource::kRunLength;
  s.max_strain = 0.84;
  s.notices = {"first notice", "second notice"};
  return r;
}

void expect_same(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(b[i])) EXPECT_TRUE(std::isnan(a[i])) << what << "[" << i << "]";
    else EXPECT_EQ(a[i], b[i]) << what << "[" << i << "]";
  }
}

TEST(AnalysisFile, RoundTrip) {
  test::TempDir dir;
  const CaseResult w = make_result();
  schema::TrajectoryHeader h;
  h.scene.strings = {{"kind", "cs"}, {"name", "R2_mu0.3"}};
  h.scene.numbers = {{"aspect_ratio", 2.0}, {"mu_p", 0.3}, {"mu_w", 0.4}, {"ly", 10.0}, {"m_tilde", 1.2},
                     {"v_tilde", 1.0}, {"psi_deg", 0.0}};
  h.scene.toml = "[scene]\nkind = \"cs\"\n";
  h.provenance.source = "synthetic test";
  const AnalysisProvenance prov{"traj.h5", "rodflow analyze traj.h5 -o a.h5", "0.1.0", "2026-01-01T00:00:00Z"};
  write_analysis_file(dir / "a.h5", w, h, prov);
  const AnalysisFile f = read_analysis_file(dir / "a.h5");
  const CaseResult& r = f.result;

  const Profiles &p = r.profiles, &q = w.profiles;
  expect_same(p.z, q.z, "z");
  expect_same(p.z_mean, q.z_mean, "z_mean");
  expect_same(p.n, q.n, "n");
  expect_same(p.v, q.v, "v");
  expect_same(p.v_err, q.v_err, "v_err");
  expect_same(p.dvdz, q.dvdz, "dvdz");
  expect_same(p.dvdz_err, q.dvdz_err, "dvdz_err");
  expect_same(p.gdot, q.gdot, "gdot");
  expect_same(p.gdot_err, q.gdot_err, "gdot_err");
  expect_same(p.omega_y, q.omega_y, "omega_y");
  expect_same(p.omega_paper, q.omega_paper, "omega_paper");
  expect_same(p.omega_err, q.omega_err, "omega_err");
  expect_same(p.S, q.S, "S");
  expect_same(p.S_err, q.S_err, "S_err");
  expect_same(p.S_planar, q.S_planar, "S_planar");
  expect_same(p.S_planar_err, q.S_planar_err, "S_planar_err");
  expect_same(p.S_director3d, q.S_director3d, "S_director3d");
  expect_same(p.S_director3d_err, q.S_director3d_err, "S_director3d_err");
  expect_same(p.S_qtensor, q.S_qtensor, "S_qtensor");
  expect_same(p.S_qtensor_err, q.S_qtensor_err, "S_qtensor_err");
  expect_same(p.theta_bar, q.theta_bar, "theta_bar");
  expect_same(p.theta_bar_err, q.theta_bar_err, "theta_bar_err");
  expect_same(p.phi, q.phi, "phi");
  expect_same(p.phi_err, q.phi_err, "phi_err");
  expect_same(p.strain, q.strain, "strain");
  expect_same(p.dvdz_inslice, q.dvdz_inslice, "dvdz_inslice");
  expect_same(p.dvdz_inslice_err, q.dvdz_inslice_err, "dvdz_inslice_err");
  expect_same(p.dvdz_central, q.dvdz_central, "dvdz_central");
  expect_same(p.dvdz_central_err, q.dvdz_central_err, "dvdz_central_err");
  expect_same(p.dvdz_spline, q.dvdz_spline, "dvdz_spline");
  expect_same(p.dvdz_spline_err, q.dvdz_spline_err, "dvdz_spline_err");
  expect_same(p.dvdz_creep, q.dvdz_creep, "dvdz_creep");
  expect_same(p.v_rescaled, q.v_rescaled, "v_rescaled");
  expect_same(p.talbot_rate, q.talbot_rate, "talbot_rate");
  EXPECT_EQ(p.kinematic_ok, q.kinematic_ok);
  EXPECT_EQ(p.orientation_ok, q.orientation_ok);
  EXPECT_EQ(p.zone, q.zone);
  expect_same(p.S_drift_z, q.S_drift_z, "S_drift_z");
  expect_same(p.k_drift_z, q.k_drift_z, "k_drift_z");
  EXPECT_EQ(p.drift_tested, q.drift_tested);
  EXPECT_EQ(p.steady_ok, q.steady_ok);
  EXPECT_EQ(r.zones.zone, q.zone);
  expect_same(r.zones.v_rescaled, q.v_rescaled, "zones.v_rescaled");

  const OrientationResult &o = r.orientation, &oo = w.orientation;
  expect_same(o.theta_edges, oo.theta_edges, "theta_edges");
  expect_same(o.theta_centres, oo.theta_centres, "theta_centres");
  expect_same(o.pdf, oo.pdf, "pdf");
  expect_same(o.pdf_err, oo.pdf_err, "pdf_err");
  expect_same(o.omega_theta, oo.omega_theta, "omega_theta");
  expect_same(o.omega_theta_err, oo.omega_theta_err, "omega_theta_err");
  expect_same(o.jeffery, oo.jeffery, "jeffery");
  expect_same(o.counts, oo.counts, "counts");

  const GlobalResult &g = r.global, &gg = w.global;
  EXPECT_EQ(g.S, gg.S);
  EXPECT_EQ(g.S_err, gg.S_err);
  EXPECT_EQ(g.S_planar, gg.S_planar);
  EXPECT_EQ(g.S_planar_err, gg.S_planar_err);
  EXPECT_EQ(g.S_director3d, gg.S_director3d);
  EXPECT_EQ(g.S_director3d_err, gg.S_director3d_err);
  EXPECT_EQ(g.S_qtensor, gg.S_qtensor);
  EXPECT_EQ(g.S_qtensor_err, gg.S_qtensor_err);
  EXPECT_EQ(g.theta_bar, gg.theta_bar);
  EXPECT_EQ(g.theta_bar_err, gg.theta_bar_err);
  EXPECT_EQ(g.s2d, gg.s2d);
  EXPECT_EQ(g.k, gg.k);
  EXPECT_EQ(g.k_err, gg.k_err);
  EXPECT_EQ(g.k_chi2_dof, gg.k_chi2_dof);
  EXPECT_EQ(g.aspect_ratio, gg.aspect_ratio);
  EXPECT_EQ(g.jeffery_orbit_average, gg.jeffery_orbit_average);
  EXPECT_EQ(g.talbot_rate, gg.talbot_rate);
  EXPECT_EQ(g.kinematic_slices, gg.kinematic_slices);
  EXPECT_EQ(g.orientation_slices, gg.orientation_slices);
  EXPECT_EQ(g.window_frames, gg.window_frames);
  EXPECT_EQ(g.bodies, gg.bodies);
  EXPECT_EQ(g.drift.tested, gg.drift.tested);
  EXPECT_EQ(g.drift.flagged, gg.drift.flagged);
  EXPECT_EQ(g.drift.admitted_tested, gg.drift.admitted_tested);
  EXPECT_EQ(g.drift.admitted_flagged, gg.drift.admitted_flagged);
  EXPECT_EQ(g.drift.max_abs_z, gg.drift.max_abs_z);
  EXPECT_EQ(g.drift.admitted_max_abs_z, gg.drift.admitted_max_abs_z);

  const Transient &t = r.transient, &tt = w.transient;
  expect_same(t.time, tt.time, "time");
  expect_same(t.gamma_g, tt.gamma_g, "gamma_g");
  expect_same(t.gamma_min, tt.gamma_min, "gamma_min");
  expect_same(t.S, tt.S, "transient S");
  expect_same(t.S_planar, tt.S_planar, "transient S_planar");
  expect_same(t.S_director3d, tt.S_director3d, "transient S_director3d");
  expect_same(t.S_qtensor, tt.S_qtensor, "transient S_qtensor");
  expect_same(t.height, tt.height, "height");

  const ZoneResult &z = r.zones, &zz = w.zones;
  EXPECT_EQ(z.localized, zz.localized);
  for (auto [a, b] : {std::pair{z.shear_lo, zz.shear_lo}, {z.shear_hi, zz.shear_hi}, {z.creep_lo, zz.creep_lo},
                      {z.creep_hi, zz.creep_hi}, {z.creep_lambda, zz.creep_lambda},
                      {z.creep_lambda_err, zz.creep_lambda_err}, {z.creep_vc, zz.creep_vc}, {z.creep_zc, zz.creep_zc},
                      {z.creep_rms_log, zz.creep_rms_log}, {z.slip_velocity, zz.slip_velocity},
                      {z.drive_velocity, zz.drive_velocity}})
    EXPECT_EQ(a, b);

  ASSERT_EQ(r.transverse.size(), 2u);  // read back in name order
  for (const TransverseProfile& tr : r.transverse) {
    const TransverseProfile& ref = tr.zone == "creep" ? w.transverse[0] : w.transverse[1];
    EXPECT_EQ(tr.zone, ref.zone);
    expect_same(tr.y, ref.y, tr.zone + " y");
    expect_same(tr.n, ref.n, tr.zone + " n");
    expect_same(tr.v, ref.v, tr.zone + " v");
    expect_same(tr.omega_y, ref.omega_y, tr.zone + " omega_y");
    expect_same(tr.v_rescaled, ref.v_rescaled, tr.zone + " v_rescaled");
    expect_same(tr.omega_rescaled, ref.omega_rescaled, tr.zone + " omega_rescaled");
  }
  EXPECT_NE(r.transverse[0].zone, r.transverse[1].zone);

  const AnalysisOptions &op = r.options, &oq = w.options;
  EXPECT_EQ(op.slice, oq.slice);
  EXPECT_EQ(op.bulk, oq.bulk);
  EXPECT_EQ(op.shear_start, oq.shear_start);
  EXPECT_FALSE(op.window_start.has_value());  // unset survives the round trip
  EXPECT_EQ(op.auto_window_strain, oq.auto_window_strain);
  EXPECT_EQ(op.strain_kinematic, oq.strain_kinematic);
  EXPECT_EQ(op.strain_orientation, oq.strain_orientation);
  EXPECT_FALSE(op.strain_orientation.has_value());  // automatic survives the round trip
  EXPECT_EQ(op.order, oq.order);
  EXPECT_EQ(op.derivative, oq.derivative);
  EXPECT_EQ(op.theta_bins, oq.theta_bins);
  EXPECT_EQ(op.transverse_bin, oq.transverse_bin);
  EXPECT_EQ(op.min_bodies, oq.min_bodies);
  EXPECT_EQ(op.min_blocks, oq.min_blocks);
  EXPECT_EQ(op.drift_threshold, oq.drift_threshold);
  EXPECT_EQ(op.zones.tol_log, oq.zones.tol_log);
  EXPECT_EQ(op.zones.linear_ratio, oq.zones.linear_ratio);
  EXPECT_EQ(op.zones.min_points, oq.zones.min_points);
  EXPECT_EQ(op.group, "cs_R2");
  EXPECT_EQ(op.replica, 3);
  // As the fits read them: /parameters attributes, the replica an integer.
  const AnalysisProfiles ap = read_analysis_profiles(dir / "a.h5");
  EXPECT_EQ(ap.parameters.at("group"), "cs_R2");
  EXPECT_EQ(ap.parameters.at("replica"), "3");
  {
    const hid_t file = H5Fopen((dir / "a.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t attr = H5Aopen_by_name(file, "/parameters", "replica", H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Aget_type(attr);
    EXPECT_EQ(H5Tget_class(type), H5T_INTEGER);
    H5Tclose(type);
    H5Aclose(attr);
    H5Fclose(file);
  }

  const CaseSetup &s = r.setup, &ss = w.setup;
  EXPECT_EQ(s.shear_start, ss.shear_start);
  EXPECT_EQ(s.shear_start_source, ss.shear_start_source);
  EXPECT_EQ(s.window_start, ss.window_start);
  EXPECT_EQ(s.window_source, ss.window_source);
  EXPECT_EQ(s.t_end, ss.t_end);
  EXPECT_EQ(s.sidewalls, ss.sidewalls);
  EXPECT_EQ(s.lx, ss.lx);
  EXPECT_EQ(s.ly, ss.ly);
  EXPECT_EQ(s.bottom_drive, ss.bottom_drive);
  EXPECT_EQ(s.drive_velocity, ss.drive_velocity);
  EXPECT_EQ(s.drive_velocity_source, ss.drive_velocity_source);
  EXPECT_EQ(s.aspect_ratio, ss.aspect_ratio);
  EXPECT_EQ(s.kind, ss.kind);
  EXPECT_EQ(s.blocks_capped, ss.blocks_capped);
  EXPECT_EQ(s.strain_kinematic, ss.strain_kinematic);
  EXPECT_EQ(s.strain_kinematic_source, ss.strain_kinematic_source);
  EXPECT_EQ(s.strain_orientation, ss.strain_orientation);
  EXPECT_EQ(s.strain_orientation_source, ss.strain_orientation_source);
  EXPECT_EQ(s.max_strain, ss.max_strain);
  EXPECT_EQ(s.notices, ss.notices);

  EXPECT_EQ(f.scene.numbers, h.scene.numbers);
  EXPECT_EQ(f.scene.strings, h.scene.strings);
  EXPECT_EQ(f.scene.toml, h.scene.toml);
  EXPECT_EQ(f.provenance.trajectory, prov.trajectory);
  EXPECT_EQ(f.provenance.command_line, prov.command_line);
  EXPECT_EQ(f.provenance.code_version, prov.code_version);
  EXPECT_EQ(f.provenance.created, prov.created);
  EXPECT_EQ(f.trajectory_source, "synthetic test");
  EXPECT_EQ(f.path, dir / "a.h5");
}

TEST(AnalysisFile, DriftColumnsTypesAndProfilesReader) {
  test::TempDir dir;
  write_analysis_file(dir / "a.h5", make_result(), schema::TrajectoryHeader{}, AnalysisProvenance{});
  {
    const hid_t f = H5Fopen((dir / "a.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    for (const char* name : {"/profiles/steady_ok", "/profiles/drift_tested"}) {
      const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
      const hid_t t = H5Dget_type(d);
      EXPECT_EQ(H5Tget_class(t), H5T_INTEGER) << name;
      EXPECT_EQ(H5Tget_size(t), 1u) << name;
      EXPECT_EQ(H5Tget_sign(t), H5T_SGN_NONE) << name;
      H5Tclose(t);
      H5Dclose(d);
    }
    H5Fclose(f);
  }
  const AnalysisProfiles p = read_analysis_profiles(dir / "a.h5");
  EXPECT_EQ(p.steady_ok, (std::vector<double>{1, 0, 0, 1, 0}));
  EXPECT_EQ(p.drift_tested, (std::vector<double>{1, 1, 0, 1, 1}));
  ASSERT_EQ(p.S_drift_z.size(), 5u);
  EXPECT_EQ(p.S_drift_z[1], -2.5);
  EXPECT_TRUE(std::isnan(p.k_drift_z[3]));
}

TEST(AnalysisFile, FileWithoutDriftTestReadsAsUntested) {
  test::TempDir dir;
  write_analysis_file(dir / "a.h5", make_result(), schema::TrajectoryHeader{}, AnalysisProvenance{});
  {
    const hid_t f = H5Fopen((dir / "a.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    for (const char* name : {"/profiles/S_drift_z", "/profiles/k_drift_z", "/profiles/steady_ok", "/profiles/drift_tested"})
      ASSERT_GE(H5Ldelete(f, name, H5P_DEFAULT), 0) << name;
    for (const char* name : {"drift_tested_slices", "drift_flagged_slices", "drift_admitted_tested_slices",
                             "drift_admitted_flagged_slices", "drift_max_abs_z", "drift_admitted_max_abs_z"})
      ASSERT_GE(H5Adelete_by_name(f, "/global", name, H5P_DEFAULT), 0) << name;
    ASSERT_GE(H5Adelete_by_name(f, "/parameters/analysis", "drift_threshold", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  const AnalysisFile a = read_analysis_file(dir / "a.h5");
  const Profiles& p = a.result.profiles;
  ASSERT_EQ(p.S_drift_z.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_TRUE(std::isnan(p.S_drift_z[k]) && std::isnan(p.k_drift_z[k])) << k;
    EXPECT_EQ(p.steady_ok[k], 0) << k;
    EXPECT_EQ(p.drift_tested[k], 0) << k;
  }
  EXPECT_EQ(a.result.global.drift.tested, 0u);
  EXPECT_TRUE(std::isnan(a.result.global.drift.max_abs_z));
  EXPECT_EQ(a.result.options.drift_threshold, AnalysisOptions{}.drift_threshold);
  EXPECT_TRUE(read_analysis_profiles(dir / "a.h5").steady_ok.empty());
}

TEST(AnalysisFile, WithoutGroupAndReplicaNeitherAttributeIsWritten) {
  test::TempDir dir;
  CaseResult w = make_result();
  w.options.group.clear();  // an analysis run by hand, not a campaign's realisation
  w.options.replica = 0;
  schema::TrajectoryHeader h;
  h.provenance.source = "synthetic test";
  write_analysis_file(dir / "a.h5", w, h, {"traj.h5", "rodflow analyze", "0.1.0", "2026-01-01T00:00:00Z"});
  const AnalysisFile f = read_analysis_file(dir / "a.h5");
  EXPECT_EQ(f.result.options.group, "");
  EXPECT_EQ(f.result.options.replica, 0);
  const AnalysisProfiles ap = read_analysis_profiles(dir / "a.h5");
  EXPECT_EQ(ap.parameters.count("group"), 0u);
  EXPECT_EQ(ap.parameters.count("replica"), 0u);
}

// The message of the DataError read_analysis_file throws, "" when it does not throw.
std::string read_error(const std::filesystem::path& p) {
  try {
    (void)read_analysis_file(p);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(AnalysisFile, BadFilesNameTheFile) {
  test::TempDir dir;
  EXPECT_NE(read_error(dir / "missing.h5").find((dir / "missing.h5").string() + ": no such file"), std::string::npos);
  { std::ofstream(dir / "text.h5") << "not hdf5\n"; }
  EXPECT_NE(read_error(dir / "text.h5").find((dir / "text.h5").string()), std::string::npos);
  // An HDF5 file that is not an analysis file.
  {
    const hid_t f = H5Fcreate((dir / "other.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(H5Gcreate2(f, "/particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Fclose(f);
  }
  EXPECT_NE(read_error(dir / "other.h5").find((dir / "other.h5").string() + ": not a rodflow analysis file"),
            std::string::npos);
  // A missing dataset.
  write_analysis_file(dir / "a.h5", make_result(), schema::TrajectoryHeader{}, AnalysisProvenance{});
  {
    const hid_t f = H5Fopen((dir / "a.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(H5Ldelete(f, "/profiles/omega_paper", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  const std::string e = read_error(dir / "a.h5");
  EXPECT_NE(e.find((dir / "a.h5").string()), std::string::npos) << e;
  EXPECT_NE(e.find("/profiles/omega_paper"), std::string::npos) << e;
}


TEST(AnalysisFile, WriterOpenedEarlyWritesOnceOrLeavesTheOldFile) {
  test::TempDir dir;
  const auto path = dir / "a.h5";
  const auto entries = [&] {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) n += e.path().filename() != "a.h5.lock";
    return n;
  };
  { std::ofstream(path) << "the user's old file\n"; }
  { AnalysisFileWriter unwritten(path); }  // e.g. the analysis threw: nothing written
  std::ifstream old(path);
  std::string line;
  std::getline(old, line);
  EXPECT_EQ(line, "the user's old file");
  EXPECT_EQ(entries(), 1u);  // no temporary left
  {
    AnalysisFileWriter w(path);
    w.write(make_result(), schema::TrajectoryHeader{}, {"traj.h5", "rodflow analyze", "0.1.0", "2026-01-01T00:00:00Z"});
  }
  EXPECT_EQ(read_analysis_file(path).provenance.command_line, "rodflow analyze");
  EXPECT_EQ(entries(), 1u);
}

}  // namespace
}  // namespace rodflow::analysis
