// Path-addressed HDF5 writer and reader (hdf5_file.h) over the typed layer.
#include "rodflow/common/hdf5_file.h"

#include "rodflow/common/error.h"

namespace rodflow::hdf5 {
namespace {

std::string parent_of(const std::string& path) {
  const auto p = path.find_last_of('/');
  return p == 0 || p == std::string::npos ? "/" : path.substr(0, p);
}

}  // namespace

Writer::Writer(const std::filesystem::path& path) : name_(path.string()), file_(create_file(path, name_)) {}

void Writer::close() {
  if (!file_.valid()) return;
  const herr_t flushed = H5Fflush(file_.get(), H5F_SCOPE_GLOBAL);
  const std::string reason = flushed < 0 ? system_error_text() : "";
  const herr_t closed = H5Fclose(file_.release());  // closed (or failed to close) exactly once
  if (flushed < 0 || closed < 0)
    throw DataError(name_ + ": cannot close the file" + (reason.empty() ? "" : " (" + reason + ")"));
}

void Writer::group(const std::string& path) { ensure_group(name_, file_.get(), path); }

void Writer::dataset(const std::string& path, const std::vector<double>& values) {
  group(parent_of(path));
  write_dataset<double>(name_, file_.get(), path, values);
}

void Writer::dataset(const std::string& path, const std::vector<int>& values) {
  group(parent_of(path));
  write_dataset<std::int32_t>(name_, file_.get(), path, values);
}

void Writer::dataset(const std::string& path, const std::vector<std::uint8_t>& values) {
  group(parent_of(path));
  write_dataset<std::uint8_t>(name_, file_.get(), path, values);
}

void Writer::scalar(const std::string& path, double value) {
  group(parent_of(path));
  write_scalar_dataset(name_, file_.get(), path, value);
}

void Writer::attribute(const std::string& object, const std::string& name, double value) {
  group(object);
  Handle obj = check(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), H5Oclose, name_, "cannot open " + object);
  write_scalar_attribute(name_, obj.get(), name, value);
}

void Writer::integer_attribute(const std::string& object, const std::string& name, std::int64_t value) {
  group(object);
  Handle obj = check(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), H5Oclose, name_, "cannot open " + object);
  write_scalar_attribute(name_, obj.get(), name, value);
}

void Writer::attribute(const std::string& object, const std::string& name, const std::string& value) {
  group(object);
  Handle obj = check(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), H5Oclose, name_, "cannot open " + object);
  write_string_attribute(name_, obj.get(), name, value, StringLayout::kNullPaddedUtf8);
}

Reader::Reader(const std::filesystem::path& path) : name_(path.string()), file_(open_file(path, false, name_)) {}

Handle Reader::open_object(const std::string& object) const {
  if (!link_exists(file_.get(), object)) fail(name_, "missing group " + object);
  return check(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), H5Oclose, name_, "cannot open " + object);
}

bool Reader::exists(const std::string& path) const { return link_exists(file_.get(), path); }

bool Reader::attribute_exists(const std::string& object, const std::string& name) const {
  return exists(object) && H5Aexists_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<double> Reader::dataset(const std::string& path) const {
  if (!exists(path)) fail(name_, "missing dataset " + path);
  return read_dataset<double>(name_, file_.get(), path);
}

std::optional<std::vector<double>> Reader::optional_dataset(const std::string& path) const {
  if (!exists(path)) return std::nullopt;
  const auto dims = dataset_dims(name_, file_.get(), path);
  if (dims.size() != 1)
    fail(name_, "dataset " + path + " has rank " + std::to_string(dims.size()) + ", expected 1 (one value per slice)");
  return read_dataset<double>(name_, file_.get(), path);
}

double Reader::scalar(const std::string& path) const {
  const auto v = dataset(path);
  if (v.size() != 1) fail(name_, path + " is not a single value");
  return v[0];
}

double Reader::attribute(const std::string& object, const std::string& name) const {
  return read_scalar_attribute<double>(name_, open_object(object).get(), name);
}

std::string Reader::string_attribute(const std::string& object, const std::string& name) const {
  return read_string_attribute(name_, open_object(object).get(), name);
}

AttributeNames Reader::attribute_names(const std::string& object) const {
  return hdf5::attribute_names(open_object(object).get());
}

std::vector<std::string> Reader::child_groups(const std::string& object) const {
  return hdf5::child_groups(name_, file_.get(), object);
}

namespace {
void collect_text(const std::string& file, hid_t group, const std::string& prefix, int depth,
                  std::map<std::string, std::string>* into) {
  const AttributeNames names = attribute_names(group);
  std::vector<std::string> all = names.numbers;
  all.insert(all.end(), names.strings.begin(), names.strings.end());
  for (const auto& name : all) {
    Handle attr(H5Aopen(group, name.c_str(), H5P_DEFAULT), H5Aclose);
    AttributeText t;
    if (attr.valid() && read_attribute_text(attr.get(), &t)) (*into)[prefix + name] = t.text;
  }
  if (depth <= 0) return;
  for (const auto& child : child_groups(file, group, ".")) {
    Handle g(H5Gopen2(group, child.c_str(), H5P_DEFAULT), H5Gclose);
    if (g.valid()) collect_text(file, g.get(), prefix + child + ".", depth - 1, into);
  }
}
}  // namespace

std::map<std::string, std::string> Reader::attributes_as_text(const std::string& object, int depth) const {
  std::map<std::string, std::string> out;
  Handle g = open_group(name_, file_.get(), object);
  collect_text(name_, g.get(), "", depth, &out);
  return out;
}

std::optional<AttributeText> Reader::attribute_text(const std::string& object, const std::string& name) const {
  if (!attribute_exists(object, name)) return std::nullopt;
  Handle attr(H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  AttributeText t;
  if (!attr.valid() || !read_attribute_text(attr.get(), &t)) return std::nullopt;
  return t;
}

}  // namespace rodflow::hdf5
