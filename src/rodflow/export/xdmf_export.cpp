// The XDMF 3 sidecar and its derived-data sibling (xdmf_export.h). XDMF reference:
// https://www.xdmf.org/index.php/XDMF_Model_and_Format (Grid, Topology Polyvertex, Geometry XYZ,
// Attribute, DataItem Format="HDF" and ItemType="HyperSlab" with start/stride/count rows).
#include "rodflow/export/xdmf_export.h"

#include <cstdio>
#include <sstream>

#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_io.h"
#include "rodflow/export/sphere_layout.h"
#include "rodflow/schema/h5md_layout.h"

namespace rodflow::exporting {
namespace {

namespace h5md = schema::h5md;

// An HDF5 dataset as an XDMF DataItem sees it: "file:/path", shape and element type.
struct H5Array {
  std::string ref;
  std::vector<hsize_t> dims;
  std::string number_type;  // Float | Int
  std::size_t precision = 8;
};

// Text as XML character data or attribute value.
std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

H5Array describe(const std::string& file, hid_t loc, const std::string& ref_file, const std::string& path) {
  H5Array a{xml_escape(ref_file) + ":" + path, hdf5::dataset_dims(file, loc, path), "Float", 8};
  const auto type = hdf5::dataset_element_type(file, loc, path);
  a.number_type = type.type_class == H5T_FLOAT ? "Float" : "Int";
  a.precision = type.size;
  return a;
}

std::string join(const std::vector<hsize_t>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + std::to_string(v[i]);
  return s;
}

std::string data_item(const H5Array& a) {
  return "<DataItem Dimensions=\"" + join(a.dims) + "\" NumberType=\"" + a.number_type + "\" Precision=\"" +
         std::to_string(a.precision) + "\" Format=\"HDF\">" + a.ref + "</DataItem>";
}

// Row `row` of a (T, N, c) time series: all N x c values, or component `component` only (N values).
std::string frame_slab(const H5Array& a, hsize_t row, int component = -1) {
  const hsize_t n = a.dims.at(1), c = a.dims.at(2);
  const bool one = component >= 0;
  const std::string shape = one ? std::to_string(n) : std::to_string(n) + " " + std::to_string(c);
  const std::string start = std::to_string(row) + " 0 " + (one ? std::to_string(component) : "0");
  const std::string count = "1 " + std::to_string(n) + " " + (one ? "1" : std::to_string(c));
  return "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" + shape + "\" Type=\"HyperSlab\">"
         "<DataItem Dimensions=\"3 3\" Format=\"XML\">" + start + " 1 1 1 " + count + "</DataItem>" +
         data_item(a) + "</DataItem>";
}

std::string attribute(const std::string& name, const std::string& type, const std::string& item) {
  return "      <Attribute Name=\"" + name + "\" AttributeType=\"" + type + "\" Center=\"Node\">" + item +
         "</Attribute>\n";
}

// A Uniform grid of points (its closing tag is the caller's); `time` is its Time element or "".
std::string points_grid(const std::string& name, const std::string& time, std::size_t points, const H5Array& position,
                        hsize_t row) {
  return "     <Grid Name=\"" + name + "\" GridType=\"Uniform\">\n" + time + "      <Topology TopologyType=\"Polyvertex\" "
         "NumberOfElements=\"" + std::to_string(points) + "\" NodesPerElement=\"1\"/>\n"
         "      <Geometry GeometryType=\"XYZ\">" + frame_slab(position, row) + "</Geometry>\n";
}

// The path of `target` as written in the XDMF: relative to the XDMF's directory when possible.
std::string reference_path(const std::filesystem::path& target, const std::filesystem::path& xdmf) {
  const auto dir = std::filesystem::absolute(xdmf).parent_path();
  const auto rel = std::filesystem::absolute(target).lexically_normal().lexically_relative(dir);
  return rel.empty() ? std::filesystem::absolute(target).string() : rel.string();
}

// The datasets of the sibling file the XDMF points into.
struct DerivedArrays {
  H5Array body_director, sphere_position, sphere_velocity, sphere_director, sphere_body, sphere_species, sphere_radius;
};

// Streams the derived datasets of the selected frames into the open file f.
void write_derived_rows(const ExportJob& job, const SphereTable& spheres, const std::string& name, hid_t f) {
  const auto& header = job.reader.header();
  const bool with_spheres = job.layout == ExportLayout::kSpheres;
  const hsize_t n = header.bodies(), m = spheres.spheres();
  hdf5::ensure_group(name, f, "/bodies");
  auto director = hdf5::ExtendibleDataset::create(name, f, "/bodies/director", H5T_NATIVE_DOUBLE, {n, 3}, 1);
  auto time = hdf5::ExtendibleDataset::create(name, f, "/time", H5T_NATIVE_DOUBLE, {}, 0);
  auto step = hdf5::ExtendibleDataset::create(name, f, "/step", H5T_NATIVE_INT64, {}, 0);
  hdf5::ExtendibleDataset position, velocity, sphere_director;
  if (with_spheres) {
    hdf5::ensure_group(name, f, "/spheres");
    position = hdf5::ExtendibleDataset::create(name, f, "/spheres/position", H5T_NATIVE_DOUBLE, {m, 3}, 1);
    velocity = hdf5::ExtendibleDataset::create(name, f, "/spheres/velocity", H5T_NATIVE_DOUBLE, {m, 3}, 1);
    sphere_director = hdf5::ExtendibleDataset::create(name, f, "/spheres/director", H5T_NATIVE_DOUBLE, {m, 3}, 1);
    std::vector<std::int64_t> body_id;
    for (std::size_t b : spheres.body) body_id.push_back(header.id[b]);
    hdf5::write_dataset<std::int64_t>(name, f, "/spheres/body", body_id);
    hdf5::write_dataset<std::int32_t>(name, f, "/spheres/species", spheres.species);
    hdf5::write_dataset<double>(name, f, "/spheres/radius", spheres.radius);
  }
  schema::Frame frame;
  SphereState state;
  std::vector<double> u, us(3 * m);
  for (std::size_t r = 0; r < job.frames.size(); ++r) {
    job.reader.read(job.frames[r], frame);
    body_directors(frame, u);
    director.write_row(r, u.data());
    time.write_row(r, &frame.time);
    step.write_row(r, &frame.step);
    if (!with_spheres) continue;
    place_spheres(spheres, frame, state);
    for (std::size_t s = 0; s < m; ++s)
      for (int a = 0; a < 3; ++a) us[3 * s + a] = u[3 * spheres.body[s] + a];
    position.write_row(r, state.position.data());
    velocity.write_row(r, state.velocity.data());
    sphere_director.write_row(r, us.data());
  }
}

DerivedArrays write_derived(const ExportJob& job, const SphereTable& spheres, const std::filesystem::path& path,
                            const std::string& ref) {
  const std::string name = path.string();
  AtomicOutput out(path);
  hdf5::Handle f = hdf5::create_file(out.temporary_path(), name);
  write_derived_rows(job, spheres, name, f.get());
  hdf5::flush(f.get(), name);
  DerivedArrays d;
  d.body_director = describe(name, f.get(), ref, "/bodies/director");
  if (job.layout == ExportLayout::kSpheres) {
    d.sphere_position = describe(name, f.get(), ref, "/spheres/position");
    d.sphere_velocity = describe(name, f.get(), ref, "/spheres/velocity");
    d.sphere_director = describe(name, f.get(), ref, "/spheres/director");
    d.sphere_body = describe(name, f.get(), ref, "/spheres/body");
    d.sphere_species = describe(name, f.get(), ref, "/spheres/species");
    d.sphere_radius = describe(name, f.get(), ref, "/spheres/radius");
  }
  f = hdf5::Handle();  // closed before the rename
  out.commit();
  return d;
}

std::string clumps_path(const char* element) { return std::string(h5md::kClumps) + "/" + element; }
std::string series_value(const char* element) { return clumps_path(element) + "/" + h5md::kValue; }

}  // namespace

std::filesystem::path xdmf_derived_path(const std::filesystem::path& output) {
  auto p = output;
  return p.replace_extension(".derived.h5");
}

ExportSummary write_xdmf(const ExportJob& job) {
  const auto& header = job.reader.header();
  const std::string traj = job.trajectory.string();
  const auto derived_path = xdmf_derived_path(job.output);
  const SphereTable spheres = job.layout == ExportLayout::kSpheres ? sphere_table(header) : SphereTable{};
  const DerivedArrays derived = write_derived(job, spheres, derived_path, reference_path(derived_path, job.output));

  hdf5::Handle f = hdf5::open_file(job.trajectory, false, traj);
  const std::string ref = reference_path(job.trajectory, job.output);
  const H5Array position = describe(traj, f.get(), ref, series_value(h5md::kPosition));
  const H5Array velocity = describe(traj, f.get(), ref, series_value(h5md::kVelocity));
  const H5Array orientation = describe(traj, f.get(), ref, series_value(h5md::kOrientation));
  const H5Array angular = describe(traj, f.get(), ref, series_value(h5md::kAngularVelocity));
  const H5Array id = describe(traj, f.get(), ref, clumps_path(h5md::kId));
  const H5Array species = describe(traj, f.get(), ref, clumps_path(h5md::kSpecies));
  const H5Array mass = describe(traj, f.get(), ref, clumps_path(h5md::kMass));

  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!-- rodflow export of " << job.trajectory.filename().string()
    << " (docs/export.md): body centres, velocity (sqrt(g d)), orientation quaternion (w, x, y, z), rod axis,"
       " angular velocity (sqrt(g/d)); lengths in d -->\n"
       "<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"trajectory\" GridType=\"Collection\" "
       "CollectionType=\"Temporal\">\n";
  const std::size_t n = header.bodies();
  for (std::size_t r = 0; r < job.frames.size(); ++r) {
    const hsize_t row = job.frames[r];
    char value[64];
    std::snprintf(value, sizeof value, "%.17g", job.reader.times()[row]);
    const std::string time = std::string("      <Time Value=\"") + value + "\"/>\n";
    const bool with_spheres = job.layout == ExportLayout::kSpheres;
    if (with_spheres)
      x << "   <Grid Name=\"frame " << row << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n" << time;
    x << points_grid("bodies", with_spheres ? "" : time, n, position, row)
      << attribute("velocity", "Vector", frame_slab(velocity, row))
      << attribute("orientation", "Matrix", frame_slab(orientation, row))
      << attribute("director", "Vector", frame_slab(derived.body_director, r))
      << attribute("angular_velocity", "Vector", frame_slab(angular, row))
      << attribute("id", "Scalar", data_item(id)) << attribute("species", "Scalar", data_item(species))
      << attribute("mass", "Scalar", data_item(mass)) << "     </Grid>\n";
    if (!with_spheres) continue;
    x << points_grid("spheres", "", spheres.spheres(), derived.sphere_position, r)
      << attribute("velocity", "Vector", frame_slab(derived.sphere_velocity, r))
      << attribute("director", "Vector", frame_slab(derived.sphere_director, r))
      << attribute("body", "Scalar", data_item(derived.sphere_body))
      << attribute("species", "Scalar", data_item(derived.sphere_species))
      << attribute("radius", "Scalar", data_item(derived.sphere_radius)) << "     </Grid>\n   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  f = hdf5::Handle();
  write_text_atomically(job.output, x.str());
  return ExportSummary{ExportFormat::kXdmf, job.layout, {job.output, derived_path}, job.frames.size(), n,
                       spheres.spheres()};
}

}  // namespace rodflow::exporting
