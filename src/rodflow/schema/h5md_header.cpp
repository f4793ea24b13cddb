// Header of a trajectory file (h5md_header.h): the time-independent groups, datasets and
// attributes, through the typed HDF5 layer (common/hdf5_io.h).
#include "rodflow/schema/h5md_header.h"

#include <algorithm>

#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_io.h"
#include "rodflow/schema/h5md_layout.h"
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

}  // namespace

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
    write_text(file, author.get(), kName, "rodflow user");
    Handle creator = hdf5::create_group(file, g.get(), kCreator);
    write_text(file, creator.get(), kName, "rodflow");
    write_text(file, creator.get(), kVersion, rodflow::kVersion);
    Handle module = hdf5::create_group(file, g.get(), kModuleBelowH5md);
    write_values(file, module.get(), kVersion, std::vector<std::int32_t>{kSchemaMajor, kSchemaMinor});
    write_frames_committed(file, module.get(), 0);
  }
  Handle clumps = hdf5::create_group(file, f, kClumps);
  {
    Handle box = hdf5::create_group(file, clumps.get(), kBox);
    write_value(file, box.get(), kDimension, std::int32_t{3});
    hdf5::write_string_list_attribute(file, box.get(), kBoundary,
                                      {to_string(h.boundary[0]), to_string(h.boundary[1]), to_string(h.boundary[2])});
    hdf5::write_dataset<double>(file, box.get(), kOrigin, h.origin);
  }
  const hsize_t n = h.bodies();
  hdf5::write_dataset<std::int64_t>(file, clumps.get(), kId, h.id, {n});
  hdf5::write_dataset<std::int32_t>(file, clumps.get(), kSpecies, h.species, {n});
  hdf5::write_dataset<double>(file, clumps.get(), kMass, h.mass, {n});
  hdf5::write_dataset<double>(file, clumps.get(), kInertia, h.inertia, {n, 3});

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
  Handle clumps = hdf5::open_group(file, f, kClumps);
  {
    Handle box = hdf5::open_group(file, clumps.get(), kBox);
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
    const auto inertia = read_attribute<double>(file, g.get(), kInertia);
    if (inertia.size() != 3) hdf5::fail(file, "template " + name + ": inertia must have 3 entries");
    std::copy(inertia.begin(), inertia.end(), t.inertia.begin());
    t.rule = read_string_attribute(file, g.get(), kRule);
    t.offsets = read_dataset<double>(file, g.get(), kOffsets);
    t.radii = read_dataset<double>(file, g.get(), kRadii);
    h.templates.push_back(std::move(t));
  }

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
