// Checkpoint files: HDF5 writer and reader of a Run's state (see checkpoint.h).
#include "minimal_dem/checkpoint.h"

#include <hdf5.h>

#include <array>
#include <cstring>
#include <span>
#include <type_traits>
#include <vector>

#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_io.h"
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

// Dataset and attribute names of the checkpoint (checkpoint.h).
constexpr const char* kSceneGroup = "/scene";
constexpr const char* kRunGroup = "/run";
constexpr const char* kSystemGroup = "/system";
constexpr const char* kSceneToml = "toml";
constexpr const char* kSceneSha256 = "sha256";
constexpr const char* kStateSha256 = "state_sha256";
constexpr const char* kComponents = "components";
constexpr const char* kFormatAttribute = "format";
constexpr const char* kVersionAttribute = "version";
constexpr const char* kCodeVersionAttribute = "code_version";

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
    using S = typename E::S;
    const std::string path = group + "/" + name;
    hdf5::ensure_group(where_, file_, group);
    const std::span<const S> values(reinterpret_cast<const S*>(data), count * E::n);
    hdf5::write_dataset<S>(where_, file_, path, values, {}, /*empty_is_null=*/true);
    Id set = hdf5::check(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), H5Dclose, where_, "cannot open " + path);
    hdf5::write_scalar_attribute<std::int32_t>(where_, set.get(), kComponents, E::n);
    if (hashed) append_bytes(bytes_, path, data, count);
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
    using S = typename E::S;
    const std::string path = group + "/" + name;
    if (!hdf5::link_exists(file_, path)) fail(path, "missing (not written by this version of rodflow?)");
    std::vector<S> values;
    try {
      const hdf5::ElementType type = hdf5::dataset_element_type(where_, file_, path);
      if (type.type_class != H5Tget_class(E::type()) || type.size != sizeof(S)) fail(path, "unexpected element type");
      Id set = hdf5::check(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), H5Dclose, where_, path);
      if (!hdf5::attribute_exists(set.get(), kComponents) ||
          hdf5::read_scalar_attribute<std::int32_t>(where_, set.get(), kComponents) != E::n)
        fail(path, "unexpected number of components");
      if (hdf5::dataset_dims(where_, file_, path).size() > 1) fail(path, "not one-dimensional");
      values = hdf5::read_dataset<S>(where_, file_, path);
    } catch (const DataError& e) {
      if (std::string(e.what()).rfind(where_ + ": " + path + ": ", 0) == 0) throw;
      fail(path, "read failed (damaged file?)");
    }
    if (values.size() % E::n != 0) fail(path, "length is not a multiple of " + std::to_string(E::n));
    out.resize(values.size() / E::n);
    if (!values.empty()) std::memcpy(static_cast<void*>(out.data()), values.data(), values.size() * sizeof(S));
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
  io.get_or_put(kRunGroup, "frames_written", c.frames_written);
  io.get_or_put(kRunGroup, "initial_energy", c.initial_energy);
  io.get_or_put(kRunGroup, "next_change", c.run.next_change);
  io.get_or_put(kRunGroup, "stage", c.run.stage);
  io.get_or_put(kRunGroup, "settle_ke", c.run.settle_ke);
  c.run.system.visit([&](const char* name, auto& member) { io.get_or_put(kSystemGroup, name, member); });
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

bool read_root_attr(const std::string& where, hid_t file, const char* name, std::string& value) {
  if (!hdf5::attribute_exists(file, name)) return false;
  try {
    value = hdf5::read_string_attribute(where, file, name);
    return true;
  } catch (const DataError&) {
    return false;
  }
}

bool read_root_attr(const std::string& where, hid_t file, const char* name, int& value) {
  if (!hdf5::attribute_exists(file, name)) return false;
  try {
    value = hdf5::read_scalar_attribute<std::int32_t>(where, file, name);
    return true;
  } catch (const DataError&) {
    return false;
  }
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) {
  const std::string where = path.string();
  AtomicOutput out(path);
  {
    Id file = hdf5::create_file(out.temporary_path(), where);
    hdf5::write_string_attribute(where, file.get(), kFormatAttribute, kFormat);
    hdf5::write_scalar_attribute<std::int32_t>(where, file.get(), kVersionAttribute, kCheckpointVersion);
    hdf5::write_string_attribute(where, file.get(), kCodeVersionAttribute, std::string("rodflow ") + kVersion);
    Writer w(file.get(), where);
    w.put(kSceneGroup, kSceneToml, c.scene_toml, false);
    w.put(kSceneGroup, kSceneSha256, c.scene_sha256, false);
    PutAll io{w};
    members(io, c);
    w.put("", kStateSha256, sha256_hex(w.hashed_bytes()), false);
    hdf5::flush(file.get(), where);
  }
  out.commit();
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  hdf5::silence_errors();  // this thread's HDF5 error printing (the file is opened directly below)
  const std::string where = path.string();
  if (!std::filesystem::exists(path)) throw DataError(where + ": no such checkpoint file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw DataError(where + ": not a checkpoint (not an HDF5 file, or damaged)");
  Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) hdf5::fail(where, "cannot open the checkpoint (damaged file?)");
  std::string format;
  int version = -1;
  if (!read_root_attr(where, file.get(), kFormatAttribute, format) || format != kFormat)
    throw DataError(where + ": not a rodflow checkpoint (no format = \"" + std::string(kFormat) + "\" attribute)");
  if (!read_root_attr(where, file.get(), kVersionAttribute, version))
    throw DataError(where + ": rodflow checkpoint without a version attribute");
  if (version != kCheckpointVersion)
    throw DataError(where + ": checkpoint format version " + std::to_string(version) +
                    " is not supported (this rodflow reads version " + std::to_string(kCheckpointVersion) + ")");
  Checkpoint c;
  Reader r(file.get(), where);
  r.get(kSceneGroup, kSceneToml, c.scene_toml, false);
  r.get(kSceneGroup, kSceneSha256, c.scene_sha256, false);
  GetAll io{r};
  members(io, c);
  std::string stored;
  r.get("", kStateSha256, stored, false);
  if (stored != sha256_hex(r.hashed_bytes()))
    throw DataError(where + ": checkpoint damaged (the state does not match its SHA-256)");
  if (sha256_hex(c.scene_toml) != c.scene_sha256)
    throw DataError(where + ": checkpoint damaged (the scene text does not match its SHA-256)");
  return c;
}

}  // namespace rodflow::dem
