#include "rodflow/analysis/hdf5_table.h"

#include <hdf5.h>

#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_handle.h"

namespace rodflow::analysis {

namespace {

struct Silence {
  Silence() { hdf5::silence_errors(); }
};

using Id = hdf5::Handle;
using hdf5::link_exists;

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw DataError(file + ": " + what); }

std::string parent_of(const std::string& path) {
  const auto p = path.find_last_of('/');
  return p == 0 || p == std::string::npos ? "/" : path.substr(0, p);
}

}  // namespace

Hdf5Writer::Hdf5Writer(const std::filesystem::path& path) : name_(path.string()) {
  static const Silence silence;
  file_ = H5Fcreate(name_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) fail(name_, "cannot create the file");
}

Hdf5Writer::~Hdf5Writer() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

void Hdf5Writer::close() {
  if (file_ >= 0) {
    const herr_t st = H5Fclose(static_cast<hid_t>(file_));
    file_ = -1;
    if (st < 0) fail(name_, "cannot close the file");
  }
}

void Hdf5Writer::group(const std::string& path) {
  const hid_t f = static_cast<hid_t>(file_);
  if (link_exists(f, path)) return;
  group(parent_of(path));
  Id g(H5Gcreate2(f, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!g.valid()) fail(name_, "cannot create group " + path);
}

namespace {
template <class T>
void write_1d(hid_t f, const std::string& file, const std::string& path, hid_t type, const std::vector<T>& v) {
  const hsize_t dims[1] = {static_cast<hsize_t>(v.size())};
  Id space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Id d(H5Dcreate2(f, path.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(file, "cannot create dataset " + path);
  if (!v.empty() && H5Dwrite(d.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(file, "cannot write dataset " + path);
}
}  // namespace

void Hdf5Writer::dataset(const std::string& path, const std::vector<double>& values) {
  group(parent_of(path));
  write_1d(static_cast<hid_t>(file_), name_, path, H5T_NATIVE_DOUBLE, values);
}

void Hdf5Writer::dataset(const std::string& path, const std::vector<int>& values) {
  group(parent_of(path));
  std::vector<std::int32_t> v(values.begin(), values.end());
  write_1d(static_cast<hid_t>(file_), name_, path, H5T_NATIVE_INT32, v);
}

void Hdf5Writer::scalar(const std::string& path, double value) {
  group(parent_of(path));
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id d(H5Dcreate2(static_cast<hid_t>(file_), path.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                  H5P_DEFAULT),
       H5Dclose);
  if (!d.valid() || H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) < 0)
    fail(name_, "cannot write dataset " + path);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name, double value) {
  group(object);
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id a(H5Acreate_by_name(static_cast<hid_t>(file_), object.c_str(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(),
                         H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
       H5Aclose);
  if (!a.valid() || H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    fail(name_, "cannot write attribute " + object + "/" + name);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name, const std::string& value) {
  group(object);
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), std::max<std::size_t>(1, value.size()));
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id a(H5Acreate_by_name(static_cast<hid_t>(file_), object.c_str(), name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                         H5P_DEFAULT, H5P_DEFAULT),
       H5Aclose);
  std::string buf = value.empty() ? std::string(1, '\0') : value;
  if (!a.valid() || H5Awrite(a.get(), type.get(), buf.data()) < 0)
    fail(name_, "cannot write attribute " + object + "/" + name);
}

Hdf5Reader::Hdf5Reader(const std::filesystem::path& path) : name_(path.string()) {
  static const Silence silence;
  file_ = H5Fopen(name_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) fail(name_, "cannot open as HDF5");
}

Hdf5Reader::~Hdf5Reader() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

bool Hdf5Reader::exists(const std::string& path) const { return link_exists(static_cast<hid_t>(file_), path); }

std::vector<double> Hdf5Reader::dataset(const std::string& path) const {
  if (!exists(path)) fail(name_, "missing dataset " + path);
  Id d(H5Dopen2(static_cast<hid_t>(file_), path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) fail(name_, "cannot open dataset " + path);
  Id space(H5Dget_space(d.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> v(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (!v.empty() && H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(name_, "cannot read dataset " + path);
  return v;
}

double Hdf5Reader::scalar(const std::string& path) const {
  const auto v = dataset(path);
  if (v.size() != 1) fail(name_, path + " is not a single value");
  return v[0];
}

double Hdf5Reader::attribute(const std::string& object, const std::string& name) const {
  Id a(H5Aopen_by_name(static_cast<hid_t>(file_), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(name_, "missing attribute " + object + "/" + name);
  double v = 0;
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail(name_, "cannot read attribute " + object + "/" + name);
  return v;
}

std::string Hdf5Reader::string_attribute(const std::string& object, const std::string& name) const {
  Id a(H5Aopen_by_name(static_cast<hid_t>(file_), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(name_, "missing attribute " + object + "/" + name);
  Id type(H5Aget_type(a.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) fail(name_, "attribute " + object + "/" + name + " is not a string");
  if (H5Tis_variable_str(type.get()) > 0) {
    char* p = nullptr;
    Id mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    if (H5Aread(a.get(), mem.get(), &p) < 0) fail(name_, "cannot read attribute " + name);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string buf(size, '\0');
  if (H5Aread(a.get(), type.get(), buf.data()) < 0) fail(name_, "cannot read attribute " + name);
  const auto end = buf.find('\0');
  return end == std::string::npos ? buf : buf.substr(0, end);
}

}  // namespace rodflow::analysis
