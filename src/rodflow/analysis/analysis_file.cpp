// The analysis file written (HDF5, atomically) and its CSV export (analysis_file.h).
#include "rodflow/analysis/analysis_file.h"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <future>
#include <limits>
#include <memory>
#include <sstream>

#include "rodflow/analysis/analysis_file_columns.h"
#include "rodflow/common/hdf5_file.h"
#include "rodflow/common/hdf5_io.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"

namespace rodflow::analysis {

using namespace file_columns;

namespace {

namespace names = analysis_names;

std::vector<double> as_double(const std::vector<int>& v) { return {v.begin(), v.end()}; }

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
