// Checkpoint files: HDF5 writer and reader of a Run's state (see checkpoint.h).
#include "minimal_dem/checkpoint.h"

#include <hdf5.h>

#include <array>
#include <cstring>
#include <type_traits>
#include <vector>

#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_handle.h"
#include "rodflow/common/sha256.h"
#include "rodflow/version.h"

namespace rodflow::dem {
namespace {

constexpr const char* kFormat = "rodflow-checkpoint";

using Id = hdf5::Handle;

// Element types: the scalar each is made of and how many.
template <class T>
struct Elem;
template <>
struct Elem<double> {
  using S = double;
  static constexpr int n = 1;
  static hid_t type() { return H5T_NATIVE_DOUBLE; }
};
template <>
struct Elem<int> {
  using S = int;
  static constexpr int n = 1;
  static hid_t type() { return H5T_NATIVE_INT; }
};
template <>
struct Elem<std::int64_t> {
  using S = std::int64_t;
  static constexpr int n = 1;
  static hid_t type() { return H5T_NATIVE_INT64; }
};
template <>
struct Elem<unsigned char> {
  using S = unsigned char;
  static constexpr int n = 1;
  static hid_t type() { return H5T_NATIVE_UCHAR; }
};
template <>
struct Elem<Vec3> : Elem<double> {
  static constexpr int n = 3;
};
template <>
struct Elem<Quat> : Elem<double> {
  static constexpr int n = 4;
};
template <>
struct Elem<std::array<int, 3>> : Elem<int> {
  static constexpr int n = 3;
};
static_assert(sizeof(Vec3) == 3 * sizeof(double) && sizeof(Quat) == 4 * sizeof(double) &&
              sizeof(std::array<int, 3>) == 3 * sizeof(int));

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

// Bytes of a value, for the state hash.
template <class T>
void append_bytes(std::string& out, const std::string& name, const T* data, std::size_t count) {
  out += name;
  out.push_back('\0');
  const std::uint64_t n = count;
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  if (count) out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

class Writer {
 public:
  Writer(hid_t file, std::string where) : file_(file), where_(std::move(where)) {}
  // Writes one member as /group/name; hashes it unless told not to.
  template <class T>
  void put(const std::string& group, const std::string& name, const T& value, bool hashed = true) {
    if constexpr (IsVector<T>::value) {
      write(group, name, value.data(), value.size(), hashed);
    } else if constexpr (std::is_same_v<T, std::string>) {
      write(group, name, reinterpret_cast<const unsigned char*>(value.data()), value.size(), hashed);
    } else {
      write(group, name, &value, 1, hashed);
    }
  }
  const std::string& hashed_bytes() const { return bytes_; }

 private:
  template <class T>
  void write(const std::string& group, const std::string& name, const T* data, std::size_t count, bool hashed) {
    using E = Elem<T>;
    const std::string path = group + "/" + name;
    const hsize_t dims[1] = {static_cast<hsize_t>(count) * E::n};
    Id space(count ? H5Screate_simple(1, dims, nullptr) : H5Screate(H5S_NULL), H5Sclose);
    Id lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    if (!space.valid() || !lcpl.valid()) fail(path, "cannot create a dataspace");
    H5Pset_create_intermediate_group(lcpl.get(), 1);
    Id set(H5Dcreate2(file_, path.c_str(), E::type(), space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail(path, "cannot create the dataset");
    if (count && H5Dwrite(set.get(), E::type(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) fail(path, "write failed");
    const int components = E::n;
    Id aspace(H5Screate(H5S_SCALAR), H5Sclose);
    Id attr(H5Acreate2(set.get(), "components", H5T_NATIVE_INT, aspace.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_INT, &components) < 0) fail(path, "cannot write its attribute");
    if (hashed) append_bytes(bytes_, path, data, count);
  }
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw DataError(where_ + ": " + path + ": " + what);
  }
  hid_t file_;
  std::string where_;
  std::string bytes_;
};

class Reader {
 public:
  Reader(hid_t file, std::string where) : file_(file), where_(std::move(where)) {}
  template <class T>
  void get(const std::string& group, const std::string& name, T& value, bool hashed = true) {
    if constexpr (IsVector<T>::value) {
      read(group, name, value, hashed);
    } else if constexpr (std::is_same_v<T, std::string>) {
      std::vector<unsigned char> bytes;
      read(group, name, bytes, hashed);
      value.assign(bytes.begin(), bytes.end());
    } else {
      std::vector<T> one;
      read(group, name, one, hashed);
      if (one.size() != 1) fail(group + "/" + name, "expected one value, found " + std::to_string(one.size()));
      value = one[0];
    }
  }
  const std::string& hashed_bytes() const { return bytes_; }

 private:
  template <class T>
  void read(const std::string& group, const std::string& name, std::vector<T>& out, bool hashed) {
    using E = Elem<T>;
    const std::string path = group + "/" + name;
    if ((!group.empty() && H5Lexists(file_, group.c_str(), H5P_DEFAULT) <= 0) ||
        H5Lexists(file_, path.c_str(), H5P_DEFAULT) <= 0)
      fail(path, "missing (not written by this version of rodflow?)");
    Id set(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail(path, "cannot open the dataset");
    Id type(H5Dget_type(set.get()), H5Tclose);
    if (!type.valid() || H5Tget_class(type.get()) != H5Tget_class(E::type()) || H5Tget_size(type.get()) != sizeof(typename E::S))
      fail(path, "unexpected element type");
    int components = 0;
    Id attr(H5Aopen(set.get(), "components", H5P_DEFAULT), H5Aclose);
    if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_INT, &components) < 0 || components != E::n)
      fail(path, "unexpected number of components");
    Id space(H5Dget_space(set.get()), H5Sclose);
    if (!space.valid()) fail(path, "cannot read the dataspace");
    hsize_t values = 0;
    if (H5Sget_simple_extent_type(space.get()) == H5S_SIMPLE) {
      if (H5Sget_simple_extent_ndims(space.get()) != 1) fail(path, "not one-dimensional");
      H5Sget_simple_extent_dims(space.get(), &values, nullptr);
    }
    if (values % E::n != 0) fail(path, "length is not a multiple of " + std::to_string(E::n));
    out.resize(values / E::n);
    if (values && H5Dread(set.get(), E::type(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      fail(path, "read failed (damaged file?)");
    if (hashed) append_bytes(bytes_, path, out.data(), out.size());
  }
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw DataError(where_ + ": " + path + ": " + what);
  }
  hid_t file_;
  std::string where_;
  std::string bytes_;
};

// The /run values and the /system members, in a fixed order, through one accessor.
template <class Io, class C>
void members(Io& io, C& c) {
  io.get_or_put("/run", "frames_written", c.frames_written);
  io.get_or_put("/run", "initial_energy", c.initial_energy);
  io.get_or_put("/run", "next_change", c.run.next_change);
  io.get_or_put("/run", "stage", c.run.stage);
  io.get_or_put("/run", "settle_ke", c.run.settle_ke);
  c.run.system.visit([&](const char* name, auto& member) { io.get_or_put("/system", name, member); });
}

struct PutAll {
  Writer& w;
  template <class T>
  void get_or_put(const std::string& group, const std::string& name, const T& v) {
    w.put(group, name, v);
  }
};
struct GetAll {
  Reader& r;
  template <class T>
  void get_or_put(const std::string& group, const std::string& name, T& v) {
    r.get(group, name, v);
  }
};

void write_root_attr(hid_t file, const std::string& where, const char* name, int value) {
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id attr(H5Acreate2(file, name, H5T_NATIVE_INT, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_INT, &value) < 0)
    throw DataError(where + ": cannot write attribute " + name);
}

void write_root_attr(hid_t file, const std::string& where, const char* name, const std::string& value) {
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id attr(H5Acreate2(file, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), value.c_str()) < 0)
    throw DataError(where + ": cannot write attribute " + name);
}

bool read_root_attr(hid_t file, const char* name, std::string& value) {
  if (H5Aexists(file, name) <= 0) return false;
  Id attr(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
  Id type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0) return false;
  std::vector<char> buf(H5Tget_size(type.get()) + 1, '\0');
  if (H5Aread(attr.get(), type.get(), buf.data()) < 0) return false;
  value = buf.data();
  return true;
}

bool read_root_attr(hid_t file, const char* name, int& value) {
  if (H5Aexists(file, name) <= 0) return false;
  Id attr(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
  return attr.valid() && H5Aread(attr.get(), H5T_NATIVE_INT, &value) >= 0;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) {
  hdf5::silence_errors();
  const std::string where = path.string();
  AtomicOutput out(path);
  {
    Id file(H5Fcreate(out.temporary_path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.valid()) throw DataError(where + ": cannot create the checkpoint file");
    write_root_attr(file.get(), where, "format", std::string(kFormat));
    write_root_attr(file.get(), where, "version", kCheckpointVersion);
    write_root_attr(file.get(), where, "code_version", std::string("rodflow ") + kVersion);
    Writer w(file.get(), where);
    w.put("/scene", "toml", c.scene_toml, false);
    w.put("/scene", "sha256", c.scene_sha256, false);
    PutAll io{w};
    members(io, c);
    w.put("", "state_sha256", sha256_hex(w.hashed_bytes()), false);
    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) throw DataError(where + ": flush failed");
  }
  out.commit();
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  hdf5::silence_errors();
  const std::string where = path.string();
  if (!std::filesystem::exists(path)) throw DataError(where + ": no such checkpoint file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw DataError(where + ": not a checkpoint (not an HDF5 file, or damaged)");
  Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw DataError(where + ": cannot open the checkpoint (damaged file?)");
  std::string format;
  int version = -1;
  if (!read_root_attr(file.get(), "format", format) || format != kFormat)
    throw DataError(where + ": not a rodflow checkpoint (no format = \"" + std::string(kFormat) + "\" attribute)");
  if (!read_root_attr(file.get(), "version", version))
    throw DataError(where + ": rodflow checkpoint without a version attribute");
  if (version != kCheckpointVersion)
    throw DataError(where + ": checkpoint format version " + std::to_string(version) +
                    " is not supported (this rodflow reads version " + std::to_string(kCheckpointVersion) + ")");
  Checkpoint c;
  Reader r(file.get(), where);
  r.get("/scene", "toml", c.scene_toml, false);
  r.get("/scene", "sha256", c.scene_sha256, false);
  GetAll io{r};
  members(io, c);
  std::string stored;
  r.get("", "state_sha256", stored, false);
  if (stored != sha256_hex(r.hashed_bytes()))
    throw DataError(where + ": checkpoint damaged (the state does not match its SHA-256)");
  if (sha256_hex(c.scene_toml) != c.scene_sha256)
    throw DataError(where + ": checkpoint damaged (the scene text does not match its SHA-256)");
  return c;
}

}  // namespace rodflow::dem
