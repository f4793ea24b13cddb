// H5MD files of other programs read as trajectories (h5md_foreign.h): what is there is checked
// all at once, so that the refusal names everything that is missing.
#include "rodflow/schema/h5md_foreign.h"

#include <algorithm>
#include <cmath>

#include "rodflow/common/error.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/schema/h5md_header.h"
#include "rodflow/schema/h5md_layout.h"
#include "rodflow/schema/reduced_units.h"

namespace rodflow::schema::h5md {

using hdf5::Handle;
using hdf5::ObjectKind;

namespace {

std::string join(const std::vector<std::string>& items, const std::string& sep, const std::string& last_sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? last_sep : sep;
    out += items[i];
  }
  return out;
}

std::string text_attribute(const std::string& file, hid_t f, const std::string& group, const char* name) {
  if (hdf5::object_kind(f, group) != ObjectKind::kGroup) return "";
  Handle g = hdf5::open_group(file, f, group);
  if (!hdf5::attribute_exists(g.get(), name)) return "";
  try {
    return hdf5::read_string_attribute(file, g.get(), name);
  } catch (const DataError&) {
    return "";
  }
}

// "written by MDAnalysis 2.4.2", from /h5md/creator.
std::string creator(const std::string& file, hid_t f) {
  const std::string group = std::string(kH5md) + "/" + kCreator;
  const std::string name = text_attribute(file, f, group, kName), version = text_attribute(file, f, group, kVersion);
  if (name.empty()) return "of an unnamed program";
  return "written by " + name + (version.empty() ? "" : " " + version);
}

// The steps and times of an element's rows: explicit (1-D) datasets, or H5MD's fixed mode (a
// scalar increment with an optional offset attribute).
template <class T>
std::vector<T> read_clock_dataset(const std::string& file, hid_t group, const char* name, std::size_t rows) {
  const auto dims = hdf5::dataset_dims(file, group, name);
  if (dims.size() == 1) {
    auto v = hdf5::read_dataset<T>(file, group, name);
    if (v.size() < rows) hdf5::fail(file, hdf5::object_name(group) + "/" + name + " has fewer rows than value");
    v.resize(rows);
    return v;
  }
  const auto increment = hdf5::read_dataset<T>(file, group, name);
  if (increment.size() != 1) hdf5::fail(file, hdf5::object_name(group) + "/" + name + ": expected 1-D or scalar");
  Handle set = hdf5::check(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, file, std::string("missing ") + name);
  const T offset =
      hdf5::attribute_exists(set.get(), "offset") ? hdf5::read_scalar_attribute<T>(file, set.get(), "offset") : T{0};
  std::vector<T> v(rows);
  for (std::size_t i = 0; i < rows; ++i) v[i] = offset + static_cast<T>(i) * increment[0];
  return v;
}

}  // namespace

// Builds a ForeignFile, collecting every problem before refusing.
struct ForeignOpener {
  const std::string& file;
  hid_t f;
  std::string base;                   // /particles/<group>
  std::vector<std::string> missing;   // elements rodflow needs that the file lacks
  std::vector<std::string> problems;  // elements there but unusable
  std::vector<std::string> notes;

  std::string element_path(const char* name) const { return base + "/" + name; }

  // The value dataset of a time-dependent element, when it is one; its unit checked (unit "":
  // dimensionless, not checked).
  std::optional<hdf5::ExtendibleDataset> element(const char* name, const char* unit, const char* what) {
    const std::string path = element_path(name);
    if (hdf5::object_kind(f, path + "/" + kValue) != ObjectKind::kDataset) return std::nullopt;
    if (*unit) check_unit(path + "/" + kValue, unit, what);  // dimensionless data: whatever it says
    Handle g = hdf5::open_group(file, f, path);
    return hdf5::ExtendibleDataset::open(file, g.get(), kValue, H5T_NATIVE_DOUBLE);
  }

  void check_unit(const std::string& dataset, const char* expected, const char* what) {
    const auto slash = dataset.find_last_of('/');
    Handle g = hdf5::open_group(file, f, dataset.substr(0, slash));
    std::string unit;
    try {
      unit = read_unit(file, g.get(), dataset.substr(slash + 1));
    } catch (const DataError&) {
      unit = "?";
    }
    if (!unit.empty() && unit != expected)
      problems.push_back(dataset + " is in '" + unit + "', not in rodflow's reduced unit '" + expected + "' (" + what +
                         ")");
  }

  // The element's rows must be sampled at position's steps.
  void check_sampling(const char* name, const std::vector<std::int64_t>& steps) {
    const std::string path = element_path(name);
    if (hdf5::same_object(f, path + "/" + kStep, element_path(kPosition) + "/" + kStep)) return;
    if (hdf5::object_kind(f, path + "/" + kStep) != ObjectKind::kDataset) return;
    Handle g = hdf5::open_group(file, f, path);
    const auto own = read_clock_dataset<std::int64_t>(file, g.get(), kStep, steps.size());
    if (own != steps) problems.push_back(path + " is sampled at other steps than " + element_path(kPosition));
  }

  ForeignFile open() {
    const std::string by = creator(file, f);
    if (hdf5::object_kind(f, "/particles") != ObjectKind::kGroup)
      throw DataError(file + ": an H5MD file " + by + " without /particles: rodflow needs body positions");
    const auto groups = hdf5::child_groups(file, f, "/particles");
    if (std::find(groups.begin(), groups.end(), "clumps") != groups.end())
      base = kClumps;
    else if (groups.size() == 1)
      base = "/particles/" + groups[0];
    else
      throw DataError(file + ": an H5MD file " + by + " with " + std::to_string(groups.size()) +
                      " particle groups: rodflow reads /particles/clumps or a file's only group");

    ForeignFile out;
    TrajectoryHeader& h = out.header;
    ForeignSeries& s = out.series;
    s.file_ = file;

    // position (required), the box.
    auto position = element(kPosition, units::kLength, "sphere diameters d");
    std::size_t n = 0, rows = 0;
    if (!position) {
      missing.push_back(element_path(kPosition) + " (body positions)");
    } else {
      rows = position->rows();
      const auto dims = hdf5::dataset_dims(file, f, element_path(kPosition) + "/" + kValue);
      if (dims.size() != 3 || dims[2] != 3) {
        problems.push_back(element_path(kPosition) + "/value is not (T, N, 3)");
      } else {
        n = dims[1];
      }
    }
    const std::string box = element_path(kBox);
    if (hdf5::object_kind(f, box) != ObjectKind::kGroup) {
      missing.push_back(box);
    } else {
      Handle b = hdf5::open_group(file, f, box);
      int dimension = 0;
      try {
        dimension = read_dimension(file, b.get());
      } catch (const DataError&) {
      }
      if (dimension != 3) problems.push_back(box + " has no dimension 3 (rodflow's bodies are three-dimensional)");
      std::vector<std::string> boundary;
      if (hdf5::attribute_exists(b.get(), kBoundary))
        boundary = hdf5::read_string_list_attribute(file, b.get(), kBoundary);
      bool ok = boundary.size() == 3;
      for (int a = 0; ok && a < 3; ++a) {
        if (boundary[a] == "periodic" || boundary[a] == "none")
          h.boundary[a] = boundary_from_string(boundary[a]);
        else
          ok = false;
      }
      if (!ok) problems.push_back(box + " has no boundary of 3 strings periodic or none");
      if (hdf5::object_kind(f, box + "/" + kOrigin) == ObjectKind::kDataset) {
        const auto o = hdf5::read_dataset<double>(file, b.get(), kOrigin);
        if (o.size() == 3) std::copy(o.begin(), o.end(), h.origin.begin());
      }
    }

    // The sphere layout and the orientations.
    if (hdf5::object_kind(f, kTemplates) == ObjectKind::kGroup) h.templates = read_templates(file, f);
    if (h.templates.empty()) missing.push_back(std::string(kTemplates) + " (the bodies' sphere layout)");
    const bool spheres_only = !h.templates.empty() && std::all_of(h.templates.begin(), h.templates.end(),
                                                                  [](const auto& t) { return t.spheres == 1; });
    s.orientation_ = element(kOrientation, units::kNone, "dimensionless");
    if (s.orientation_) {
      const auto dims = hdf5::dataset_dims(file, f, element_path(kOrientation) + "/" + kValue);
      if (dims.size() != 3 || dims[1] != n || (dims[2] != 4 && dims[2] != 3))
        problems.push_back(element_path(kOrientation) + "/value is not (T, N, 4) quaternions or (T, N, 3) axes");
      else if (dims[2] == 3)
        notes.push_back("orientation: unit rod axes, turned into the minimal rotation from body x");
    } else if (!spheres_only) {
      missing.push_back(element_path(kOrientation) + " (body orientations: quaternions w, x, y, z or rod axes)");
    }
    s.velocity_ = element(kVelocity, units::kVelocity, "sqrt(g d)");
    s.angular_velocity_ = element(kAngularVelocity, units::kAngularVelocity, "sqrt(g/d)");
    if (h.any_periodic()) s.image_ = element(kImage, units::kNone, "dimensionless");
    using Element = std::optional<hdf5::ExtendibleDataset>;
    const std::pair<Element*, const char*> vectors[] = {
        {&s.velocity_, kVelocity}, {&s.angular_velocity_, kAngularVelocity}, {&s.image_, kImage}};
    for (const auto& [e, name] : vectors) {
      if (*e && (*e)->row_values() != 3 * n) problems.push_back(element_path(name) + "/value is not (T, N, 3)");
      if (!*e && (e != &s.image_ || h.any_periodic())) notes.push_back(std::string(name) + ": not in the file, zero");
    }

    // Box edges: time-dependent or fixed, a vector or a matrix.
    const std::string edges = box + "/edges";
    if (hdf5::object_kind(f, edges) == ObjectKind::kGroup) {
      s.edges_ = element("box/edges", units::kLength, "sphere diameters d");
      const std::size_t k = s.edges_ ? s.edges_->row_values() : 0;
      if (k != 3 && k != 9) {
        problems.push_back(edges + "/value is not (T, 3) or (T, 3, 3)");
        s.edges_.reset();
      }
    } else if (hdf5::object_kind(f, edges) == ObjectKind::kDataset) {
      check_unit(edges, units::kLength, "sphere diameters d");
      Handle b = hdf5::open_group(file, f, box);
      const auto e = hdf5::read_dataset<double>(file, b.get(), "edges");
      if (e.size() == 3)
        s.fixed_edges_ = {e[0], e[1], e[2]};
      else if (e.size() == 9)
        s.fixed_edges_ = {e[0], e[4], e[8]};
      else
        problems.push_back(edges + " is not (3) or (3, 3)");
    } else if (h.any_periodic()) {
      missing.push_back(edges + " (the lengths of the periodic box)");
    }

    if (position) {
      Handle g = hdf5::open_group(file, f, element_path(kPosition));
      for (const Element* e : {&s.velocity_, &s.orientation_, &s.angular_velocity_, &s.image_, &s.edges_})
        if (*e) rows = std::min<std::size_t>(rows, (*e)->rows());
      if (hdf5::object_kind(g.get(), kStep) != ObjectKind::kDataset) {
        missing.push_back(element_path(kPosition) + "/step");
      } else {
        out.steps = read_clock_dataset<std::int64_t>(file, g.get(), kStep, rows);
        if (hdf5::object_kind(g.get(), kTime) == ObjectKind::kDataset) {
          check_unit(element_path(kPosition) + "/" + kTime, units::kTime, "sqrt(d/g)");
          out.times = read_clock_dataset<double>(file, g.get(), kTime, rows);
        } else {
          h.time_is_step = true;
          out.times.assign(out.steps.begin(), out.steps.end());
          notes.push_back("no position/time: time = step");
        }
        for (const char* name : {kVelocity, kOrientation, kAngularVelocity, kImage, "box/edges"})
          check_sampling(name, out.steps);
      }
    }
    if (!missing.empty() || !problems.empty()) {
      std::vector<std::string> parts;
      if (!missing.empty()) parts.push_back("it lacks " + join(missing, ", ", " and "));
      parts.insert(parts.end(), problems.begin(), problems.end());
      throw DataError(file + ": an H5MD file " + by + ", not by rodflow (no " + kModule +
                      "), that rodflow cannot read as a trajectory: " + join(parts, "; ", "; "));
    }

    // Bodies: id, species, mass and inertia, else from the templates.
    out.frames = rows;
    s.position_ = std::move(*position);
    auto per_body = [&](const char* name, std::size_t per) {
      const std::string path = element_path(name);
      if (hdf5::object_kind(f, path) != ObjectKind::kDataset) return false;
      const auto d = hdf5::dataset_dims(file, f, path);
      const bool ok = per == 1 ? (d.size() == 1 && d[0] == n) : (d.size() == 2 && d[0] == n && d[1] == per);
      if (!ok)
        throw DataError(file + ": " + path + " does not hold " + std::to_string(per) + " value(s) for each of the " +
                        std::to_string(n) + " bodies");
      return true;
    };
    Handle clumps = hdf5::open_group(file, f, base);
    if (per_body(kId, 1)) {
      h.id = hdf5::read_dataset<std::int64_t>(file, clumps.get(), kId);
    } else {
      for (std::size_t i = 0; i < n; ++i) h.id.push_back(static_cast<std::int64_t>(i + 1));
      notes.push_back("id: 1..N in file order");
    }
    if (per_body(kSpecies, 1)) {
      h.species = hdf5::read_dataset<std::int32_t>(file, clumps.get(), kSpecies);
    } else if (h.templates.size() == 1) {
      h.species.assign(n, 0);
    } else {
      throw DataError(file + ": " + element_path(kSpecies) + " is missing: it says which of the " +
                      std::to_string(h.templates.size()) + " templates each body is");
    }
    for (auto sp : h.species)
      if (sp < 0 || static_cast<std::size_t>(sp) >= h.templates.size())
        throw DataError(file + ": " + element_path(kSpecies) + ": species " + std::to_string(sp) + " has no template");
    if (per_body(kMass, 1)) {
      check_unit(element_path(kMass), units::kMass, "sphere masses m");
      h.mass = hdf5::read_dataset<double>(file, clumps.get(), kMass);
    } else {
      for (auto sp : h.species) h.mass.push_back(h.templates[sp].mass);
    }
    if (per_body(kInertia, 3)) {
      h.inertia = hdf5::read_dataset<double>(file, clumps.get(), kInertia);
    } else {
      for (auto sp : h.species)
        h.inertia.insert(h.inertia.end(), h.templates[sp].inertia.begin(), h.templates[sp].inertia.end());
    }
    if (!problems.empty())  // units of mass
      throw DataError(file + ": an H5MD file " + by + ": " + join(problems, "; ", "; "));

    const std::string author_group = std::string(kH5md) + "/" + kAuthor;
    h.author = text_attribute(file, f, author_group, kName);
    h.scene.numbers["aspect_ratio"] = h.templates[0].aspect_ratio;
    h.scene.numbers["spheres_per_clump"] = h.templates[0].spheres;
    h.scene.strings["importer"] = "h5md";
    h.provenance.source = "h5md file";
    h.provenance.code_version = by.rfind("written by ", 0) == 0 ? by.substr(11) : "";
    h.provenance.notes = notes;
    h.provenance.notes.insert(h.provenance.notes.begin(), "an H5MD file " + by + ", read from " + base);
    try {
      h.validate();
    } catch (const DataError& e) {
      throw DataError(file + ": " + e.what());
    }
    s.buffer_.resize(4 * n);
    return out;
  }
};

ForeignFile open_foreign(const std::string& file, hid_t file_id) {
  return ForeignOpener{file, file_id, {}, {}, {}, {}}.open();
}

void ForeignSeries::read(std::size_t i, Frame& f) const {
  const std::size_t n = f.bodies();
  position_.read_row(i, f.position.data());
  if (velocity_) velocity_->read_row(i, f.velocity.data());
  if (angular_velocity_) angular_velocity_->read_row(i, f.angular_velocity.data());
  if (image_) {
    // int32 in memory: read as doubles, then rounded (H5MD images may be floats).
    image_->read_row(i, buffer_.data());
    for (std::size_t k = 0; k < 3 * n; ++k) f.image[k] = static_cast<std::int32_t>(std::lround(buffer_[k]));
  }
  if (orientation_) {
    if (orientation_->row_values() == 4 * n) {
      orientation_->read_row(i, f.orientation.data());
    } else {
      orientation_->read_row(i, buffer_.data());
      for (std::size_t b = 0; b < n; ++b) {
        const double* u = &buffer_[3 * b];
        const double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        const auto q = geometry::quaternion_from_axis(
            len > 0 ? std::array<double, 3>{u[0] / len, u[1] / len, u[2] / len} : std::array<double, 3>{1, 0, 0});
        std::copy(q.begin(), q.end(), f.orientation.begin() + 4 * b);
      }
    }
  }
  if (edges_) {
    double e[9];
    edges_->read_row(i, e);
    if (edges_->row_values() == 9)
      f.box_edges = {e[0], e[4], e[8]};
    else
      f.box_edges = {e[0], e[1], e[2]};
  } else {
    f.box_edges = fixed_edges_;
  }
}

}  // namespace rodflow::schema::h5md
