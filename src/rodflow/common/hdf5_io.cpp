// The typed HDF5 layer (hdf5_io.h): HDF5 C API calls with errors turned into one-line DataErrors.
#include "rodflow/common/hdf5_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "rodflow/common/error.h"

namespace rodflow::hdf5 {

// ------------------------------------------------------------------ errors
namespace {

// The HDF5 library closes, at process exit, every file still open; a file whose writes failed
// (a full disk) may refuse to close and then crashes the library's shutdown (H5F__close_cb).
// Every rodflow file is closed by its owner, also on failure (what HDF5 could not close then is
// lost anyway), so the library's own shutdown pass is switched off. It has to be requested
// before the library initialises: at static initialisation.
const bool kNoShutdownPass = H5dont_atexit() >= 0;

// HDF5 describes a failed system call as "..., errno = 28, error message = 'No space left on
// device'": the text between the quotes of the deepest such record.
herr_t find_system_error(unsigned, const H5E_error2_t* record, void* data) {
  if (!record->desc) return 0;
  const std::string desc = record->desc;
  const std::string key = "error message = '";
  const auto at = desc.find(key);
  if (at == std::string::npos) return 0;
  const auto begin = at + key.size();
  const auto end = desc.find('\'', begin);
  *static_cast<std::string*>(data) = desc.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  return 1;  // the first (innermost) one found walking upward
}

}  // namespace

std::string system_error_text() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, find_system_error, &text);
  return text;
}

void fail(const std::string& file, const std::string& what) {
  const std::string reason = system_error_text();
  throw DataError(file + ": " + what + (reason.empty() ? "" : " (" + reason + ")"));
}

Handle check(hid_t id, herr_t (*closer)(hid_t), const std::string& file, const std::string& what) {
  if (id < 0) fail(file, what);
  return Handle(id, closer);
}

void check(herr_t status, const std::string& file, const std::string& what) {
  if (status < 0) fail(file, what);
}

// ------------------------------------------------------------------ files, groups, links
Handle create_file(const std::filesystem::path& path, const std::string& file) {
  silence_errors();
  return check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, file, "cannot create file");
}

Handle open_file(const std::filesystem::path& path, bool writable, const std::string& file) {
  silence_errors();
  return check(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, file,
               writable ? "cannot open for writing" : "cannot open as HDF5");
}

void flush(hid_t file_id, const std::string& file) {
  silence_errors();
  check(H5Fflush(file_id, H5F_SCOPE_GLOBAL), file, "flush failed");
}

Handle open_group(const std::string& file, hid_t loc, const std::string& name) {
  return check(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, file, "missing group " + name);
}

Handle create_group(const std::string& file, hid_t loc, const std::string& name) {
  Handle lcpl = check(H5Pcreate(H5P_LINK_CREATE), H5Pclose, file, "H5Pcreate");
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return check(H5Gcreate2(loc, name.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose, file,
               "cannot create group " + name);
}

void ensure_group(const std::string& file, hid_t loc, const std::string& path) {
  if (path.empty() || path == "/" || link_exists(loc, path)) return;
  const auto slash = path.find_last_of('/');
  if (slash != std::string::npos && slash > 0) ensure_group(file, loc, path.substr(0, slash));
  check(H5Gcreate2(loc, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, file,
        "cannot create group " + path);
}

std::string object_name(hid_t obj) {
  char buf[512];
  const ssize_t n = H5Iget_name(obj, buf, sizeof buf);
  return n > 0 ? std::string(buf) : std::string("?");
}

namespace {
herr_t collect_group_name(hid_t loc, const char* name, const H5L_info_t*, void* data) {
  H5O_info_t info;
  if (H5Oget_info_by_name(loc, name, &info, H5P_DEFAULT) >= 0 && info.type == H5O_TYPE_GROUP)
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> child_groups(const std::string& file, hid_t loc, const std::string& name) {
  Handle g = open_group(file, loc, name);
  std::vector<std::string> names;
  hsize_t idx = 0;
  check(H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_group_name, &names), file,
        "cannot list group " + name);
  return names;
}

void hard_link(const std::string& file, hid_t loc, const std::string& target, const std::string& link_name) {
  Handle lcpl = check(H5Pcreate(H5P_LINK_CREATE), H5Pclose, file, "H5Pcreate");
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  check(H5Lcreate_hard(loc, target.c_str(), loc, link_name.c_str(), lcpl.get(), H5P_DEFAULT), file,
        "cannot link " + link_name + " to " + target);
}

ObjectKind object_kind(hid_t loc, const std::string& name) {
  if (!link_exists(loc, name)) return ObjectKind::kMissing;
  H5O_info_t info;
  if (H5Oget_info_by_name(loc, name.c_str(), &info, H5P_DEFAULT) < 0) return ObjectKind::kMissing;
  if (info.type == H5O_TYPE_GROUP) return ObjectKind::kGroup;
  if (info.type == H5O_TYPE_DATASET) return ObjectKind::kDataset;
  return ObjectKind::kOther;
}

bool same_object(hid_t loc, const std::string& a, const std::string& b) {
  if (!link_exists(loc, a) || !link_exists(loc, b)) return false;
  H5O_info_t ia, ib;
  if (H5Oget_info_by_name(loc, a.c_str(), &ia, H5P_DEFAULT) < 0 ||
      H5Oget_info_by_name(loc, b.c_str(), &ib, H5P_DEFAULT) < 0)
    return false;
  return ia.fileno == ib.fileno && ia.addr == ib.addr;
}

// ------------------------------------------------------------------ attributes
bool attribute_exists(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

namespace {
void delete_attribute_if_exists(hid_t obj, const std::string& name) {
  if (attribute_exists(obj, name)) H5Adelete(obj, name.c_str());
}
Handle open_attribute(const std::string& file, hid_t obj, const std::string& name) {
  return check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, file,
               "missing attribute " + object_name(obj) + "/" + name);
}
Handle create_attribute(const std::string& file, hid_t obj, const std::string& name, hid_t type, hid_t space) {
  return check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, file,
               "cannot create attribute " + object_name(obj) + "/" + name);
}
}  // namespace

template <class T>
void write_attribute(const std::string& file, hid_t obj, const std::string& name, std::span<const T> values) {
  delete_attribute_if_exists(obj, name);
  const hsize_t dims[1] = {values.size()};
  Handle space = check(values.empty() ? H5Screate(H5S_NULL) : H5Screate_simple(1, dims, nullptr), H5Sclose, file,
                       "H5Screate");
  Handle attr = create_attribute(file, obj, name, native_type<T>(), space.get());
  if (!values.empty())
    check(H5Awrite(attr.get(), native_type<T>(), values.data()), file, "cannot write attribute " + name);
}

template <class T>
void write_scalar_attribute(const std::string& file, hid_t obj, const std::string& name, T value) {
  delete_attribute_if_exists(obj, name);
  Handle space = check(H5Screate(H5S_SCALAR), H5Sclose, file, "H5Screate");
  Handle attr = create_attribute(file, obj, name, native_type<T>(), space.get());
  check(H5Awrite(attr.get(), native_type<T>(), &value), file, "cannot write attribute " + name);
}

namespace {
void write_strings(const std::string& file, hid_t obj, const std::string& name, const std::vector<std::string>& values,
                   bool scalar, StringLayout layout) {
  delete_attribute_if_exists(obj, name);
  std::size_t width = 1;
  for (const auto& s : values)
    width = std::max(width, layout == StringLayout::kNullTerminated ? s.size() + 1 : s.size());
  Handle type = check(H5Tcopy(H5T_C_S1), H5Tclose, file, "H5Tcopy");
  H5Tset_size(type.get(), width);
  if (layout == StringLayout::kNullTerminated) {
    H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  } else {
    H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
  }
  const hsize_t dims[1] = {values.size()};
  Handle space = check(scalar ? H5Screate(H5S_SCALAR)
                              : (values.empty() ? H5Screate(H5S_NULL) : H5Screate_simple(1, dims, nullptr)),
                       H5Sclose, file, "H5Screate");
  Handle attr = create_attribute(file, obj, name, type.get(), space.get());
  if (values.empty()) return;
  std::vector<char> buffer(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i)
    std::memcpy(&buffer[i * width], values[i].data(), std::min(width, values[i].size()));
  check(H5Awrite(attr.get(), type.get(), buffer.data()), file, "cannot write attribute " + name);
}
}  // namespace

void write_string_attribute(const std::string& file, hid_t obj, const std::string& name, const std::string& value,
                            StringLayout layout) {
  write_strings(file, obj, name, {value}, true, layout);
}

void write_string_list_attribute(const std::string& file, hid_t obj, const std::string& name,
                                 const std::vector<std::string>& values) {
  write_strings(file, obj, name, values, false, StringLayout::kNullTerminated);
}

template <class T>
std::vector<T> read_attribute(const std::string& file, hid_t obj, const std::string& name) {
  Handle attr = open_attribute(file, obj, name);
  Handle space = check(H5Aget_space(attr.get()), H5Sclose, file, "H5Aget_space");
  hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) n = 0;
  std::vector<T> out(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (!out.empty()) check(H5Aread(attr.get(), native_type<T>(), out.data()), file, "cannot read attribute " + name);
  return out;
}

template <class T>
T read_scalar_attribute(const std::string& file, hid_t obj, const std::string& name) {
  const auto v = read_attribute<T>(file, obj, name);
  if (v.size() != 1) fail(file, "attribute " + object_name(obj) + "/" + name + " is not a single value");
  return v[0];
}

namespace {
// The strings of an open string attribute (fixed or variable length); empty for a null space.
bool read_strings(hid_t attr, std::vector<std::string>* out) {
  Handle type(H5Aget_type(attr), H5Tclose);
  Handle space(H5Aget_space(attr), H5Sclose);
  if (!type.valid() || !space.valid() || H5Tget_class(type.get()) != H5T_STRING) return false;
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) return true;
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) return false;
  if (H5Tis_variable_str(type.get()) > 0) {
    std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    if (H5Aread(attr, mem.get(), ptrs.data()) < 0) return false;
    for (char* p : ptrs) out->emplace_back(p ? p : "");
    H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, ptrs.data());
    return true;
  }
  const std::size_t width = H5Tget_size(type.get());
  std::vector<char> buffer(width * static_cast<std::size_t>(n) + 1, '\0');
  if (H5Aread(attr, type.get(), buffer.data()) < 0) return false;
  for (hssize_t i = 0; i < n; ++i) {
    const char* s = &buffer[static_cast<std::size_t>(i) * width];
    out->emplace_back(s, strnlen(s, width));
  }
  return true;
}
}  // namespace

std::vector<std::string> read_string_list_attribute(const std::string& file, hid_t obj, const std::string& name) {
  Handle attr = open_attribute(file, obj, name);
  std::vector<std::string> out;
  if (!read_strings(attr.get(), &out)) fail(file, "attribute " + object_name(obj) + "/" + name + " is not a readable string");
  return out;
}

std::string read_string_attribute(const std::string& file, hid_t obj, const std::string& name) {
  const auto v = read_string_list_attribute(file, obj, name);
  return v.empty() ? std::string() : v[0];
}

namespace {
herr_t collect_attribute_name(hid_t loc, const char* name, const H5A_info_t*, void* data) {
  auto* out = static_cast<AttributeNames*>(data);
  Handle a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) return 0;
  Handle t(H5Aget_type(a.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(t.get());
  if (cls == H5T_STRING) out->strings.emplace_back(name);
  else if (cls == H5T_FLOAT || cls == H5T_INTEGER) out->numbers.emplace_back(name);
  return 0;
}
}  // namespace

AttributeNames attribute_names(hid_t obj) {
  AttributeNames names;
  hsize_t idx = 0;
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attribute_name, &names);
  return names;
}

bool read_attribute_text(hid_t attr, AttributeText* out) {
  Handle type(H5Aget_type(attr), H5Tclose);
  Handle space(H5Aget_space(attr), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL || n < 1) return false;
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls == H5T_STRING) {
    std::vector<std::string> strings;
    if (!read_strings(attr, &strings) || strings.empty()) return false;
    out->text = strings[0];
    return true;
  }
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) return false;
  std::vector<double> v(static_cast<std::size_t>(n));
  if (H5Aread(attr, H5T_NATIVE_DOUBLE, v.data()) < 0) return false;
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  out->text = s.str();
  out->single_number = v.size() == 1;
  if (out->single_number) out->number = v[0];
  return true;
}

// ------------------------------------------------------------------ datasets
template <class T>
void write_dataset(const std::string& file, hid_t loc, const std::string& name, std::span<const T> values,
                   std::vector<hsize_t> dims, bool empty_is_null) {
  if (dims.empty()) dims = {values.size()};
  Handle space = check(values.empty() && empty_is_null
                           ? H5Screate(H5S_NULL)
                           : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                       H5Sclose, file, "H5Screate");
  Handle set = check(H5Dcreate2(loc, name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Dclose, file, "cannot create dataset " + name);
  if (!values.empty())
    check(H5Dwrite(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), file,
          "cannot write dataset " + name);
}

template <class T>
void write_scalar_dataset(const std::string& file, hid_t loc, const std::string& name, T value) {
  Handle space = check(H5Screate(H5S_SCALAR), H5Sclose, file, "H5Screate");
  Handle set = check(H5Dcreate2(loc, name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Dclose, file, "cannot create dataset " + name);
  check(H5Dwrite(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), file,
        "cannot write dataset " + name);
}

namespace {
// A count kept in a double (crafted shapes may overflow hsize_t): whole digits while exact.
std::string count_text(double x) {
  if (x < 9e15) return std::to_string(static_cast<std::uint64_t>(x));
  std::ostringstream os;
  os << x;
  return os.str();
}
}  // namespace

void require_stored(const std::string& file, hid_t set, const std::string& name, hsize_t rows) {
  Handle dcpl = check(H5Dget_create_plist(set), H5Pclose, file, "H5Dget_create_plist");
  const H5D_layout_t layout = H5Pget_layout(dcpl.get());
  if (layout == H5D_VIRTUAL || H5Pget_external_count(dcpl.get()) > 0)
    fail(file, name + " keeps its values outside the file (external storage or a virtual dataset): not read");
  Handle space = check(H5Dget_space(set), H5Sclose, file, "H5Dget_space");
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL) return;
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(file, "cannot read the shape of " + name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) {
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    dims[0] = std::min(dims[0], rows);
  }
  double claimed = 1;  // in double: a crafted shape may overflow hsize_t
  for (hsize_t d : dims) claimed *= static_cast<double>(d);
  if (claimed == 0) return;
  if (layout == H5D_COMPACT) return;  // the values are in the object header
  if (layout == H5D_CONTIGUOUS) {
    H5D_space_status_t status = H5D_SPACE_STATUS_ERROR;
    if (H5Dget_space_status(set, &status) < 0 || status != H5D_SPACE_STATUS_ALLOCATED)
      fail(file, name + " claims " + count_text(claimed) + " values but stores none");
    return;
  }
  if (layout != H5D_CHUNKED) fail(file, name + " has a storage layout rodflow does not read");
  std::vector<hsize_t> chunk(static_cast<std::size_t>(rank));
  if (H5Pget_chunk(dcpl.get(), rank, chunk.data()) != rank) fail(file, "cannot read the chunk shape of " + name);
  double needed = 1;
  for (int i = 0; i < rank; ++i) needed *= std::ceil(static_cast<double>(dims[i]) / static_cast<double>(std::max<hsize_t>(chunk[i], 1)));
  hsize_t stored = 0;  // every allocated chunk (the whole dataspace is selected; H5S_ALL is refused by 1.10)
  check(H5Dget_num_chunks(set, space.get(), &stored), file, "cannot count the chunks of " + name);
  if (static_cast<double>(stored) < needed)
    fail(file, name + " claims " + count_text(claimed) + " values in " + count_text(needed) + " chunks but stores " +
                   std::to_string(stored));
}

template <class T>
std::vector<T> read_dataset(const std::string& file, hid_t loc, const std::string& name) {
  Handle set = check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, file, "missing dataset " + name);
  require_stored(file, set.get(), object_name(set.get()), std::numeric_limits<hsize_t>::max());
  Handle space = check(H5Dget_space(set.get()), H5Sclose, file, "H5Dget_space");
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<T> out(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (out.empty()) return out;
  Handle type = check(H5Dget_type(set.get()), H5Tclose, file, "H5Dget_type");
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls == H5T_ENUM) {
    // HDF5 converts no enum to a number: read the stored integers, convert from the base type.
    Handle base = check(H5Tget_super(type.get()), H5Tclose, file, "H5Tget_super");
    const std::size_t width = std::max(H5Tget_size(type.get()), sizeof(T));
    std::vector<unsigned char> buffer(width * out.size());
    check(H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()), file,
          "cannot read dataset " + name);
    check(H5Tconvert(base.get(), native_type<T>(), out.size(), buffer.data(), nullptr, H5P_DEFAULT), file,
          "cannot convert dataset " + name);
    std::memcpy(out.data(), buffer.data(), out.size() * sizeof(T));
    return out;
  }
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) fail(file, "dataset " + name + " is not numeric");
  check(H5Dread(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), file,
        "cannot read dataset " + name);
  return out;
}

ElementType dataset_element_type(const std::string& file, hid_t loc, const std::string& name) {
  Handle set = check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, file, "missing dataset " + name);
  Handle type = check(H5Dget_type(set.get()), H5Tclose, file, "H5Dget_type");
  return {H5Tget_class(type.get()), H5Tget_size(type.get())};
}

std::vector<hsize_t> dataset_dims(const std::string& file, hid_t loc, const std::string& name) {
  Handle set = check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, file, "missing dataset " + name);
  Handle space = check(H5Dget_space(set.get()), H5Sclose, file, "H5Dget_space");
  if (H5Sget_simple_extent_type(space.get()) != H5S_SIMPLE) return {};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

// ------------------------------------------------------------------ extendible datasets
ExtendibleDataset ExtendibleDataset::create(const std::string& file, hid_t loc, const std::string& name, hid_t type,
                                            std::vector<hsize_t> row_dims, int gzip) {
  ExtendibleDataset d;
  d.file_ = file;
  d.type_ = type;
  d.row_dims_ = row_dims;
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{row_dims.empty() ? 256u : 1u};
  for (hsize_t n : row_dims) {
    dims.push_back(n);
    maxdims.push_back(n);
    chunk.push_back(std::max<hsize_t>(n, 1));
  }
  Handle space = check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()), H5Sclose, file,
                       "H5Screate");
  Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, file, "H5Pcreate");
  H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
  if (gzip > 0 && !row_dims.empty()) {
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), static_cast<unsigned>(gzip));
  }
  d.set_ = check(H5Dcreate2(loc, name.c_str(), type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose, file,
                 "cannot create dataset " + name);
  return d;
}

ExtendibleDataset ExtendibleDataset::open(const std::string& file, hid_t loc, const std::string& name, hid_t type) {
  ExtendibleDataset d;
  d.file_ = file;
  d.type_ = type;
  d.set_ = check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, file, "missing " + object_name(loc) + "/" + name);
  Handle space = check(H5Dget_space(d.set_.get()), H5Sclose, file, "H5Dget_space");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1) fail(file, object_name(loc) + "/" + name + " is not a time series");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  d.row_dims_.assign(dims.begin() + 1, dims.end());
  d.rows_ = dims[0];
  require_stored(file, d.set_.get(), d.name(), 0);  // refuses values kept outside the file
  return d;
}

std::size_t ExtendibleDataset::row_values() const {
  std::size_t n = 1;
  for (hsize_t d : row_dims_) n *= d;
  return n;
}

void ExtendibleDataset::write_row(hsize_t index, const void* data) {
  silence_errors();  // rows may be written by another thread than the one that opened the file
  std::vector<hsize_t> dims{index + 1}, start{index}, count{1};
  for (hsize_t d : row_dims_) {
    dims.push_back(d);
    start.push_back(0);
    count.push_back(d);
  }
  check(H5Dset_extent(set_.get(), dims.data()), file_, "cannot extend dataset");
  rows_ = index + 1;
  if (row_values() == 0) return;
  Handle file_space = check(H5Dget_space(set_.get()), H5Sclose, file_, "H5Dget_space");
  H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Handle mem = check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose, file_,
                     "H5Screate");
  check(H5Dwrite(set_.get(), type_, mem.get(), file_space.get(), H5P_DEFAULT, data), file_, "cannot write frame");
}

void ExtendibleDataset::write_packed_row(hsize_t index, const std::vector<unsigned char>& chunk) {
  silence_errors();
  std::vector<hsize_t> dims{index + 1}, offset{index};
  for (hsize_t d : row_dims_) {
    dims.push_back(d);
    offset.push_back(0);
  }
  check(H5Dset_extent(set_.get(), dims.data()), file_, "cannot extend dataset");
  rows_ = index + 1;
  check(H5Dwrite_chunk(set_.get(), H5P_DEFAULT, 0, offset.data(), chunk.size(), chunk.data()), file_,
        "cannot write frame");
}

std::string ExtendibleDataset::name() const { return object_name(set_.get()); }

void ExtendibleDataset::read_row(hsize_t index, void* data) const {
  silence_errors();
  if (index >= rows_)
    fail(file_, "frame " + std::to_string(index) + " is beyond the " + std::to_string(rows_) + " rows of " + name());
  if (row_values() == 0) return;
  std::vector<hsize_t> start{index}, count{1};
  for (hsize_t d : row_dims_) {
    start.push_back(0);
    count.push_back(d);
  }
  Handle file_space = check(H5Dget_space(set_.get()), H5Sclose, file_, "H5Dget_space");
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), file_,
        "cannot select frame " + std::to_string(index) + " of " + name());
  Handle mem = check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose, file_,
                     "H5Screate");
  check(H5Dread(set_.get(), type_, mem.get(), file_space.get(), H5P_DEFAULT, data), file_,
        "cannot read frame " + std::to_string(index));
}

template <class T>
std::vector<T> ExtendibleDataset::read_first(std::size_t rows) const {
  if (!row_dims_.empty()) fail(file_, name() + " is not one value per frame");
  if (rows > rows_) fail(file_, name() + " holds " + std::to_string(rows_) + " frames, not " + std::to_string(rows));
  if (rows == 0) return {};
  require_stored(file_, set_.get(), name(), rows);
  std::vector<T> out(rows);
  hsize_t start[1] = {0}, count[1] = {rows};
  Handle file_space = check(H5Dget_space(set_.get()), H5Sclose, file_, "H5Dget_space");
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), file_,
        "cannot select the first " + std::to_string(rows) + " frames of " + name());
  Handle mem = check(H5Screate_simple(1, count, nullptr), H5Sclose, file_, "H5Screate");
  check(H5Dread(set_.get(), native_type<T>(), mem.get(), file_space.get(), H5P_DEFAULT, out.data()), file_,
        "cannot read " + object_name(set_.get()));
  return out;
}

// ------------------------------------------------------------------ instantiations
#define RODFLOW_HDF5_TYPED(T)                                                                                   \
  template void write_attribute<T>(const std::string&, hid_t, const std::string&, std::span<const T>);          \
  template void write_scalar_attribute<T>(const std::string&, hid_t, const std::string&, T);                    \
  template std::vector<T> read_attribute<T>(const std::string&, hid_t, const std::string&);                     \
  template T read_scalar_attribute<T>(const std::string&, hid_t, const std::string&);                           \
  template void write_dataset<T>(const std::string&, hid_t, const std::string&, std::span<const T>,             \
                                 std::vector<hsize_t>, bool);                                                   \
  template void write_scalar_dataset<T>(const std::string&, hid_t, const std::string&, T);                      \
  template std::vector<T> read_dataset<T>(const std::string&, hid_t, const std::string&);                       \
  template std::vector<T> ExtendibleDataset::read_first<T>(std::size_t) const;
RODFLOW_HDF5_TYPED(double)
RODFLOW_HDF5_TYPED(std::int32_t)
RODFLOW_HDF5_TYPED(std::int64_t)
RODFLOW_HDF5_TYPED(std::uint64_t)
RODFLOW_HDF5_TYPED(std::uint8_t)
#undef RODFLOW_HDF5_TYPED

}  // namespace rodflow::hdf5
