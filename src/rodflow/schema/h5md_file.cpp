#include "rodflow/schema/h5md_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <optional>

#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_handle.h"
#include "rodflow/version.h"

namespace rodflow::schema {
namespace {

// ---------------------------------------------------------------- RAII handles and errors
using hdf5::Handle;

struct Silence {
  Silence() { hdf5::silence_errors(); }
};
const Silence kSilence;

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw DataError(file + ": " + what);
}

Handle check(hid_t id, herr_t (*closer)(hid_t), const std::string& file, const std::string& what) {
  if (id < 0) fail(file, what);
  return Handle(id, closer);
}

void check(herr_t status, const std::string& file, const std::string& what) {
  if (status < 0) fail(file, what);
}

bool exists(hid_t loc, const std::string& name) {
  // H5Lexists on each path component: a missing parent must not be an error.
  std::size_t pos = 0;
  while (true) {
    std::size_t next = name.find('/', pos + 1);
    std::string part = name.substr(0, next);
    if (!part.empty() && part != "/" && H5Lexists(loc, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next;
  }
}

// ---------------------------------------------------------------- attributes
struct Ctx {
  std::string file;
};

Handle open_group(const Ctx& c, hid_t loc, const std::string& name) {
  return check(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, c.file, "missing group " + name);
}

Handle create_group(const Ctx& c, hid_t loc, const std::string& name) {
  Handle lcpl = check(H5Pcreate(H5P_LINK_CREATE), H5Pclose, c.file, "H5Pcreate");
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return check(H5Gcreate2(loc, name.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose, c.file,
               "cannot create group " + name);
}

void delete_attr_if_exists(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
}

template <class T>
hid_t native_type();
template <>
hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <>
hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <>
hid_t native_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }

template <class T>
void write_attr(const Ctx& c, hid_t obj, const std::string& name, const std::vector<T>& values) {
  delete_attr_if_exists(obj, name);
  hsize_t dims[1] = {values.size()};
  Handle space = check(values.empty() ? H5Screate(H5S_NULL) : H5Screate_simple(1, dims, nullptr), H5Sclose, c.file,
                       "H5Screate");
  Handle attr = check(H5Acreate2(obj, name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                      c.file, "cannot create attribute " + name);
  if (!values.empty()) check(H5Awrite(attr.get(), native_type<T>(), values.data()), c.file, "cannot write attribute " + name);
}

template <class T>
void write_attr(const Ctx& c, hid_t obj, const std::string& name, T value) {
  write_attr(c, obj, name, std::vector<T>{value});
}

void write_attr_strings(const Ctx& c, hid_t obj, const std::string& name, const std::vector<std::string>& values,
                        bool scalar = false) {
  delete_attr_if_exists(obj, name);
  std::size_t width = 1;
  for (const auto& s : values) width = std::max(width, s.size() + 1);
  Handle type = check(H5Tcopy(H5T_C_S1), H5Tclose, c.file, "H5Tcopy");
  H5Tset_size(type.get(), width);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  hsize_t dims[1] = {values.size()};
  Handle space = check(scalar ? H5Screate(H5S_SCALAR)
                              : (values.empty() ? H5Screate(H5S_NULL) : H5Screate_simple(1, dims, nullptr)),
                       H5Sclose, c.file, "H5Screate");
  Handle attr = check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                      c.file, "cannot create attribute " + name);
  if (values.empty()) return;
  std::vector<char> buffer(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::memcpy(&buffer[i * width], values[i].data(), values[i].size());
  check(H5Awrite(attr.get(), type.get(), buffer.data()), c.file, "cannot write attribute " + name);
}

void write_attr_string(const Ctx& c, hid_t obj, const std::string& name, const std::string& value) {
  write_attr_strings(c, obj, name, {value}, true);
}

std::string object_name(hid_t obj) {
  char buf[512];
  ssize_t n = H5Iget_name(obj, buf, sizeof buf);
  return n > 0 ? std::string(buf) : std::string("?");
}

template <class T>
std::vector<T> read_attr(const Ctx& c, hid_t obj, const std::string& name) {
  Handle attr = check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, c.file,
                      "missing attribute " + object_name(obj) + "/" + name);
  Handle space = check(H5Aget_space(attr.get()), H5Sclose, c.file, "H5Aget_space");
  hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) n = 0;
  std::vector<T> out(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (!out.empty())
    check(H5Aread(attr.get(), native_type<T>(), out.data()), c.file, "cannot read attribute " + name);
  return out;
}

template <class T>
T read_attr_scalar(const Ctx& c, hid_t obj, const std::string& name) {
  auto v = read_attr<T>(c, obj, name);
  if (v.size() != 1) fail(c.file, "attribute " + object_name(obj) + "/" + name + " is not a single value");
  return v[0];
}

std::vector<std::string> read_attr_strings(const Ctx& c, hid_t obj, const std::string& name) {
  Handle attr = check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, c.file,
                      "missing attribute " + object_name(obj) + "/" + name);
  Handle type = check(H5Aget_type(attr.get()), H5Tclose, c.file, "H5Aget_type");
  if (H5Tget_class(type.get()) != H5T_STRING) fail(c.file, "attribute " + name + " is not a string");
  Handle space = check(H5Aget_space(attr.get()), H5Sclose, c.file, "H5Aget_space");
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) return {};
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<std::string> out;
  if (H5Tis_variable_str(type.get()) > 0) {
    std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
    Handle mem = check(H5Tcopy(H5T_C_S1), H5Tclose, c.file, "H5Tcopy");
    H5Tset_size(mem.get(), H5T_VARIABLE);
    check(H5Aread(attr.get(), mem.get(), ptrs.data()), c.file, "cannot read attribute " + name);
    for (char* p : ptrs) {
      out.emplace_back(p ? p : "");
      H5free_memory(p);
    }
    return out;
  }
  const std::size_t width = H5Tget_size(type.get());
  std::vector<char> buffer(width * static_cast<std::size_t>(n) + 1, '\0');
  check(H5Aread(attr.get(), type.get(), buffer.data()), c.file, "cannot read attribute " + name);
  for (hssize_t i = 0; i < n; ++i) {
    const char* s = &buffer[static_cast<std::size_t>(i) * width];
    out.emplace_back(s, strnlen(s, width));
  }
  return out;
}

std::string read_attr_string(const Ctx& c, hid_t obj, const std::string& name) {
  auto v = read_attr_strings(c, obj, name);
  return v.empty() ? std::string() : v[0];
}

// ---------------------------------------------------------------- plain datasets
template <class T>
void write_dataset(const Ctx& c, hid_t loc, const std::string& name, const std::vector<T>& data,
                   std::vector<hsize_t> dims) {
  if (dims.empty()) dims = {data.size()};
  Handle space = check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose, c.file,
                       "H5Screate");
  Handle set = check(H5Dcreate2(loc, name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Dclose, c.file, "cannot create dataset " + name);
  if (!data.empty())
    check(H5Dwrite(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), c.file,
          "cannot write dataset " + name);
}

template <class T>
std::vector<T> read_dataset(const Ctx& c, hid_t loc, const std::string& name) {
  Handle set = check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, c.file, "missing dataset " + name);
  Handle space = check(H5Dget_space(set.get()), H5Sclose, c.file, "H5Dget_space");
  std::vector<T> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
  if (!out.empty())
    check(H5Dread(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), c.file,
          "cannot read dataset " + name);
  return out;
}

// ---------------------------------------------------------------- time series {step, time, value}
class TimeSeries {
 public:
  TimeSeries() = default;
  // Creates group/name with value datasets of per-frame shape frame_dims.
  static TimeSeries create(const Ctx& c, hid_t group, hid_t type, std::vector<hsize_t> frame_dims, int gzip) {
    TimeSeries ts;
    ts.type_ = type;
    ts.frame_dims_ = frame_dims;
    ts.step_ = make(c, group, "step", H5T_NATIVE_INT64, {}, 0);
    ts.time_ = make(c, group, "time", H5T_NATIVE_DOUBLE, {}, 0);
    ts.value_ = make(c, group, "value", type, frame_dims, gzip);
    return ts;
  }
  static TimeSeries open(const Ctx& c, hid_t group, hid_t type) {
    TimeSeries ts;
    ts.type_ = type;
    ts.step_ = check(H5Dopen2(group, "step", H5P_DEFAULT), H5Dclose, c.file, "missing " + object_name(group) + "/step");
    ts.time_ = check(H5Dopen2(group, "time", H5P_DEFAULT), H5Dclose, c.file, "missing " + object_name(group) + "/time");
    ts.value_ =
        check(H5Dopen2(group, "value", H5P_DEFAULT), H5Dclose, c.file, "missing " + object_name(group) + "/value");
    Handle space = check(H5Dget_space(ts.value_.get()), H5Sclose, c.file, "H5Dget_space");
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    ts.frame_dims_.assign(dims.begin() + 1, dims.end());
    ts.extent_ = dims[0];
    return ts;
  }
  std::size_t frame_values() const {
    std::size_t n = 1;
    for (hsize_t d : frame_dims_) n *= d;
    return n;
  }
  hsize_t extent() const { return extent_; }

  void write(const Ctx& c, hsize_t index, std::int64_t step, double time, const void* data) {
    const hsize_t new_extent = index + 1;
    write_row(c, step_, {}, index, new_extent, H5T_NATIVE_INT64, &step);
    write_row(c, time_, {}, index, new_extent, H5T_NATIVE_DOUBLE, &time);
    write_row(c, value_, frame_dims_, index, new_extent, type_, data);
    extent_ = new_extent;
  }
  void read(const Ctx& c, hsize_t index, void* data) const { read_row(c, value_, frame_dims_, index, type_, data); }
  template <class T>
  std::vector<T> read_column(const Ctx& c, bool steps, std::size_t n) const {
    std::vector<T> out(n);
    if (n == 0) return out;
    const Handle& set = steps ? step_ : time_;
    hsize_t start[1] = {0}, count[1] = {n};
    Handle file_space = check(H5Dget_space(set.get()), H5Sclose, c.file, "H5Dget_space");
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
    Handle mem = check(H5Screate_simple(1, count, nullptr), H5Sclose, c.file, "H5Screate");
    check(H5Dread(set.get(), native_type<T>(), mem.get(), file_space.get(), H5P_DEFAULT, out.data()), c.file,
          "cannot read step/time");
    return out;
  }

 private:
  static Handle make(const Ctx& c, hid_t group, const char* name, hid_t type, const std::vector<hsize_t>& frame_dims,
                     int gzip) {
    std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{frame_dims.empty() ? 256u : 1u};
    for (hsize_t d : frame_dims) {
      dims.push_back(d);
      maxdims.push_back(d);
      chunk.push_back(std::max<hsize_t>(d, 1));
    }
    Handle space = check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()), H5Sclose, c.file,
                         "H5Screate");
    Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, c.file, "H5Pcreate");
    H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
    if (gzip > 0 && !frame_dims.empty()) {
      H5Pset_shuffle(dcpl.get());
      H5Pset_deflate(dcpl.get(), static_cast<unsigned>(gzip));
    }
    return check(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose, c.file,
                 std::string("cannot create dataset ") + name);
  }
  static void write_row(const Ctx& c, const Handle& set, const std::vector<hsize_t>& frame_dims, hsize_t index,
                        hsize_t new_extent, hid_t type, const void* data) {
    std::vector<hsize_t> dims{new_extent}, start{index}, count{1};
    for (hsize_t d : frame_dims) {
      dims.push_back(d);
      start.push_back(0);
      count.push_back(d);
    }
    check(H5Dset_extent(set.get(), dims.data()), c.file, "cannot extend dataset");
    if (std::any_of(frame_dims.begin(), frame_dims.end(), [](hsize_t d) { return d == 0; })) return;
    Handle file_space = check(H5Dget_space(set.get()), H5Sclose, c.file, "H5Dget_space");
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    Handle mem = check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose, c.file,
                       "H5Screate");
    check(H5Dwrite(set.get(), type, mem.get(), file_space.get(), H5P_DEFAULT, data), c.file, "cannot write frame");
  }
  static void read_row(const Ctx& c, const Handle& set, const std::vector<hsize_t>& frame_dims, hsize_t index,
                       hid_t type, void* data) {
    std::vector<hsize_t> start{index}, count{1};
    for (hsize_t d : frame_dims) {
      start.push_back(0);
      count.push_back(d);
    }
    if (std::any_of(frame_dims.begin(), frame_dims.end(), [](hsize_t d) { return d == 0; })) return;
    Handle file_space = check(H5Dget_space(set.get()), H5Sclose, c.file, "H5Dget_space");
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    Handle mem = check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose, c.file,
                       "H5Screate");
    check(H5Dread(set.get(), type, mem.get(), file_space.get(), H5P_DEFAULT, data), c.file,
          "cannot read frame " + std::to_string(index));
  }

  hid_t type_ = H5T_NATIVE_DOUBLE;
  std::vector<hsize_t> frame_dims_;
  Handle step_, time_, value_;
  hsize_t extent_ = 0;
};

// All open time series of one file.
struct Series {
  TimeSeries edges, position, velocity, orientation, angular_velocity;
  std::optional<TimeSeries> image;
  std::vector<TimeSeries> wall_position, wall_velocity, wall_force;
  std::vector<TimeSeries> observables;
};

const char* kClumps = "/particles/clumps";

// The attributes of /parameters/provenance (overwritten when they exist).
void write_provenance(const Ctx& c, hid_t prov, const Provenance& p) {
  write_attr_string(c, prov, "source", p.source);
  write_attr_string(c, prov, "command_line", p.command_line);
  write_attr_string(c, prov, "code_version", p.code_version);
  write_attr_string(c, prov, "created", p.created);
  write_attr_strings(c, prov, "notes", p.notes);
  std::vector<std::string> paths, hashes;
  std::vector<std::uint64_t> bytes;
  for (const auto& in : p.inputs) {
    paths.push_back(in.path);
    hashes.push_back(in.sha256);
    bytes.push_back(in.bytes);
  }
  write_attr_strings(c, prov, "input_paths", paths);
  write_attr_strings(c, prov, "input_sha256", hashes);
  write_attr(c, prov, "input_bytes", bytes);
}

void write_header(const Ctx& c, hid_t file, const TrajectoryHeader& h) {
  {
    Handle g = create_group(c, file, "/h5md");
    write_attr(c, g.get(), "version", std::vector<std::int32_t>{1, 1});
    Handle author = create_group(c, g.get(), "author");
    write_attr_string(c, author.get(), "name", "rodflow user");
    Handle creator = create_group(c, g.get(), "creator");
    write_attr_string(c, creator.get(), "name", "rodflow");
    write_attr_string(c, creator.get(), "version", kVersion);
    Handle module = create_group(c, g.get(), "modules/rodflow");
    write_attr(c, module.get(), "version", std::vector<std::int32_t>{kSchemaMajor, kSchemaMinor});
    write_attr(c, module.get(), "frames_committed", std::int64_t{0});
  }
  Handle clumps = create_group(c, file, kClumps);
  {
    Handle box = create_group(c, clumps.get(), "box");
    write_attr(c, box.get(), "dimension", std::int32_t{3});
    write_attr_strings(c, box.get(), "boundary", {to_string(h.boundary[0]), to_string(h.boundary[1]), to_string(h.boundary[2])});
    write_dataset(c, box.get(), "origin", std::vector<double>(h.origin.begin(), h.origin.end()), {});
  }
  const hsize_t n = h.bodies();
  write_dataset(c, clumps.get(), "id", h.id, {n});
  write_dataset(c, clumps.get(), "species", h.species, {n});
  write_dataset(c, clumps.get(), "mass", h.mass, {n});
  write_dataset(c, clumps.get(), "inertia", h.inertia, {n, 3});

  Handle templates = create_group(c, file, "/templates");
  for (std::size_t k = 0; k < h.templates.size(); ++k) {
    const auto& t = h.templates[k];
    Handle g = create_group(c, templates.get(), std::to_string(k));
    write_attr(c, g.get(), "aspect_ratio", t.aspect_ratio);
    write_attr(c, g.get(), "diameter", t.diameter);
    write_attr(c, g.get(), "spheres", std::int32_t{t.spheres});
    write_attr(c, g.get(), "volume", t.volume);
    write_attr(c, g.get(), "mass", t.mass);
    write_attr(c, g.get(), "mass_ratio", t.mass_ratio);
    write_attr(c, g.get(), "inertia", std::vector<double>(t.inertia.begin(), t.inertia.end()));
    write_attr_string(c, g.get(), "rule", t.rule);
    write_dataset(c, g.get(), "offsets", t.offsets, {});
    write_dataset(c, g.get(), "radii", t.radii, {});
  }

  Handle walls = create_group(c, file, "/walls");
  std::vector<std::string> wall_order;
  for (const auto& w : h.walls) {
    Handle g = create_group(c, walls.get(), w.name);
    write_attr_string(c, g.get(), "kind", w.kind);
    write_attr_string(c, g.get(), "description", w.description);
    write_attr(c, g.get(), "geometry", w.geometry);
    wall_order.push_back(w.name);
  }
  write_attr_strings(c, walls.get(), "order", wall_order);
  Handle obs = create_group(c, file, "/observables");
  write_attr_strings(c, obs.get(), "order", h.observables);

  Handle scene = create_group(c, file, "/parameters/scene");
  for (const auto& [k, v] : h.scene.numbers) write_attr(c, scene.get(), k, v);
  for (const auto& [k, v] : h.scene.strings) write_attr_string(c, scene.get(), k, v);
  write_attr_string(c, scene.get(), "toml", h.scene.toml);
  std::vector<std::string> number_keys, string_keys;
  for (const auto& kv : h.scene.numbers) number_keys.push_back(kv.first);
  for (const auto& kv : h.scene.strings) string_keys.push_back(kv.first);
  write_attr_strings(c, scene.get(), "number_keys", number_keys);
  write_attr_strings(c, scene.get(), "string_keys", string_keys);

  Handle prov = create_group(c, file, "/parameters/provenance");
  write_provenance(c, prov.get(), h.provenance);
}

Series create_series(const Ctx& c, hid_t file, const TrajectoryHeader& h, int gzip) {
  Series s;
  const hsize_t n = h.bodies();
  Handle clumps = open_group(c, file, kClumps);
  Handle edges = create_group(c, clumps.get(), "box/edges");
  s.edges = TimeSeries::create(c, edges.get(), H5T_NATIVE_DOUBLE, {3, 3}, 0);
  auto element = [&](const char* name, hid_t type, hsize_t k) {
    Handle g = create_group(c, clumps.get(), name);
    return TimeSeries::create(c, g.get(), type, {n, k}, gzip);
  };
  s.position = element("position", H5T_NATIVE_DOUBLE, 3);
  s.velocity = element("velocity", H5T_NATIVE_DOUBLE, 3);
  s.orientation = element("orientation", H5T_NATIVE_DOUBLE, 4);
  s.angular_velocity = element("angular_velocity", H5T_NATIVE_DOUBLE, 3);
  if (h.any_periodic()) s.image = element("image", H5T_NATIVE_INT32, 3);
  for (const auto& w : h.walls) {
    Handle g = open_group(c, file, "/walls/" + w.name);
    Handle p = create_group(c, g.get(), "position"), v = create_group(c, g.get(), "velocity"),
           f = create_group(c, g.get(), "force");
    s.wall_position.push_back(TimeSeries::create(c, p.get(), H5T_NATIVE_DOUBLE, {3}, 0));
    s.wall_velocity.push_back(TimeSeries::create(c, v.get(), H5T_NATIVE_DOUBLE, {3}, 0));
    s.wall_force.push_back(TimeSeries::create(c, f.get(), H5T_NATIVE_DOUBLE, {3}, 0));
  }
  for (const auto& name : h.observables) {
    Handle g = create_group(c, file, "/observables/" + name);
    s.observables.push_back(TimeSeries::create(c, g.get(), H5T_NATIVE_DOUBLE, {}, 0));
  }
  return s;
}

Series open_series(const Ctx& c, hid_t file, const TrajectoryHeader& h) {
  Series s;
  Handle clumps = open_group(c, file, kClumps);
  Handle edges = open_group(c, clumps.get(), "box/edges");
  s.edges = TimeSeries::open(c, edges.get(), H5T_NATIVE_DOUBLE);
  auto element = [&](const char* name, hid_t type) {
    Handle g = open_group(c, clumps.get(), name);
    return TimeSeries::open(c, g.get(), type);
  };
  s.position = element("position", H5T_NATIVE_DOUBLE);
  s.velocity = element("velocity", H5T_NATIVE_DOUBLE);
  s.orientation = element("orientation", H5T_NATIVE_DOUBLE);
  s.angular_velocity = element("angular_velocity", H5T_NATIVE_DOUBLE);
  if (h.any_periodic()) s.image = element("image", H5T_NATIVE_INT32);
  const std::size_t n = h.bodies();
  if (s.position.frame_values() != 3 * n || s.orientation.frame_values() != 4 * n)
    fail(c.file, "per-body datasets disagree with the number of bodies (" + std::to_string(n) + ")");
  for (const auto& w : h.walls) {
    Handle g = open_group(c, file, "/walls/" + w.name);
    Handle p = open_group(c, g.get(), "position"), v = open_group(c, g.get(), "velocity"),
           f = open_group(c, g.get(), "force");
    s.wall_position.push_back(TimeSeries::open(c, p.get(), H5T_NATIVE_DOUBLE));
    s.wall_velocity.push_back(TimeSeries::open(c, v.get(), H5T_NATIVE_DOUBLE));
    s.wall_force.push_back(TimeSeries::open(c, f.get(), H5T_NATIVE_DOUBLE));
  }
  for (const auto& name : h.observables) {
    Handle g = open_group(c, file, "/observables/" + name);
    s.observables.push_back(TimeSeries::open(c, g.get(), H5T_NATIVE_DOUBLE));
  }
  return s;
}

SchemaVersion check_version(const Ctx& c, hid_t file) {
  if (!exists(file, "/h5md")) fail(c.file, "not an H5MD file (no /h5md group)");
  if (!exists(file, "/h5md/modules/rodflow")) fail(c.file, "not a rodflow trajectory (no /h5md/modules/rodflow)");
  Handle module = open_group(c, file, "/h5md/modules/rodflow");
  auto v = read_attr<std::int32_t>(c, module.get(), "version");
  if (v.size() != 2) fail(c.file, "malformed rodflow schema version");
  if (v[0] != kSchemaMajor)
    fail(c.file, "rodflow schema version " + std::to_string(v[0]) + "." + std::to_string(v[1]) +
                     " is not supported by this reader (knows major version " + std::to_string(kSchemaMajor) + ")");
  return {v[0], v[1]};
}

TrajectoryHeader read_header(const Ctx& c, hid_t file) {
  TrajectoryHeader h;
  Handle clumps = open_group(c, file, kClumps);
  {
    Handle box = open_group(c, clumps.get(), "box");
    auto b = read_attr_strings(c, box.get(), "boundary");
    if (b.size() != 3) fail(c.file, "box boundary must have 3 entries");
    for (int i = 0; i < 3; ++i) h.boundary[i] = boundary_from_string(b[i]);
    auto o = read_dataset<double>(c, box.get(), "origin");
    if (o.size() != 3) fail(c.file, "box origin must have 3 entries");
    std::copy(o.begin(), o.end(), h.origin.begin());
  }
  h.id = read_dataset<std::int64_t>(c, clumps.get(), "id");
  h.species = read_dataset<std::int32_t>(c, clumps.get(), "species");
  h.mass = read_dataset<double>(c, clumps.get(), "mass");
  h.inertia = read_dataset<double>(c, clumps.get(), "inertia");

  Handle templates = open_group(c, file, "/templates");
  for (int k = 0;; ++k) {
    const std::string name = std::to_string(k);
    if (!exists(templates.get(), name)) break;
    Handle g = open_group(c, templates.get(), name);
    geometry::ClumpTemplate t;
    t.aspect_ratio = read_attr_scalar<double>(c, g.get(), "aspect_ratio");
    t.diameter = read_attr_scalar<double>(c, g.get(), "diameter");
    t.spheres = read_attr_scalar<std::int32_t>(c, g.get(), "spheres");
    t.volume = read_attr_scalar<double>(c, g.get(), "volume");
    t.mass = read_attr_scalar<double>(c, g.get(), "mass");
    t.mass_ratio = read_attr_scalar<double>(c, g.get(), "mass_ratio");
    auto inertia = read_attr<double>(c, g.get(), "inertia");
    if (inertia.size() != 3) fail(c.file, "template " + name + ": inertia must have 3 entries");
    std::copy(inertia.begin(), inertia.end(), t.inertia.begin());
    t.rule = read_attr_string(c, g.get(), "rule");
    t.offsets = read_dataset<double>(c, g.get(), "offsets");
    t.radii = read_dataset<double>(c, g.get(), "radii");
    h.templates.push_back(std::move(t));
  }

  Handle walls = open_group(c, file, "/walls");
  for (const auto& name : read_attr_strings(c, walls.get(), "order")) {
    Handle g = open_group(c, walls.get(), name);
    WallInfo w;
    w.name = name;
    w.kind = read_attr_string(c, g.get(), "kind");
    w.description = read_attr_string(c, g.get(), "description");
    w.geometry = read_attr<double>(c, g.get(), "geometry");
    h.walls.push_back(std::move(w));
  }
  Handle obs = open_group(c, file, "/observables");
  h.observables = read_attr_strings(c, obs.get(), "order");

  Handle scene = open_group(c, file, "/parameters/scene");
  for (const auto& k : read_attr_strings(c, scene.get(), "number_keys"))
    h.scene.numbers[k] = read_attr_scalar<double>(c, scene.get(), k);
  for (const auto& k : read_attr_strings(c, scene.get(), "string_keys"))
    h.scene.strings[k] = read_attr_string(c, scene.get(), k);
  h.scene.toml = read_attr_string(c, scene.get(), "toml");

  Handle prov = open_group(c, file, "/parameters/provenance");
  h.provenance.source = read_attr_string(c, prov.get(), "source");
  h.provenance.command_line = read_attr_string(c, prov.get(), "command_line");
  h.provenance.code_version = read_attr_string(c, prov.get(), "code_version");
  h.provenance.created = read_attr_string(c, prov.get(), "created");
  h.provenance.notes = read_attr_strings(c, prov.get(), "notes");
  auto paths = read_attr_strings(c, prov.get(), "input_paths");
  auto hashes = read_attr_strings(c, prov.get(), "input_sha256");
  auto bytes = read_attr<std::uint64_t>(c, prov.get(), "input_bytes");
  for (std::size_t i = 0; i < paths.size(); ++i)
    h.provenance.inputs.push_back({paths[i], i < hashes.size() ? hashes[i] : "", i < bytes.size() ? bytes[i] : 0});
  try {
    h.validate();
  } catch (const DataError& e) {
    fail(c.file, e.what());
  }
  return h;
}

std::size_t read_committed(const Ctx& c, hid_t file) {
  Handle module = open_group(c, file, "/h5md/modules/rodflow");
  const auto n = read_attr_scalar<std::int64_t>(c, module.get(), "frames_committed");
  if (n < 0) fail(c.file, "negative frames_committed");
  return static_cast<std::size_t>(n);
}

}  // namespace

// ================================================================= writer
struct TrajectoryWriter::Impl {
  Ctx ctx;
  Handle file;
  Handle module;
  TrajectoryHeader header;
  Series series;
  std::size_t frames = 0;
  std::vector<double> edges_buffer = std::vector<double>(9, 0.0);
};

TrajectoryWriter::TrajectoryWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& path, const TrajectoryHeader& header,
                                   WriteOptions options)
    : impl_(std::make_unique<Impl>()) {
  header.validate();
  auto& m = *impl_;
  m.ctx.file = path.string();
  m.header = header;
  m.file = check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, m.ctx.file,
                 "cannot create file");
  write_header(m.ctx, m.file.get(), header);
  m.series = create_series(m.ctx, m.file.get(), header, options.gzip_level);
  m.module = open_group(m.ctx, m.file.get(), "/h5md/modules/rodflow");
  check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), m.ctx.file, "flush failed");
}

TrajectoryWriter TrajectoryWriter::reopen(const std::filesystem::path& path, std::size_t keep_frames) {
  auto m = std::make_unique<Impl>();
  m->ctx.file = path.string();
  m->file = check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, m->ctx.file, "cannot open for appending");
  check_version(m->ctx, m->file.get());
  m->header = read_header(m->ctx, m->file.get());
  m->series = open_series(m->ctx, m->file.get(), m->header);
  const std::size_t committed = read_committed(m->ctx, m->file.get());
  if (keep_frames > committed)
    fail(m->ctx.file, "cannot keep " + std::to_string(keep_frames) + " frames: only " + std::to_string(committed) +
                          " are complete");
  m->frames = keep_frames;
  m->module = open_group(m->ctx, m->file.get(), "/h5md/modules/rodflow");
  write_attr(m->ctx, m->module.get(), "frames_committed", static_cast<std::int64_t>(keep_frames));
  check(H5Fflush(m->file.get(), H5F_SCOPE_GLOBAL), m->ctx.file, "flush failed");
  return TrajectoryWriter(std::move(m));
}

TrajectoryWriter::~TrajectoryWriter() {
  try {
    close();
  } catch (...) {
  }
}
TrajectoryWriter::TrajectoryWriter(TrajectoryWriter&&) noexcept = default;
TrajectoryWriter& TrajectoryWriter::operator=(TrajectoryWriter&&) noexcept = default;

void TrajectoryWriter::append(const Frame& f) {
  if (!impl_ || !impl_->file.valid()) throw DataError("trajectory writer is closed");
  auto& m = *impl_;
  f.validate(m.header, m.ctx.file + ": frame " + std::to_string(m.frames));
  const hsize_t k = m.frames;
  for (int i = 0; i < 3; ++i) m.edges_buffer[4 * i] = f.box_edges[i];
  m.series.edges.write(m.ctx, k, f.step, f.time, m.edges_buffer.data());
  m.series.position.write(m.ctx, k, f.step, f.time, f.position.data());
  m.series.velocity.write(m.ctx, k, f.step, f.time, f.velocity.data());
  m.series.orientation.write(m.ctx, k, f.step, f.time, f.orientation.data());
  m.series.angular_velocity.write(m.ctx, k, f.step, f.time, f.angular_velocity.data());
  if (m.series.image) m.series.image->write(m.ctx, k, f.step, f.time, f.image.data());
  for (std::size_t w = 0; w < f.walls.size(); ++w) {
    m.series.wall_position[w].write(m.ctx, k, f.step, f.time, f.walls[w].position.data());
    m.series.wall_velocity[w].write(m.ctx, k, f.step, f.time, f.walls[w].velocity.data());
    m.series.wall_force[w].write(m.ctx, k, f.step, f.time, f.walls[w].force.data());
  }
  for (std::size_t o = 0; o < f.observables.size(); ++o)
    m.series.observables[o].write(m.ctx, k, f.step, f.time, &f.observables[o]);
  // The frame is complete: commit it, then flush so that a kill from now on keeps it.
  check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), m.ctx.file, "flush failed");
  m.frames = k + 1;
  write_attr(m.ctx, m.module.get(), "frames_committed", static_cast<std::int64_t>(m.frames));
  check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), m.ctx.file, "flush failed");
}

std::size_t TrajectoryWriter::frames() const { return impl_ ? impl_->frames : 0; }

void TrajectoryWriter::update_provenance(const Provenance& provenance) {
  if (!impl_ || !impl_->file.valid()) throw DataError("trajectory writer is closed");
  auto& m = *impl_;
  Handle prov = open_group(m.ctx, m.file.get(), "/parameters/provenance");
  write_provenance(m.ctx, prov.get(), provenance);
  m.header.provenance = provenance;
  check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), m.ctx.file, "flush failed");
}
const TrajectoryHeader& TrajectoryWriter::header() const { return impl_->header; }

void TrajectoryWriter::close() {
  if (!impl_ || !impl_->file.valid()) return;
  impl_->series = Series{};
  impl_->module.reset();
  const herr_t status = H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL);
  impl_->file.reset();
  check(status, impl_->ctx.file, "flush failed on close");
}

// ================================================================= reader
struct TrajectoryReader::Impl {
  Ctx ctx;
  std::filesystem::path path;
  Handle file;
  TrajectoryHeader header;
  SchemaVersion version;
  Series series;
  std::size_t frames = 0;
  std::vector<double> times;
  std::vector<std::int64_t> steps;
  mutable std::vector<double> edges_buffer = std::vector<double>(9, 0.0);
};

TrajectoryReader::TrajectoryReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.path = path;
  m.ctx.file = path.string();
  if (!std::filesystem::exists(path)) fail(m.ctx.file, "no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) fail(m.ctx.file, "not an HDF5 file");
  m.file = check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, m.ctx.file, "cannot open");
  m.version = check_version(m.ctx, m.file.get());
  m.header = read_header(m.ctx, m.file.get());
  m.series = open_series(m.ctx, m.file.get(), m.header);
  m.frames = std::min<std::size_t>(read_committed(m.ctx, m.file.get()), m.series.position.extent());
  m.times = m.series.position.read_column<double>(m.ctx, false, m.frames);
  m.steps = m.series.position.read_column<std::int64_t>(m.ctx, true, m.frames);
}

TrajectoryReader::~TrajectoryReader() = default;
TrajectoryReader::TrajectoryReader(TrajectoryReader&&) noexcept = default;
TrajectoryReader& TrajectoryReader::operator=(TrajectoryReader&&) noexcept = default;

const TrajectoryHeader& TrajectoryReader::header() const { return impl_->header; }
SchemaVersion TrajectoryReader::version() const { return impl_->version; }
std::size_t TrajectoryReader::frames() const { return impl_->frames; }
const std::vector<double>& TrajectoryReader::times() const { return impl_->times; }
const std::vector<std::int64_t>& TrajectoryReader::steps() const { return impl_->steps; }
const std::filesystem::path& TrajectoryReader::path() const { return impl_->path; }

void TrajectoryReader::read(std::size_t i, Frame& f) const {
  const auto& m = *impl_;
  if (i >= m.frames)
    fail(m.ctx.file, "frame " + std::to_string(i) + " out of range (" + std::to_string(m.frames) + " frames)");
  f.resize(m.header);
  f.step = m.steps[i];
  f.time = m.times[i];
  m.series.edges.read(m.ctx, i, m.edges_buffer.data());
  for (int a = 0; a < 3; ++a) f.box_edges[a] = m.edges_buffer[4 * a];
  m.series.position.read(m.ctx, i, f.position.data());
  m.series.velocity.read(m.ctx, i, f.velocity.data());
  m.series.orientation.read(m.ctx, i, f.orientation.data());
  m.series.angular_velocity.read(m.ctx, i, f.angular_velocity.data());
  if (m.series.image) m.series.image->read(m.ctx, i, f.image.data());
  for (std::size_t w = 0; w < f.walls.size(); ++w) {
    m.series.wall_position[w].read(m.ctx, i, f.walls[w].position.data());
    m.series.wall_velocity[w].read(m.ctx, i, f.walls[w].velocity.data());
    m.series.wall_force[w].read(m.ctx, i, f.walls[w].force.data());
  }
  for (std::size_t o = 0; o < f.observables.size(); ++o) m.series.observables[o].read(m.ctx, i, &f.observables[o]);
}

Frame TrajectoryReader::read(std::size_t i) const {
  Frame f;
  read(i, f);
  return f;
}

void TrajectoryReader::for_each(std::size_t first, std::size_t last,
                                const std::function<void(const Frame&)>& visit) const {
  last = std::min(last, impl_->frames);
  Frame f;
  for (std::size_t i = first; i < last; ++i) {
    read(i, f);
    visit(f);
  }
}

}  // namespace rodflow::schema
