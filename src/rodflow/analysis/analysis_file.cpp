#include "rodflow/analysis/analysis_file.h"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <future>
#include <limits>
#include <memory>
#include <sstream>

#include "rodflow/common/hdf5_file.h"
#include "rodflow/common/hdf5_io.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"

namespace rodflow::analysis {

namespace {

namespace names = analysis_names;

using Column = std::pair<std::string, const std::vector<double>*>;

std::vector<double> as_double(const std::vector<int>& v) { return {v.begin(), v.end()}; }

struct ProfileColumns {
  std::vector<Column> doubles;
  std::vector<std::pair<std::string, const std::vector<int>*>> ints;
  std::vector<std::pair<std::string, const std::vector<std::uint8_t>*>> flags;  // uint8 0/1
};

// The drift test's columns (drift_test.h): optional when reading (files written before it).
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

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string table_csv(const std::vector<Column>& cols) {
  std::ostringstream s;
  std::size_t rows = 0;
  for (std::size_t c = 0; c < cols.size(); ++c) {
    s << (c ? "," : "") << cols[c].first;
    rows = std::max(rows, cols[c].second->size());
  }
  s << "\n";
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols.size(); ++c)
      s << (c ? "," : "") << (r < cols[c].second->size() ? number((*cols[c].second)[r]) : "");
    s << "\n";
  }
  return s.str();
}

std::string key_value_csv(const std::vector<std::pair<std::string, double>>& kv) {
  std::ostringstream s;
  s << "key,value\n";
  for (const auto& [k, v] : kv) s << k << "," << number(v) << "\n";
  return s.str();
}

}  // namespace

struct AnalysisFileWriter::Open {
  AtomicOutput out;
  // Destroyed first: waits for the open, then closes the file before out removes it.
  std::future<std::unique_ptr<hdf5::Writer>> writer;
  explicit Open(const std::filesystem::path& path) : out(path) {}
};

AnalysisFileWriter::AnalysisFileWriter(const std::filesystem::path& path) : open_(std::make_unique<Open>(path)) {
  const std::filesystem::path temporary = open_->out.temporary_path();
  auto open = [temporary] { return std::make_unique<hdf5::Writer>(temporary); };
#ifdef H5_HAVE_THREADSAFE
  open_->writer = std::async(std::launch::async, open);
#else
  open_->writer = std::async(std::launch::deferred, open);
#endif
}

AnalysisFileWriter::~AnalysisFileWriter() = default;

void write_analysis_file(const std::filesystem::path& path, const CaseResult& r, const schema::TrajectoryHeader& header,
                         const AnalysisProvenance& prov) {
  AnalysisFileWriter(path).write(r, header, prov);
}

void AnalysisFileWriter::write(const CaseResult& r, const schema::TrajectoryHeader& header, const AnalysisProvenance& prov) {
  assert(open_->writer.valid() && "AnalysisFileWriter::write called twice");
  AtomicOutput& out = open_->out;
  {
    const std::unique_ptr<hdf5::Writer> opened = open_->writer.get();
    hdf5::Writer& w = *opened;
    const ProfileColumns pc = profile_columns(r.profiles);
    for (const auto& [name, v] : pc.doubles) w.dataset(std::string(names::kProfiles) + "/" + name, *v);
    for (const auto& [name, v] : pc.ints) w.dataset(std::string(names::kProfiles) + "/" + name, *v);
    // A result without the drift test (built by hand) is written as untested.
    const std::size_t slices = r.profiles.z.size();
    for (const auto& [name, v] : drift_columns(r.profiles))
      w.dataset(std::string(names::kProfiles) + "/" + name,
                v->empty() ? std::vector<double>(slices, std::numeric_limits<double>::quiet_NaN()) : *v);
    for (const auto& [name, v] : pc.flags)
      w.dataset(std::string(names::kProfiles) + "/" + name, v->empty() ? std::vector<std::uint8_t>(slices, 0) : *v);
    w.attribute(names::kProfiles, "slice_thickness", r.options.slice);
    w.attribute(names::kProfiles, "derivative", to_string(r.options.derivative));
    w.attribute(names::kProfiles, names::kOrderParameter, to_string(r.options.order));
    w.attribute(names::kProfiles, "units", "lengths in d, times in sqrt(d/g), angles in degrees; z above the bottom wall's sphere centres");
    const OrientationResult& o = r.orientation;
    w.dataset("/orientation/theta_edges", o.theta_edges);
    for (const auto& [name, v] : orientation_columns(o))
      w.dataset(std::string(names::kOrientation) + "/" + (name == "theta_centre" ? std::string("theta_centres") : name), *v);
    for (const auto& [k, v] : global_values(r.global)) w.attribute(names::kGlobal, k, v);
    w.attribute(names::kGlobal, names::kOrderParameter, to_string(r.options.order));
    w.attribute(names::kGlobal, "derivative", to_string(r.options.derivative));
    for (const auto& [name, v] : transient_columns(r.transient)) w.dataset(std::string(names::kTransient) + "/" + name, *v);
    for (const auto& [k, v] : zone_values(r.zones)) w.scalar(std::string(names::kZones) + "/" + k, v);
    w.group(names::kTransverse);
    for (const auto& t : r.transverse)
      for (const auto& [name, v] : transverse_columns(t)) w.dataset(std::string(names::kTransverse) + "/" + t.zone + "/" + name, *v);
    // Parameters: the scene, the options, what was inferred, provenance.
    w.group(names::kScene);
    for (const auto& [k, v] : header.scene.numbers) w.attribute(names::kScene, k, v);
    for (const auto& [k, v] : header.scene.strings) w.attribute(names::kScene, k, v);
    if (!header.scene.toml.empty()) w.attribute(names::kScene, "toml", header.scene.toml);
    const AnalysisOptions& op = r.options;
    if (!op.group.empty()) w.attribute(names::kParameters, names::kGroup, op.group);
    if (op.replica > 0) w.integer_attribute(names::kParameters, names::kReplica, op.replica);
    const std::string a = names::kAnalysis;
    w.attribute(a, "slice", op.slice);
    w.attribute(a, "bulk", op.bulk);
    w.attribute(a, "shear_start_option", op.shear_start.value_or(std::numeric_limits<double>::quiet_NaN()));
    w.attribute(a, "window_start_option", op.window_start.value_or(std::numeric_limits<double>::quiet_NaN()));
    w.attribute(a, "auto_window_strain", op.auto_window_strain);
    w.attribute(a, "strain_kinematic", op.strain_kinematic.value_or(std::numeric_limits<double>::quiet_NaN()));
    w.attribute(a, "strain_orientation", op.strain_orientation.value_or(std::numeric_limits<double>::quiet_NaN()));
    w.attribute(a, names::kOrderParameter, to_string(op.order));
    w.attribute(a, "derivative", to_string(op.derivative));
    w.attribute(a, "theta_bins", static_cast<double>(op.theta_bins));
    w.attribute(a, "transverse_bin", op.transverse_bin);
    w.attribute(a, "min_bodies", op.min_bodies);
    w.attribute(a, "min_blocks", static_cast<double>(op.min_blocks));
    w.attribute(a, "drift_threshold", op.drift_threshold);
    w.attribute(a, "zone_tol_log", op.zones.tol_log);
    w.attribute(a, "zone_linear_ratio", op.zones.linear_ratio);
    w.attribute(a, "zone_min_points", static_cast<double>(op.zones.min_points));
    const CaseSetup& s = r.setup;
    const std::string st = names::kSetup;
    w.attribute(st, "shear_start", s.shear_start);
    w.attribute(st, "shear_start_source", to_string(s.shear_start_source));
    w.attribute(st, "window_start", s.window_start);
    w.attribute(st, "window_source", window_source_description(s.window_source, op.auto_window_strain));
    w.attribute(st, "t_end", s.t_end);
    w.attribute(st, "sidewalls", s.sidewalls ? 1.0 : 0.0);
    w.attribute(st, "lx", s.lx);
    w.attribute(st, "ly", s.ly);
    w.attribute(st, "drive", s.bottom_drive ? "bottom" : "top");
    w.attribute(st, "drive_velocity", s.drive_velocity);
    w.attribute(st, "drive_velocity_source", to_string(s.drive_velocity_source));
    w.attribute(st, "aspect_ratio", s.aspect_ratio);
    w.attribute(st, "kind", s.kind);
    w.attribute(st, "blocks_capped", static_cast<double>(s.blocks_capped));
    w.attribute(st, "strain_kinematic", s.strain_kinematic);
    w.attribute(st, "strain_kinematic_source", to_string(s.strain_kinematic_source));
    w.attribute(st, "strain_orientation", s.strain_orientation);
    w.attribute(st, "strain_orientation_source", to_string(s.strain_orientation_source));
    w.attribute(st, "max_strain", s.max_strain);
    std::string notices;
    for (const auto& n : s.notices) notices += (notices.empty() ? "" : "\n") + n;
    w.attribute(st, "notices", notices);
    const std::string pv = names::kProvenance;
    w.attribute(pv, "trajectory", prov.trajectory);
    w.attribute(pv, "trajectory_source", header.provenance.source);
    w.attribute(pv, "command_line", prov.command_line);
    w.attribute(pv, "code_version", prov.code_version);
    w.attribute(pv, "created", prov.created);
    w.close();
  }
  out.commit();
}

namespace {

std::vector<int> as_int(const std::vector<double>& v) {
  std::vector<int> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<int>(std::lround(v[i]));
  return out;
}

std::size_t as_size(double v) { return v > 0 ? static_cast<std::size_t>(std::llround(v)) : 0; }

// The drift test's columns; a file written before the test has none: NaN z, untested, not steady.
void read_drift_columns(const hdf5::Reader& f, const std::string& file, Profiles* p) {
  const std::size_t slices = p->z.size();
  const auto column = [&](const std::string& name, double absent) {
    std::vector<double> v = f.optional_dataset(std::string(names::kProfiles) + "/" + name).value_or(
        std::vector<double>(slices, absent));
    if (v.size() != slices)
      throw DataError(file + ": /profiles/" + name + " has " + std::to_string(v.size()) + " values, /profiles/z has " +
                      std::to_string(slices));
    return v;
  };
  for (const auto& [name, v] : drift_columns(*p))
    *const_cast<std::vector<double>*>(v) = column(name, std::numeric_limits<double>::quiet_NaN());
  for (const auto& [name, v] : profile_columns(*p).flags) {
    const std::vector<double> d = column(name, 0.0);
    auto* out = const_cast<std::vector<std::uint8_t>*>(v);
    out->resize(slices);
    for (std::size_t k = 0; k < slices; ++k) (*out)[k] = d[k] != 0.0 ? 1 : 0;
  }
}

// A count or value attribute of /global that files written before the drift test lack.
double optional_attribute(const hdf5::Reader& f, const char* object, const char* name, double absent) {
  return f.attribute_exists(object, name) ? f.attribute(object, name) : absent;
}

}  // namespace

AnalysisFile read_analysis_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) throw DataError(file + ": no such file");
  const hdf5::Reader f(path);
  if (!f.exists(names::kProfiles) || !f.exists(names::kGlobal))
    throw DataError(file + ": not a rodflow analysis file (no /profiles or /global; trajectories need `rodflow analyze` first)");
  AnalysisFile out;
  out.path = path;
  CaseResult& r = out.result;

  // Profiles: every column profile_columns() writes.
  ProfileColumns pc = profile_columns(r.profiles);
  for (auto& [name, v] : pc.doubles) *const_cast<std::vector<double>*>(v) = f.dataset(std::string(names::kProfiles) + "/" + name);
  for (auto& [name, v] : pc.ints) *const_cast<std::vector<int>*>(v) = as_int(f.dataset(std::string(names::kProfiles) + "/" + name));
  const std::size_t slices = r.profiles.z.size();
  for (const auto& [name, v] : pc.doubles)
    if (v->size() != slices) throw DataError(file + ": /profiles/" + name + " has " + std::to_string(v->size()) +
                                             " values, /profiles/z has " + std::to_string(slices));
  for (const auto& [name, v] : pc.ints)
    if (v->size() != slices) throw DataError(file + ": /profiles/" + name + " has " + std::to_string(v->size()) +
                                             " values, /profiles/z has " + std::to_string(slices));
  read_drift_columns(f, file, &r.profiles);
  r.zones.zone = r.profiles.zone;
  r.zones.dvdz_creep = r.profiles.dvdz_creep;
  r.zones.v_rescaled = r.profiles.v_rescaled;

  // Orientation.
  OrientationResult& o = r.orientation;
  o.theta_edges = f.dataset("/orientation/theta_edges");
  for (const auto& [name, v] : orientation_columns(o))
    *const_cast<std::vector<double>*>(v) =
        f.dataset(std::string(names::kOrientation) + "/" + (name == "theta_centre" ? std::string("theta_centres") : name));

  for (const auto& [name, v] : orientation_columns(o))
    if (v->size() != o.theta_centres.size())
      throw DataError(file + ": /orientation/" + name + " has " + std::to_string(v->size()) +
                      " values, /orientation/theta_centres has " + std::to_string(o.theta_centres.size()));
  if (!o.theta_edges.empty() && o.theta_edges.size() != o.theta_centres.size() + 1)
    throw DataError(file + ": /orientation/theta_edges has " + std::to_string(o.theta_edges.size()) +
                    " values for " + std::to_string(o.theta_centres.size()) + " bins");

  // Global attributes.
  GlobalResult& g = r.global;
  const std::vector<std::pair<std::string, double*>> globals = {
      {"S", &g.S}, {"S_err", &g.S_err}, {"S_planar", &g.S_planar}, {"S_planar_err", &g.S_planar_err},
      {"S_director3d", &g.S_director3d}, {"S_director3d_err", &g.S_director3d_err}, {"S_qtensor", &g.S_qtensor},
      {"S_qtensor_err", &g.S_qtensor_err}, {"theta_bar", &g.theta_bar}, {"theta_bar_err", &g.theta_bar_err},
      {"s2d", &g.s2d}, {"k", &g.k}, {"k_err", &g.k_err}, {"k_chi2_dof", &g.k_chi2_dof},
      {"aspect_ratio", &g.aspect_ratio}, {"jeffery_orbit_average", &g.jeffery_orbit_average},
      {"talbot_rate", &g.talbot_rate}};
  for (const auto& [name, p] : globals) *p = f.attribute(names::kGlobal, name);
  g.kinematic_slices = as_size(f.attribute(names::kGlobal, "kinematic_slices"));
  g.orientation_slices = as_size(f.attribute(names::kGlobal, "orientation_slices"));
  g.window_frames = as_size(f.attribute(names::kGlobal, "window_frames"));
  g.bodies = as_size(f.attribute(names::kGlobal, "bodies"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  g.drift.tested = as_size(optional_attribute(f, names::kGlobal, "drift_tested_slices", 0.0));
  g.drift.flagged = as_size(optional_attribute(f, names::kGlobal, "drift_flagged_slices", 0.0));
  g.drift.admitted_tested = as_size(optional_attribute(f, names::kGlobal, "drift_admitted_tested_slices", 0.0));
  g.drift.admitted_flagged = as_size(optional_attribute(f, names::kGlobal, "drift_admitted_flagged_slices", 0.0));
  g.drift.max_abs_z = optional_attribute(f, names::kGlobal, "drift_max_abs_z", nan);
  g.drift.admitted_max_abs_z = optional_attribute(f, names::kGlobal, "drift_admitted_max_abs_z", nan);

  // Transient.
  for (const auto& [name, v] : transient_columns(r.transient))
    *const_cast<std::vector<double>*>(v) = f.dataset(std::string(names::kTransient) + "/" + name);

  for (const auto& [name, v] : transient_columns(r.transient))
    if (v->size() != r.transient.time.size())
      throw DataError(file + ": /transient/" + name + " and /transient/time differ in length");

  // Zones (scalars).
  ZoneResult& z = r.zones;
  const std::vector<std::pair<std::string, double*>> zones = {
      {"shear_lo", &z.shear_lo}, {"shear_hi", &z.shear_hi}, {"creep_lo", &z.creep_lo}, {"creep_hi", &z.creep_hi},
      {"creep_lambda", &z.creep_lambda}, {"creep_lambda_err", &z.creep_lambda_err}, {"creep_vc", &z.creep_vc},
      {"creep_zc", &z.creep_zc}, {"creep_rms_log", &z.creep_rms_log}, {"slip_velocity", &z.slip_velocity},
      {"drive_velocity", &z.drive_velocity}};
  for (const auto& [name, p] : zones) *p = f.scalar(std::string(names::kZones) + "/" + name);
  z.localized = f.scalar("/zones/localized") != 0.0;

  // Transverse profiles, one group per zone.
  if (!f.exists(names::kTransverse)) throw DataError(file + ": missing group /transverse");
  for (const std::string& zone : f.child_groups(names::kTransverse)) {
    TransverseProfile t;
    t.zone = zone;
    for (const auto& [name, v] : transverse_columns(t))
      *const_cast<std::vector<double>*>(v) = f.dataset(std::string(names::kTransverse) + "/" + zone + "/" + name);
    for (const auto& [name, v] : transverse_columns(t))
      if (v->size() != t.y.size())
        throw DataError(file + ": /transverse/" + zone + "/" + name + " and y differ in length");
    r.transverse.push_back(std::move(t));
  }

  // Options and setup.
  AnalysisOptions& op = r.options;
  const std::string a = names::kAnalysis;
  op.slice = f.attribute(a, "slice");
  op.bulk = f.attribute(a, "bulk");
  if (const double v = f.attribute(a, "shear_start_option"); !std::isnan(v)) op.shear_start = v;
  if (const double v = f.attribute(a, "window_start_option"); !std::isnan(v)) op.window_start = v;
  op.auto_window_strain = f.attribute(a, "auto_window_strain");
  if (const double v = f.attribute(a, "strain_kinematic"); !std::isnan(v)) op.strain_kinematic = v;
  if (const double v = f.attribute(a, "strain_orientation"); !std::isnan(v)) op.strain_orientation = v;
  if (const std::string w = f.string_attribute(a, names::kOrderParameter); !from_string(w, &op.order))
    throw DataError(file + ": " + a + ": unknown order parameter '" + w + "' (expected planar, director3d or qtensor)");
  if (const std::string w = f.string_attribute(a, "derivative"); !from_string(w, &op.derivative))
    throw DataError(file + ": " + a + ": unknown derivative '" + w + "' (expected inslice, central or spline)");
  op.theta_bins = as_size(f.attribute(a, "theta_bins"));
  op.transverse_bin = f.attribute(a, "transverse_bin");
  op.min_bodies = f.attribute(a, "min_bodies");
  op.min_blocks = as_size(f.attribute(a, "min_blocks"));
  op.drift_threshold = optional_attribute(f, a.c_str(), "drift_threshold", AnalysisOptions{}.drift_threshold);
  op.zones.tol_log = f.attribute(a, "zone_tol_log");
  op.zones.linear_ratio = f.attribute(a, "zone_linear_ratio");
  op.zones.min_points = as_size(f.attribute(a, "zone_min_points"));
  if (f.attribute_exists(names::kParameters, names::kGroup)) op.group = f.string_attribute(names::kParameters, names::kGroup);
  if (f.attribute_exists(names::kParameters, names::kReplica))
    op.replica = static_cast<int>(std::lround(f.attribute(names::kParameters, names::kReplica)));

  CaseSetup& s = r.setup;
  const std::string st = names::kSetup;
  s.shear_start = f.attribute(st, "shear_start");
  if (const std::string w = f.string_attribute(st, "shear_start_source"); !from_string(w, &s.shear_start_source))
    throw DataError(file + ": " + st + ": unknown shear_start_source '" + w + "'");
  s.window_start = f.attribute(st, "window_start");
  if (const std::string w = f.string_attribute(st, "window_source"); !from_string(w, &s.window_source))
    throw DataError(file + ": " + st + ": unknown window_source '" + w + "'");
  s.t_end = f.attribute(st, "t_end");
  s.sidewalls = f.attribute(st, "sidewalls") != 0.0;
  s.lx = f.attribute(st, "lx");
  s.ly = f.attribute(st, "ly");
  s.bottom_drive = f.string_attribute(st, "drive") != "top";
  s.drive_velocity = f.attribute(st, "drive_velocity");
  if (const std::string w = f.string_attribute(st, "drive_velocity_source"); !from_string(w, &s.drive_velocity_source))
    throw DataError(file + ": " + st + ": unknown drive_velocity_source '" + w + "'");
  s.aspect_ratio = f.attribute(st, "aspect_ratio");
  s.kind = f.string_attribute(st, "kind");
  s.blocks_capped = as_size(f.attribute(st, "blocks_capped"));
  // The thresholds used; a file written before automatic thresholds has the options' values only.
  const auto threshold = [&](const char* name, std::optional<double> option, double* value,
                             StrainThresholdSource* source) {
    *value = optional_attribute(f, st.c_str(), name, option.value_or(std::numeric_limits<double>::quiet_NaN()));
    *source = StrainThresholdSource::kOption;
    const std::string key = std::string(name) + "_source";
    if (f.attribute_exists(st, key))
      if (const std::string w = f.string_attribute(st, key); !from_string(w, source))
        throw DataError(file + ": " + st + ": unknown " + key + " '" + w + "'");
  };
  threshold("strain_kinematic", op.strain_kinematic, &s.strain_kinematic, &s.strain_kinematic_source);
  threshold("strain_orientation", op.strain_orientation, &s.strain_orientation, &s.strain_orientation_source);
  s.max_strain = optional_attribute(f, st.c_str(), "max_strain", std::numeric_limits<double>::quiet_NaN());
  std::istringstream notices(f.string_attribute(st, "notices"));
  for (std::string line; std::getline(notices, line);)
    if (!line.empty()) s.notices.push_back(line);

  // The scene, as stored.
  const hdf5::AttributeNames scene = f.attribute_names(names::kScene);
  for (const auto& k : scene.numbers) out.scene.numbers[k] = f.attribute(names::kScene, k);
  for (const auto& k : scene.strings) {
    if (k == "toml") out.scene.toml = f.string_attribute(names::kScene, k);
    else out.scene.strings[k] = f.string_attribute(names::kScene, k);
  }

  const std::string pv = names::kProvenance;
  out.provenance.trajectory = f.string_attribute(pv, "trajectory");
  out.trajectory_source = f.string_attribute(pv, "trajectory_source");
  out.provenance.command_line = f.string_attribute(pv, "command_line");
  out.provenance.code_version = f.string_attribute(pv, "code_version");
  out.provenance.created = f.string_attribute(pv, "created");
  return out;
}

AnalysisProfiles read_analysis_profiles(const std::filesystem::path& path) {
  const std::string file = path.string();
  if (!std::filesystem::exists(path)) throw DataError(file + ": no such file");
  hdf5::silence_errors();
  if (H5Fis_hdf5(file.c_str()) <= 0) throw DataError(file + ": not an HDF5 file");
  const hdf5::Reader f(path);
  if (!f.exists(names::kProfiles))
    throw DataError(file + ": no /profiles group (is this a rodflow analysis file? trajectories need `rodflow analyze` first)");
  AnalysisProfiles p;
  const auto column = [&](const std::string& name, bool required) {
    auto v = f.optional_dataset(std::string(names::kProfiles) + "/" + name);
    if (!v && required) throw DataError(file + ": missing dataset " + names::kProfiles + "/" + name);
    return v ? std::move(*v) : std::vector<double>{};
  };
  p.z = column("z", true);
  p.gdot = column("gdot", true);
  p.gdot_err = column("gdot_err", false);
  p.omega_paper = column("omega_paper", true);
  p.omega_err = column("omega_err", false);
  p.S = column("S", false);
  p.S_err = column("S_err", false);
  p.S_planar = column("S_planar", false);
  p.S_planar_err = column("S_planar_err", false);
  p.S_director3d = column("S_director3d", false);
  p.S_director3d_err = column("S_director3d_err", false);
  p.S_qtensor = column("S_qtensor", false);
  p.S_qtensor_err = column("S_qtensor_err", false);
  p.theta_bar = column("theta_bar", false);
  p.kinematic_ok = column("kinematic_ok", false);
  p.orientation_ok = column("orientation_ok", false);
  p.S_drift_z = column("S_drift_z", false);
  p.k_drift_z = column("k_drift_z", false);
  p.drift_tested = column("drift_tested", false);
  p.steady_ok = column("steady_ok", false);
  const auto global = [&](const char* name) -> std::optional<double> {
    const auto t = f.attribute_text(names::kGlobal, name);
    if (!t || !t->single_number) return std::nullopt;
    return t->number;
  };
  p.global_S = global("S");
  p.global_S_err = global("S_err");
  p.global_theta_bar = global("theta_bar");
  p.global_aspect_ratio = global("aspect_ratio");
  if (f.exists(names::kParameters)) p.parameters = f.attributes_as_text(names::kParameters, 8);
  for (const char* object : {names::kProfiles, names::kGlobal}) {
    if (p.order_parameter) break;
    if (const auto t = f.attribute_text(object, names::kOrderParameter); t && !t->text.empty()) p.order_parameter = t->text;
  }
  return p;
}

void write_analysis_csv(const std::filesystem::path& dir, const CaseResult& r) {
  std::filesystem::create_directories(dir);
  const ProfileColumns pc = profile_columns(r.profiles);
  std::vector<Column> cols = pc.doubles;
  std::vector<std::vector<double>> ints;
  for (const auto& [name, v] : drift_columns(r.profiles)) cols.emplace_back(name, v);
  ints.reserve(pc.ints.size() + pc.flags.size());
  for (const auto& [name, v] : pc.ints) {
    ints.push_back(as_double(*v));
    cols.emplace_back(name, &ints.back());
  }
  for (const auto& [name, v] : pc.flags) {
    ints.push_back({v->begin(), v->end()});
    cols.emplace_back(name, &ints.back());
  }
  write_text_atomically(dir / "profiles.csv", table_csv(cols));
  write_text_atomically(dir / "orientation.csv", table_csv(orientation_columns(r.orientation)));
  write_text_atomically(dir / "transient.csv", table_csv(transient_columns(r.transient)));
  write_text_atomically(dir / "zones.csv", key_value_csv(zone_values(r.zones)));
  write_text_atomically(dir / "global.csv", key_value_csv(global_values(r.global)));
  for (const auto& t : r.transverse) write_text_atomically(dir / ("transverse_" + t.zone + ".csv"), table_csv(transverse_columns(t)));
}

}  // namespace rodflow::analysis
