// The analysis file read back (analysis_file.h).
#include <cmath>
#include <cstdint>
#include <limits>

#include "rodflow/analysis/analysis_file.h"
#include "rodflow/analysis/analysis_file_columns.h"
#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_file.h"
#include "rodflow/common/hdf5_io.h"

namespace rodflow::analysis {

namespace names = analysis_names;
using namespace file_columns;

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

}  // namespace rodflow::analysis
