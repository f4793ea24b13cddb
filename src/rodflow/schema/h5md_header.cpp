// Header of a trajectory file (h5md_header.h): the time-independent groups, datasets and
// attributes, through the typed HDF5 layer (common/hdf5_io.h).
#include "rodflow/schema/h5md_header.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_io.h"
#include "rodflow/schema/h5md_layout.h"
#include "rodflow/schema/reduced_units.h"
#include "rodflow/version.h"

namespace rodflow::schema::h5md {
namespace {

using hdf5::Handle;

template <class T>
void write_values(const std::string& file, hid_t obj, const char* name, const std::vector<T>& values) {
  hdf5::write_attribute<T>(file, obj, name, values);
}
// Single numbers are stored as 1-D attributes of length 1 (the layout's convention).
template <class T>
void write_value(const std::string& file, hid_t obj, const std::string& name, T value) {
  const T one[1] = {value};
  hdf5::write_attribute<T>(file, obj, name, one);
}
void write_text(const std::string& file, hid_t obj, const std::string& name, const std::string& value) {
  hdf5::write_string_attribute(file, obj, name, value);
}

// "0.002 m": a units-module string of the SI system with a numeric factor.
std::string si_unit(double factor, const char* symbol) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g %s", factor, symbol);
  return buf;
}
// The factor of such a string (0 when it does not start with a number).
double si_factor(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && v > 0 ? v : 0.0;
}

// /h5md/modules/units: the unit system, what its symbols are and, when known, their SI size.
void write_units_module(const std::string& file, hid_t h5md_group, const PhysicalScale& scale) {
  Handle g = hdf5::create_group(file, h5md_group, kUnitsModuleBelowH5md);
  write_values(file, g.get(), kVersion, std::vector<std::int32_t>{units::kModuleVersion[0], units::kModuleVersion[1]});
  write_text(file, g.get(), kSystem, units::kSystem);
  write_text(file, g.get(), units::kLength, "sphere diameter");
  write_text(file, g.get(), units::kMass, "sphere mass");
  write_text(file, g.get(), units::kTime, "sqrt(d/g), g the gravitational acceleration");
  const struct {
    const char* symbol;
    double factor;
    const char* si;
  } sizes[] = {
      {units::kLength, scale.length_m, "m"}, {units::kMass, scale.mass_kg, "kg"}, {units::kTime, scale.time_s, "s"}};
  for (const auto& z : sizes)
    if (z.factor > 0) write_text(file, g.get(), std::string(z.symbol) + kSiSuffix, si_unit(z.factor, z.si));
}

PhysicalScale read_units_module(const std::string& file, hid_t f) {
  PhysicalScale scale;
  if (!hdf5::link_exists(f, kUnitsModule)) return scale;
  Handle g = hdf5::open_group(file, f, kUnitsModule);
  auto size = [&](const char* symbol) {
    const std::string name = std::string(symbol) + kSiSuffix;
    return hdf5::attribute_exists(g.get(), name) ? si_factor(hdf5::read_string_attribute(file, g.get(), name)) : 0.0;
  };
  scale.length_m = size(units::kLength);
  scale.mass_kg = size(units::kMass);
  scale.time_s = size(units::kTime);
  return scale;
}

}  // namespace

void write_unit(const std::string& file, hid_t obj, const std::string& unit) {
  if (!unit.empty()) hdf5::write_string_attribute(file, obj, kUnit, unit);
}

void write_dataset_unit(const std::string& file, hid_t loc, const std::string& dataset, const std::string& unit) {
  if (unit.empty()) return;
  Handle set = hdf5::check(H5Dopen2(loc, dataset.c_str(), H5P_DEFAULT), H5Dclose, file, "missing dataset " + dataset);
  write_unit(file, set.get(), unit);
}

std::string read_unit(const std::string& file, hid_t loc, const std::string& dataset) {
  if (!hdf5::link_exists(loc, dataset)) return "";
  Handle set = hdf5::check(H5Dopen2(loc, dataset.c_str(), H5P_DEFAULT), H5Dclose, file, "missing dataset " + dataset);
  return hdf5::attribute_exists(set.get(), kUnit) ? hdf5::read_string_attribute(file, set.get(), kUnit) : "";
}

int read_dimension(const std::string& file, hid_t box) {
  if (!hdf5::attribute_exists(box, kDimension)) return 0;
  return hdf5::read_scalar_attribute<std::int32_t>(file, box, kDimension);
}

std::vector<geometry::ClumpTemplate> read_templates(const std::string& file, hid_t f) {
  using hdf5::read_scalar_attribute;
  std::vector<geometry::ClumpTemplate> out;
  Handle templates = hdf5::open_group(file, f, kTemplates);
  for (int k = 0;; ++k) {
    const std::string name = std::to_string(k);
    if (!hdf5::link_exists(templates.get(), name)) break;
    Handle g = hdf5::open_group(file, templates.get(), name);
    geometry::ClumpTemplate t;
    t.aspect_ratio = read_scalar_attribute<double>(file, g.get(), kAspectRatio);
    t.diameter = read_scalar_attribute<double>(file, g.get(), kDiameter);
    t.spheres = read_scalar_attribute<std::int32_t>(file, g.get(), kSpheres);
    t.volume = read_scalar_attribute<double>(file, g.get(), kVolume);
    t.mass = read_scalar_attribute<double>(file, g.get(), kMass);
    t.mass_ratio = read_scalar_attribute<double>(file, g.get(), kMassRatio);
    const auto inertia = hdf5::read_attribute<double>(file, g.get(), kInertia);
    if (inertia.size() != 3) hdf5::fail(file, "template " + name + ": inertia must have 3 entries");
    std::copy(inertia.begin(), inertia.end(), t.inertia.begin());
    t.rule = hdf5::read_string_attribute(file, g.get(), kRule);
    t.offsets = hdf5::read_dataset<double>(file, g.get(), kOffsets);
    t.radii = hdf5::read_dataset<double>(file, g.get(), kRadii);
    out.push_back(std::move(t));
  }
  return out;
}

void write_provenance(const std::string& file, hid_t prov, const Provenance& p) {
  write_text(file, prov, kSource, p.source);
  write_text(file, prov, kCommandLine, p.command_line);
  write_text(file, prov, kCodeVersion, p.code_version);
  write_text(file, prov, kCreated, p.created);
  hdf5::write_string_list_attribute(file, prov, kNotes, p.notes);
  std::vector<std::string> paths, hashes;
  std::vector<std::uint64_t> bytes;
  for (const auto& in : p.inputs) {
    paths.push_back(in.path);
    hashes.push_back(in.sha256);
    bytes.push_back(in.bytes);
  }
  hdf5::write_string_list_attribute(file, prov, kInputPaths, paths);
  hdf5::write_string_list_attribute(file, prov, kInputSha256, hashes);
  write_values(file, prov, kInputBytes, bytes);
}

void write_frames_committed(const std::string& file, hid_t module, std::size_t frames) {
  write_value(file, module, kFramesCommitted, static_cast<std::int64_t>(frames));
}

void write_header(const std::string& file, hid_t f, const TrajectoryHeader& h) {
  {
    Handle g = hdf5::create_group(file, f, kH5md);
    write_values(file, g.get(), kVersion, std::vector<std::int32_t>{1, 1});
    Handle author = hdf5::create_group(file, g.get(), kAuthor);
    write_text(file, author.get(), kName, h.author.empty() ? author_from_environment() : h.author);
    Handle creator = hdf5::create_group(file, g.get(), kCreator);
    write_text(file, creator.get(), kName, "rodflow");
    write_text(file, creator.get(), kVersion, rodflow::kVersion);
    Handle module = hdf5::create_group(file, g.get(), kModuleBelowH5md);
    write_values(file, module.get(), kVersion, std::vector<std::int32_t>{kSchemaMajor, kSchemaMinor});
    write_frames_committed(file, module.get(), 0);
    write_units_module(file, g.get(), h.scale);
  }
  Handle clumps = hdf5::create_group(file, f, kClumps);
  {
    Handle box = hdf5::create_group(file, clumps.get(), kBox);
    hdf5::write_scalar_attribute(file, box.get(), kDimension, std::int32_t{3});
    hdf5::write_string_list_attribute(file, box.get(), kBoundary,
                                      {to_string(h.boundary[0]), to_string(h.boundary[1]), to_string(h.boundary[2])});
    hdf5::write_dataset<double>(file, box.get(), kOrigin, h.origin);
    write_dataset_unit(file, box.get(), kOrigin, units::kLength);
  }
  const hsize_t n = h.bodies();
  hdf5::write_dataset<std::int64_t>(file, clumps.get(), kId, h.id, {n});
  hdf5::write_dataset<std::int32_t>(file, clumps.get(), kSpecies, h.species, {n});
  hdf5::write_dataset<double>(file, clumps.get(), kMass, h.mass, {n});
  write_dataset_unit(file, clumps.get(), kMass, units::kMass);
  hdf5::write_dataset<double>(file, clumps.get(), kInertia, h.inertia, {n, 3});
  write_dataset_unit(file, clumps.get(), kInertia, units::kMomentOfInertia);

  Handle templates = hdf5::create_group(file, f, kTemplates);
  for (std::size_t k = 0; k < h.templates.size(); ++k) {
    const auto& t = h.templates[k];
    Handle g = hdf5::create_group(file, templates.get(), std::to_string(k));
    write_value(file, g.get(), kAspectRatio, t.aspect_ratio);
    write_value(file, g.get(), kDiameter, t.diameter);
    write_value(file, g.get(), kSpheres, std::int32_t{t.spheres});
    write_value(file, g.get(), kVolume, t.volume);
    write_value(file, g.get(), kMass, t.mass);
    write_value(file, g.get(), kMassRatio, t.mass_ratio);
    write_values(file, g.get(), kInertia, std::vector<double>(t.inertia.begin(), t.inertia.end()));
    write_text(file, g.get(), kRule, t.rule);
    hdf5::write_dataset<double>(file, g.get(), kOffsets, t.offsets);
    hdf5::write_dataset<double>(file, g.get(), kRadii, t.radii);
    write_dataset_unit(file, g.get(), kOffsets, units::kLength);
    write_dataset_unit(file, g.get(), kRadii, units::kLength);
  }

  Handle walls = hdf5::create_group(file, f, kWalls);
  std::vector<std::string> wall_order;
  for (const auto& w : h.walls) {
    Handle g = hdf5::create_group(file, walls.get(), w.name);
    write_text(file, g.get(), kKind, w.kind);
    write_text(file, g.get(), kDescription, w.description);
    write_values(file, g.get(), kGeometry, w.geometry);
    wall_order.push_back(w.name);
  }
  hdf5::write_string_list_attribute(file, walls.get(), kOrder, wall_order);
  Handle obs = hdf5::create_group(file, f, kObservables);
  hdf5::write_string_list_attribute(file, obs.get(), kOrder, h.observables);

  Handle scene = hdf5::create_group(file, f, kScene);
  for (const auto& [k, v] : h.scene.numbers) write_value(file, scene.get(), k, v);
  for (const auto& [k, v] : h.scene.strings) write_text(file, scene.get(), k, v);
  write_text(file, scene.get(), kToml, h.scene.toml);
  std::vector<std::string> number_keys, string_keys;
  for (const auto& kv : h.scene.numbers) number_keys.push_back(kv.first);
  for (const auto& kv : h.scene.strings) string_keys.push_back(kv.first);
  hdf5::write_string_list_attribute(file, scene.get(), kNumberKeys, number_keys);
  hdf5::write_string_list_attribute(file, scene.get(), kStringKeys, string_keys);

  Handle prov = hdf5::create_group(file, f, kProvenance);
  write_provenance(file, prov.get(), h.provenance);
}

SchemaVersion check_version(const std::string& file, hid_t f) {
  if (!hdf5::link_exists(f, kH5md)) hdf5::fail(file, "not an H5MD file (no /h5md group)");
  if (!hdf5::link_exists(f, kModule)) hdf5::fail(file, "not a rodflow trajectory (no /h5md/modules/rodflow)");
  Handle module = hdf5::open_group(file, f, kModule);
  const auto v = hdf5::read_attribute<std::int32_t>(file, module.get(), kVersion);
  if (v.size() != 2) hdf5::fail(file, "malformed rodflow schema version");
  if (v[0] != kSchemaMajor)
    hdf5::fail(file, "rodflow schema version " + std::to_string(v[0]) + "." + std::to_string(v[1]) +
                         " is not supported by this reader (knows major version " + std::to_string(kSchemaMajor) + ")");
  return {v[0], v[1]};
}

TrajectoryHeader read_header(const std::string& file, hid_t f) {
  using hdf5::read_attribute;
  using hdf5::read_dataset;
  using hdf5::read_scalar_attribute;
  using hdf5::read_string_attribute;
  using hdf5::read_string_list_attribute;
  TrajectoryHeader h;
  {
    Handle g = hdf5::open_group(file, f, kH5md);
    if (hdf5::link_exists(g.get(), kAuthor)) {
      Handle author = hdf5::open_group(file, g.get(), kAuthor);
      if (hdf5::attribute_exists(author.get(), kName)) h.author = read_string_attribute(file, author.get(), kName);
    }
  }
  h.scale = read_units_module(file, f);
  Handle clumps = hdf5::open_group(file, f, kClumps);
  {
    Handle box = hdf5::open_group(file, clumps.get(), kBox);
    // A scalar since schema 1.1, a one-element array before: both read.
    if (const int dim = read_dimension(file, box.get()); dim != 3)
      hdf5::fail(file, "box dimension " + std::to_string(dim) + ": rodflow trajectories are three-dimensional");
    const auto b = read_string_list_attribute(file, box.get(), kBoundary);
    if (b.size() != 3) hdf5::fail(file, "box boundary must have 3 entries");
    for (int i = 0; i < 3; ++i) h.boundary[i] = boundary_from_string(b[i]);
    const auto o = read_dataset<double>(file, box.get(), kOrigin);
    if (o.size() != 3) hdf5::fail(file, "box origin must have 3 entries");
    std::copy(o.begin(), o.end(), h.origin.begin());
  }
  h.id = read_dataset<std::int64_t>(file, clumps.get(), kId);
  h.species = read_dataset<std::int32_t>(file, clumps.get(), kSpecies);
  h.mass = read_dataset<double>(file, clumps.get(), kMass);
  h.inertia = read_dataset<double>(file, clumps.get(), kInertia);

  h.templates = read_templates(file, f);

  Handle walls = hdf5::open_group(file, f, kWalls);
  for (const auto& name : read_string_list_attribute(file, walls.get(), kOrder)) {
    Handle g = hdf5::open_group(file, walls.get(), name);
    WallInfo w;
    w.name = name;
    w.kind = read_string_attribute(file, g.get(), kKind);
    w.description = read_string_attribute(file, g.get(), kDescription);
    w.geometry = read_attribute<double>(file, g.get(), kGeometry);
    h.walls.push_back(std::move(w));
  }
  Handle obs = hdf5::open_group(file, f, kObservables);
  h.observables = read_string_list_attribute(file, obs.get(), kOrder);

  Handle scene = hdf5::open_group(file, f, kScene);
  for (const auto& k : read_string_list_attribute(file, scene.get(), kNumberKeys))
    h.scene.numbers[k] = read_scalar_attribute<double>(file, scene.get(), k);
  for (const auto& k : read_string_list_attribute(file, scene.get(), kStringKeys))
    h.scene.strings[k] = read_string_attribute(file, scene.get(), k);
  h.scene.toml = read_string_attribute(file, scene.get(), kToml);

  Handle prov = hdf5::open_group(file, f, kProvenance);
  h.provenance.source = read_string_attribute(file, prov.get(), kSource);
  h.provenance.command_line = read_string_attribute(file, prov.get(), kCommandLine);
  h.provenance.code_version = read_string_attribute(file, prov.get(), kCodeVersion);
  h.provenance.created = read_string_attribute(file, prov.get(), kCreated);
  h.provenance.notes = read_string_list_attribute(file, prov.get(), kNotes);
  // Schema 1.1 files without a time unit have time = step (older files have no units at all).
  h.time_is_step =
      hdf5::link_exists(f, kUnitsModule) && read_unit(file, clumps.get(), std::string(kPosition) + "/" + kTime).empty();
  const auto paths = read_string_list_attribute(file, prov.get(), kInputPaths);
  const auto hashes = read_string_list_attribute(file, prov.get(), kInputSha256);
  const auto bytes = read_attribute<std::uint64_t>(file, prov.get(), kInputBytes);
  for (std::size_t i = 0; i < paths.size(); ++i)
    h.provenance.inputs.push_back({paths[i], i < hashes.size() ? hashes[i] : "", i < bytes.size() ? bytes[i] : 0});
  try {
    h.validate();
  } catch (const DataError& e) {
    throw DataError(file + ": " + e.what());
  }
  return h;
}

std::size_t read_frames_committed(const std::string& file, hid_t f) {
  Handle module = hdf5::open_group(file, f, kModule);
  const auto n = hdf5::read_scalar_attribute<std::int64_t>(file, module.get(), kFramesCommitted);
  if (n < 0) hdf5::fail(file, "negative frames_committed");
  return static_cast<std::size_t>(n);
}

}  // namespace rodflow::schema::h5md
