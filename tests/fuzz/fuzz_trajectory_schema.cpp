// Fuzz target: the trajectory reader (schema/h5md_file.h) on schema-shaped files. The input does
// not hold the file's bytes (fuzz_trajectory_bytes does, and mostly exercises libhdf5's own
// decoders): it is a stream of decisions (Choices) with which this target writes, through the
// HDF5 API, a file of the layout of docs/trajectory-schema.md, each group, dataset and attribute
// either as the writer makes it or with one deviation: missing, another type (other integer and
// float widths and byte orders, strings, enums, compounds, opaque), another shape (scalar, null,
// another rank, a count off by one), odd values (NaN, inf, huge, negative; odd strings, empty
// or with a '/'), a huge claimed size with nothing stored, another kind of object (a group for a
// dataset and back, values kept in another file), a soft or hard link elsewhere, or extra
// objects. All zeros (the default past the input's end) is the valid file. The reader then
// reads its header and up to three frames: any input must end in a rodflow::Error or frames.
#include <hdf5.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "fuzz_input.h"
#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_handle.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/schema/h5md_layout.h"

namespace {

using rodflow::fuzz::Choices;
using rodflow::hdf5::Handle;
namespace layout = rodflow::schema::h5md;

enum class Deviation { kNone, kMissing, kType, kShape, kValue, kHuge, kKind, kLink, kExtra };

// Half of the byte values leave the object as the writer makes it.
Deviation deviation(Choices& c) {
  static constexpr Deviation kAll[] = {Deviation::kMissing, Deviation::kType, Deviation::kShape, Deviation::kValue,
                                       Deviation::kHuge,    Deviation::kKind, Deviation::kLink,  Deviation::kExtra};
  const std::uint8_t b = c.byte();
  return b < 128 ? Deviation::kNone : kAll[(b - 128) % std::size(kAll)];
}

double odd_number(Choices& c) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static const double kTable[] = {std::numeric_limits<double>::quiet_NaN(), kInf, -kInf, -1.0, 0.0, -0.0, 1e308, -1e308,
                                  4.9e-324, 2147483648.0, -2147483649.0, 9.3e18, -9.3e18, 1e6, 0.5, 3.0, 7.0};
  const std::size_t i = c.byte();
  if (i < std::size(kTable)) return kTable[i];
  return std::bit_cast<double>(c.word());  // any bit pattern
}

std::string odd_string(Choices& c) {
  static const std::string kTable[] = {"",       ".",    "/",        "..",      "a/b",        "periodic",
                                       "none",   "bottom", "position", "toml",  "number_keys", "\xff\xfe\x80",
                                       std::string("nul\0inside", 10), std::string(3000, 'x'), " ", "0"};
  return kTable[c.below(std::size(kTable))];
}

// Integers written from doubles without undefined conversions.
std::int64_t to_int64(double x) {
  if (std::isnan(x)) return 0;
  if (x >= 9.2e18) return std::numeric_limits<std::int64_t>::max();
  if (x <= -9.2e18) return std::numeric_limits<std::int64_t>::min();
  return static_cast<std::int64_t>(x);
}

// A dataspace: simple with dims, scalar, or null.
struct Shape {
  enum Kind { kSimple, kScalar, kNull } kind = kSimple;
  std::vector<hsize_t> dims;
  std::size_t count() const {
    if (kind == kNull) return 0;
    std::size_t n = 1;
    for (hsize_t d : dims) n *= static_cast<std::size_t>(d);
    return n;
  }
};

Shape simple(std::vector<hsize_t> dims) { return {Shape::kSimple, std::move(dims)}; }

Shape other_shape(Choices& c, Shape s) {
  switch (c.below(7)) {
    case 0: return {Shape::kScalar, {}};
    case 1: return {Shape::kNull, {}};
    case 2:  // one more or one fewer along the first axis
      if (s.dims.empty()) s.dims = {2};
      else if (s.dims[0] > 0 && c.byte() % 2) --s.dims[0];
      else ++s.dims[0];
      s.kind = Shape::kSimple;
      return s;
    case 3:  // one more axis
      s.dims.push_back(1 + c.below(3));
      s.kind = Shape::kSimple;
      return s;
    case 4:  // one fewer
      if (!s.dims.empty()) s.dims.pop_back();
      s.kind = s.dims.empty() ? Shape::kScalar : Shape::kSimple;
      return s;
    case 5:  // the last axis changed
      if (s.dims.empty()) s.dims = {0};
      else s.dims.back() = c.below(6);
      s.kind = Shape::kSimple;
      return s;
    default:  // empty
      s.dims = {0};
      s.kind = Shape::kSimple;
      return s;
  }
}

// The other element types a value may be stored as. Returned handles own copies.
Handle other_type(Choices& c) {
  const hid_t kNumeric[] = {H5T_STD_I8LE,  H5T_STD_U8LE,    H5T_STD_I16BE,   H5T_STD_U32LE, H5T_STD_I32BE,   H5T_STD_I64BE,
                            H5T_STD_U64LE, H5T_IEEE_F32LE, H5T_IEEE_F64BE, H5T_STD_B8LE,  H5T_IEEE_F64LE, H5T_STD_I64LE};
  const std::size_t k = c.below(std::size(kNumeric) + 6);
  if (k < std::size(kNumeric)) return Handle(H5Tcopy(kNumeric[k]), H5Tclose);
  switch (k - std::size(kNumeric)) {
    case 0: {  // fixed-length string
      Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(t.get(), 1 + c.below(16));
      return t;
    }
    case 1: {  // variable-length string
      Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(t.get(), H5T_VARIABLE);
      return t;
    }
    case 2: {  // an h5py-style boolean enum
      Handle t(H5Tenum_create(H5T_NATIVE_INT8), H5Tclose);
      const std::int8_t no = 0, yes = 1;
      H5Tenum_insert(t.get(), "FALSE", &no);
      H5Tenum_insert(t.get(), "TRUE", &yes);
      return t;
    }
    case 3: {  // a compound of one double
      Handle t(H5Tcreate(H5T_COMPOUND, sizeof(double)), H5Tclose);
      H5Tinsert(t.get(), "x", 0, H5T_NATIVE_DOUBLE);
      return t;
    }
    case 4: {  // an array of two doubles per element
      const hsize_t two[1] = {2};
      return Handle(H5Tarray_create2(H5T_NATIVE_DOUBLE, 1, two), H5Tclose);
    }
    default: {
      Handle t(H5Tcreate(H5T_OPAQUE, 1 + c.below(8)), H5Tclose);
      H5Tset_tag(t.get(), "fuzz");
      return t;
    }
  }
}

// Writes values (cycled over the shape's count) to an attribute or dataset of file type type:
// numbers converted by HDF5, strings as text, anything else as raw bytes.
void write_values(Choices& c, hid_t obj, bool attribute, hid_t type, std::size_t count, const std::vector<double>& values) {
  if (count == 0) return;
  auto value = [&](std::size_t i) { return values.empty() ? 0.0 : values[i % values.size()]; };
  auto write = [&](hid_t mem, const void* buf) {
    if (attribute) H5Awrite(obj, mem, buf);
    else H5Dwrite(obj, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
  };
  const H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_FLOAT || cls == H5T_INTEGER) {
    // Converted here (H5Tconvert, in place) and written in the file's type: HDF5's own
    // conversion in H5Dwrite sets up a 1 MB buffer per call.
    const std::size_t width = std::max<std::size_t>(H5Tget_size(type), 8);
    std::vector<unsigned char> buf(width * count);
    for (std::size_t i = 0; i < count; ++i) {
      if (cls == H5T_FLOAT) {
        const double x = value(i);
        std::memcpy(&buf[i * 8], &x, 8);
      } else {
        const std::int64_t x = to_int64(value(i));
        std::memcpy(&buf[i * 8], &x, 8);
      }
    }
    if (H5Tconvert(cls == H5T_FLOAT ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64, type, count, buf.data(), nullptr, H5P_DEFAULT) >= 0)
      write(type, buf.data());
  } else if (cls == H5T_STRING && H5Tis_variable_str(type) > 0) {
    std::vector<std::string> text(count);
    std::vector<const char*> ptrs(count);
    for (std::size_t i = 0; i < count; ++i) {
      text[i] = std::to_string(value(i));
      ptrs[i] = text[i].c_str();
    }
    write(type, ptrs.data());
  } else {
    const std::size_t size = H5Tget_size(type);
    std::vector<unsigned char> buf(size * count);
    for (auto& b : buf) b = c.byte();
    write(type, buf.data());
  }
}

Handle dataspace(const Shape& s, const std::vector<hsize_t>* maxdims = nullptr) {
  if (s.kind == Shape::kScalar) return Handle(H5Screate(H5S_SCALAR), H5Sclose);
  if (s.kind == Shape::kNull) return Handle(H5Screate(H5S_NULL), H5Sclose);
  return Handle(H5Screate_simple(static_cast<int>(s.dims.size()), s.dims.data(), maxdims ? maxdims->data() : nullptr),
                H5Sclose);
}

class Builder {
 public:
  explicit Builder(Choices& c) : c_(c) {}

  // A group, or (deviating) nothing, a dataset or a link in its place, or the group with extra
  // objects. An invalid handle when no group was made (its contents are then left out).
  Handle group(hid_t loc, const std::string& name) {
    if (loc < 0) return {};
    switch (deviation(c_)) {
      case Deviation::kMissing: return {};
      case Deviation::kKind: {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle d(H5Dcreate2(loc, name.c_str(), H5T_NATIVE_INT32, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Dclose);
        return {};
      }
      case Deviation::kLink:
        link(loc, name);
        return {};
      case Deviation::kExtra: {
        Handle g = create_group(loc, name);
        if (g.valid()) {
          Handle extra = create_group(g.get(), "extra");
          strings(g.get(), "unit", {"d"}, true);
        }
        return g;
      }
      default: return create_group(loc, name);
    }
  }

  // A numeric attribute of file type type (values cycled over the shape).
  void numbers(hid_t obj, const std::string& name, hid_t type, Shape shape, std::vector<double> values) {
    if (obj < 0) return;
    Handle other;
    switch (deviation(c_)) {
      case Deviation::kMissing: return;
      case Deviation::kType:
        other = other_type(c_);
        type = other.get();
        break;
      case Deviation::kShape:
      case Deviation::kHuge: shape = other_shape(c_, shape); break;
      case Deviation::kValue: values = odd_values(values, shape.count()); break;
      case Deviation::kKind:  // a dataset of that name instead of the attribute
        dataset(obj, name, type, shape, values, false);
        return;
      default: break;
    }
    Handle space = dataspace(shape);
    Handle a(H5Acreate2(obj, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (a.valid()) write_values(c_, a.get(), true, type, shape.count(), values);
  }

  // A string attribute: a list (1-D, fixed length, NUL-terminated as the writer makes them) or
  // one string (scalar).
  void strings(hid_t obj, const std::string& name, std::vector<std::string> values, bool scalar) {
    if (obj < 0) return;
    bool variable = false;
    switch (deviation(c_)) {
      case Deviation::kMissing: return;
      case Deviation::kType:
        if (c_.byte() % 2) {
          variable = true;
        } else {  // numbers instead
          Handle t = other_type(c_);
          numbers_plain(obj, name, t.get(), simple({std::max<hsize_t>(values.size(), 1)}), {1.0, 2.0});
          return;
        }
        break;
      case Deviation::kShape:
      case Deviation::kHuge:
        switch (c_.below(4)) {
          case 0: scalar = !scalar; break;
          case 1: values.clear(); break;
          case 2:
            if (!values.empty()) values.pop_back();
            break;
          default: values.push_back(values.empty() ? std::string("x") : values.front()); break;
        }
        break;
      case Deviation::kValue:
        if (values.empty()) values.push_back(odd_string(c_));
        else values[c_.below(values.size())] = odd_string(c_);
        break;
      case Deviation::kKind:
        dataset(obj, name, H5T_NATIVE_DOUBLE, simple({1}), {1.0}, false);
        return;
      default: break;
    }
    if (scalar && values.empty()) values.push_back("");
    std::size_t width = 1;
    for (const auto& s : values) width = std::max(width, s.size() + 1);
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), variable ? H5T_VARIABLE : width);
    H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
    const Shape shape = scalar ? Shape{Shape::kScalar, {}} : values.empty() ? Shape{Shape::kNull, {}} : simple({values.size()});
    Handle space = dataspace(shape);
    Handle a(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.valid() || values.empty()) return;
    if (variable) {
      std::vector<const char*> ptrs;
      for (const auto& s : values) ptrs.push_back(s.c_str());
      H5Awrite(a.get(), type.get(), ptrs.data());
    } else {
      std::vector<char> buffer(width * values.size(), '\0');
      for (std::size_t i = 0; i < values.size(); ++i) std::memcpy(&buffer[i * width], values[i].data(), values[i].size());
      H5Awrite(a.get(), type.get(), buffer.data());
    }
  }

  // A dataset: contiguous, or (extendible) chunked along an unlimited first axis as the time
  // series are, optionally shuffled and compressed.
  void dataset(hid_t loc, const std::string& name, hid_t type, Shape shape, std::vector<double> values, bool extendible) {
    dataset_as(deviation(c_), loc, name, type, std::move(shape), std::move(values), extendible);
  }

  void dataset_as(Deviation chosen, hid_t loc, const std::string& name, hid_t type, Shape shape,
                  std::vector<double> values, bool extendible) {
    if (loc < 0) return;
    Handle other;
    bool huge = false;
    switch (chosen) {
      case Deviation::kMissing: return;
      case Deviation::kType:
        other = other_type(c_);
        type = other.get();
        break;
      case Deviation::kShape: shape = other_shape(c_, shape); break;
      case Deviation::kValue: values = odd_values(values, shape.count()); break;
      case Deviation::kHuge: huge = true; break;
      case Deviation::kKind:
        if (c_.byte() % 2) {  // the values kept in another file
          write_dataset(loc, name, type, shape, values, false, false, true);
        } else {  // a group
          Handle g = create_group(loc, name);
        }
        return;
      case Deviation::kLink: link(loc, name); return;
      case Deviation::kExtra: {
        write_dataset(loc, name, type, shape, values, extendible, false);
        Handle d(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (d.valid()) strings(d.get(), "unit", {"d"}, true);
        return;
      }
      default: break;
    }
    write_dataset(loc, name, type, shape, values, extendible, huge);
  }

  // A time series group {step (T), time (T), value (T, row...)} as the writer makes it: step and
  // time are hard links to the clock's (/particles/clumps/position) in every element but the
  // clock itself, when the clock was written before (the box edges come first: their own step
  // and time, the form other H5MD writers use, which the reader takes too).
  void series(hid_t loc, const std::string& name, std::vector<hsize_t> row, hsize_t frames, hid_t type, bool gzip,
              bool clocked = true) {
    Handle g = group(loc, name);
    if (!g.valid()) return;
    std::vector<double> steps, times, values;
    for (hsize_t i = 0; i < frames; ++i) {
      steps.push_back(100.0 * static_cast<double>(i));
      times.push_back(0.5 * static_cast<double>(i));
    }
    std::vector<hsize_t> dims{frames};
    dims.insert(dims.end(), row.begin(), row.end());
    const Shape shape = simple(dims);
    for (std::size_t i = 0; i < std::min<std::size_t>(shape.count(), 64); ++i) values.push_back(0.25 * static_cast<double>(i % 9));
    // Compressed as the writer's arrays are only when asked (1 in 8): the filters are HDF5's
    // business, and zlib's set-up per chunk costs more than the rest of an execution.
    gzip_ = gzip && !row.empty() && c_.byte() % 8 == 7;
    clock_dataset(g.get(), layout::kStep, H5T_NATIVE_INT64, simple({frames}), steps, clocked);
    clock_dataset(g.get(), layout::kTime, H5T_NATIVE_DOUBLE, simple({frames}), times, clocked);
    dataset(g.get(), layout::kValue, type, shape, values, true);
    gzip_ = false;
  }

 private:
  Handle create_group(hid_t loc, const std::string& name) {
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(lcpl.get(), 1);
    return Handle(H5Gcreate2(loc, name.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  }

  // step or time: without a deviation, a hard link to the clock's when it exists.
  void clock_dataset(hid_t g, const char* name, hid_t type, const Shape& shape, const std::vector<double>& values,
                     bool clocked) {
    const Deviation chosen = deviation(c_);
    const std::string clock = std::string("/particles/clumps/position/") + name;
    if (chosen == Deviation::kNone && clocked && H5Lexists(g, "/particles", H5P_DEFAULT) > 0 &&
        H5Lexists(g, "/particles/clumps", H5P_DEFAULT) > 0 && H5Lexists(g, "/particles/clumps/position", H5P_DEFAULT) > 0 &&
        H5Lexists(g, clock.c_str(), H5P_DEFAULT) > 0) {
      H5Lcreate_hard(g, clock.c_str(), g, name, H5P_DEFAULT, H5P_DEFAULT);
      return;
    }
    dataset_as(chosen, g, name, type, shape, values, true);
  }

  // A soft link (dangling, to itself, or to another object of the layout) or a hard link to an
  // object written before.
  void link(hid_t loc, const std::string& name) {
    static const char* const kTargets[] = {"/particles/clumps/position/step", "/particles/clumps/position",
                                           "/nowhere",  "/", "/particles/clumps/id", "/h5md", "/particles/clumps/box/edges/time"};
    const std::size_t k = c_.below(std::size(kTargets) + 1);
    if (k == std::size(kTargets)) {
      H5Lcreate_soft(name.c_str(), loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT);  // a loop
      return;
    }
    if (c_.byte() % 2 && H5Lexists(loc, "/particles", H5P_DEFAULT) > 0)
      H5Lcreate_hard(loc, kTargets[k], loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    else
      H5Lcreate_soft(kTargets[k], loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  }

  // The values (at least one, and as many as the object holds up to 64) with one to three of
  // them replaced by odd numbers.
  std::vector<double> odd_values(std::vector<double> values, std::size_t count) {
    if (values.empty()) values.push_back(0.0);
    const std::size_t n = std::max<std::size_t>(1, std::min<std::size_t>(count, 64));
    for (std::size_t i = values.size(); i < n; ++i) values.push_back(values[i % values.size()]);
    const std::size_t k = 1 + c_.below(3);
    for (std::size_t i = 0; i < k; ++i) values[c_.below(values.size())] = odd_number(c_);
    return values;
  }

  void numbers_plain(hid_t obj, const std::string& name, hid_t type, const Shape& shape, const std::vector<double>& values) {
    Handle space = dataspace(shape);
    Handle a(H5Acreate2(obj, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (a.valid()) write_values(c_, a.get(), true, type, shape.count(), values);
  }

  void write_dataset(hid_t loc, const std::string& name, hid_t type, Shape shape, const std::vector<double>& values,
                     bool extendible, bool huge, bool external = false) {
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    if (external) H5Pset_external(dcpl.get(), "/dev/zero", 0, H5F_UNLIMITED);  // contiguous, outside the file
    std::vector<hsize_t> maxdims;
    if (huge) {  // a size claimed, nothing stored: chunked, unlimited, never written
      static const hsize_t kHuge[] = {hsize_t{1} << 40, hsize_t{1} << 31, hsize_t{1} << 28, 100'000'000, hsize_t{1} << 20};
      shape.kind = Shape::kSimple;
      if (shape.dims.empty()) shape.dims = {1};
      shape.dims[c_.below(shape.dims.size())] = c_.pick(kHuge);
      extendible = true;
    }
    if (extendible && shape.kind == Shape::kSimple && !shape.dims.empty()) {
      std::vector<hsize_t> chunk;
      for (hsize_t d : shape.dims) {
        maxdims.push_back(H5S_UNLIMITED);
        chunk.push_back(std::clamp<hsize_t>(d, 1, 16));
      }
      chunk[0] = shape.dims.size() == 1 ? 256 : 1;
      H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
      if (gzip_) {
        H5Pset_shuffle(dcpl.get());
        H5Pset_deflate(dcpl.get(), 1);
      }
    }
    Handle space = dataspace(shape, maxdims.empty() ? nullptr : &maxdims);
    Handle d(H5Dcreate2(loc, name.c_str(), type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
    if (d.valid() && !huge) write_values(c_, d.get(), false, type, shape.count(), values);
  }

  Choices& c_;
  bool gzip_ = false;
};

// Writes the file: the layout of docs/trajectory-schema.md with the deviations the input asks for.
void build(Choices& c, hid_t f) {
  static constexpr hsize_t kBodies[] = {2, 0, 1, 3, 4};
  static constexpr hsize_t kFrames[] = {2, 0, 1, 3};
  static constexpr hsize_t kTemplates[] = {1, 0, 2, 3};
  static const char* const kWallNames[] = {"bottom", "top", "side_lo", "side_hi"};
  static constexpr std::size_t kWallCounts[] = {1, 0, 2, 4};
  static const char* const kObservableNames[] = {"kinetic_energy", "contacts", "top_z"};
  static constexpr std::size_t kObservableCounts[] = {1, 0, 2, 3};
  const hsize_t n = c.pick(kBodies), frames = c.pick(kFrames), templates = c.pick(kTemplates);
  const std::size_t walls = c.pick(kWallCounts), observables = c.pick(kObservableCounts);
  Builder b(c);
  const Shape one = simple({1});

  {
    Handle h5md = b.group(f, layout::kH5md);
    b.numbers(h5md.get(), layout::kVersion, H5T_STD_I32LE, simple({2}), {1, 1});
    Handle author = b.group(h5md.get(), layout::kAuthor);
    b.strings(author.get(), layout::kName, {"rodflow user"}, true);
    Handle creator = b.group(h5md.get(), layout::kCreator);
    b.strings(creator.get(), layout::kName, {"rodflow"}, true);
    b.strings(creator.get(), layout::kVersion, {"0.1.0"}, true);
    Handle module = b.group(h5md.get(), layout::kModuleBelowH5md);
    b.numbers(module.get(), layout::kVersion, H5T_STD_I32LE, simple({2}), {1, 0});
    b.numbers(module.get(), layout::kFramesCommitted, H5T_STD_I64LE, one, {static_cast<double>(frames)});
  }

  // The image series follows the boundaries as the writer writes them.
  const bool periodic = c.byte() % 4 != 3;
  const std::vector<std::string> boundary = {periodic ? "periodic" : "none", "none", "none"};
  Handle clumps = b.group(f, layout::kClumps);
  {
    Handle box = b.group(clumps.get(), layout::kBox);
    b.numbers(box.get(), layout::kDimension, H5T_STD_I32LE, Shape{Shape::kScalar, {}}, {3});
    b.strings(box.get(), layout::kBoundary, boundary, false);
    b.dataset(box.get(), layout::kOrigin, H5T_IEEE_F64LE, simple({3}), {0.0, 0.0, -0.5}, false);
    b.series(box.get(), "edges", {3, 3}, frames, H5T_IEEE_F64LE, false);
  }
  std::vector<double> ids, species, mass, inertia;
  for (hsize_t i = 0; i < n; ++i) {
    ids.push_back(static_cast<double>(i + 1));
    species.push_back(templates ? static_cast<double>(i % templates) : 0.0);
    mass.push_back(2.0);
    inertia.insert(inertia.end(), {0.1, 0.4, 0.4});
  }
  b.dataset(clumps.get(), layout::kId, H5T_STD_I64LE, simple({n}), ids, false);
  b.dataset(clumps.get(), layout::kSpecies, H5T_STD_I32LE, simple({n}), species, false);
  b.dataset(clumps.get(), layout::kMass, H5T_IEEE_F64LE, simple({n}), mass, false);
  b.dataset(clumps.get(), layout::kInertia, H5T_IEEE_F64LE, simple({n, 3}), inertia, false);
  b.series(clumps.get(), layout::kPosition, {n, 3}, frames, H5T_IEEE_F64LE, true, false);
  b.series(clumps.get(), layout::kVelocity, {n, 3}, frames, H5T_IEEE_F64LE, true);
  b.series(clumps.get(), layout::kOrientation, {n, 4}, frames, H5T_IEEE_F64LE, true);
  b.series(clumps.get(), layout::kAngularVelocity, {n, 3}, frames, H5T_IEEE_F64LE, true);
  if (periodic) b.series(clumps.get(), layout::kImage, {n, 3}, frames, H5T_STD_I32LE, true);

  Handle tgroup = b.group(f, layout::kTemplates);
  for (hsize_t k = 0; k < templates; ++k) {
    Handle t = b.group(tgroup.get(), std::to_string(k));
    b.numbers(t.get(), layout::kAspectRatio, H5T_IEEE_F64LE, one, {2.0});
    b.numbers(t.get(), layout::kDiameter, H5T_IEEE_F64LE, one, {1.0});
    b.numbers(t.get(), layout::kSpheres, H5T_STD_I32LE, one, {3});
    b.numbers(t.get(), layout::kVolume, H5T_IEEE_F64LE, one, {1.2});
    b.numbers(t.get(), layout::kMass, H5T_IEEE_F64LE, one, {2.0});
    b.numbers(t.get(), layout::kMassRatio, H5T_IEEE_F64LE, one, {2.0});
    b.numbers(t.get(), layout::kInertia, H5T_IEEE_F64LE, simple({3}), {0.1, 0.4, 0.4});
    b.strings(t.get(), layout::kRule, {"paper"}, true);
    b.dataset(t.get(), layout::kOffsets, H5T_IEEE_F64LE, simple({3}), {-0.5, 0.0, 0.5}, false);
    b.dataset(t.get(), layout::kRadii, H5T_IEEE_F64LE, simple({3}), {0.5, 0.5, 0.5}, false);
  }

  Handle wgroup = b.group(f, layout::kWalls);
  std::vector<std::string> wall_names(kWallNames, kWallNames + walls);
  b.strings(wgroup.get(), layout::kOrder, wall_names, false);
  for (const auto& name : wall_names) {
    Handle w = b.group(wgroup.get(), name);
    b.strings(w.get(), layout::kKind, {"bumpy"}, true);
    b.strings(w.get(), layout::kDescription, {"bumpy wall"}, true);
    b.numbers(w.get(), layout::kGeometry, H5T_IEEE_F64LE, simple({4}), {1.5, 1.0, 12.0, 0.0});
    b.series(w.get(), layout::kPosition, {3}, frames, H5T_IEEE_F64LE, false);
    b.series(w.get(), layout::kVelocity, {3}, frames, H5T_IEEE_F64LE, false);
    b.series(w.get(), layout::kForce, {3}, frames, H5T_IEEE_F64LE, false);
  }
  Handle ogroup = b.group(f, layout::kObservables);
  std::vector<std::string> observable_names(kObservableNames, kObservableNames + observables);
  b.strings(ogroup.get(), layout::kOrder, observable_names, false);
  for (const auto& name : observable_names) b.series(ogroup.get(), name, {}, frames, H5T_IEEE_F64LE, false);

  Handle scene = b.group(f, layout::kScene);
  b.strings(scene.get(), layout::kNumberKeys, {"aspect_ratio", "dt"}, false);
  b.strings(scene.get(), layout::kStringKeys, {"kind"}, false);
  b.numbers(scene.get(), "aspect_ratio", H5T_IEEE_F64LE, one, {2.0});
  b.numbers(scene.get(), "dt", H5T_IEEE_F64LE, one, {1e-4});
  b.strings(scene.get(), "kind", {"cs"}, true);
  b.strings(scene.get(), layout::kToml, {"[scene]\nkind = \"cs\"\n"}, true);

  Handle prov = b.group(f, layout::kProvenance);
  b.strings(prov.get(), layout::kSource, {"minimal_dem"}, true);
  b.strings(prov.get(), layout::kCommandLine, {"rodflow simulate a.toml"}, true);
  b.strings(prov.get(), layout::kCodeVersion, {"0.1.0"}, true);
  b.strings(prov.get(), layout::kCreated, {"2024-01-01T00:00:00Z"}, true);
  b.strings(prov.get(), layout::kNotes, {"a note"}, false);
  b.strings(prov.get(), layout::kInputPaths, {"a.toml"}, false);
  b.strings(prov.get(), layout::kInputSha256, {std::string(64, 'a')}, false);
  b.numbers(prov.get(), layout::kInputBytes, H5T_STD_U64LE, one, {120});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static rodflow::fuzz::InputFile input("trajectory.h5");
  // HDF5's error printing off; its free lists unbounded, so that the large blocks of each file
  // open (its metadata cache, over 512 kB) are reused instead of handed back to the allocator
  // and mapped again at the next execution (under ASan that was 3.5 ms per open). Real leaks
  // still show: the free lists are reachable, a lost block is not.
  static const bool setup = H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0 &&
                            H5set_free_list_limits(-1, -1, -1, -1, -1, -1) >= 0;
  (void)setup;
  const std::string path = input.path();
  {
    // Written to $TMPDIR (a tmpfs): HDF5's core driver (in memory, written out at close) costs
    // more than writing a small file to memory-backed storage directly.
    // The first decision: the file format. The writer's default (the oldest objects that hold
    // the data: v1 B-trees for chunk indexes), or HDF5 1.10's (extensible and fixed arrays,
    // single-chunk indexes, compact groups) as h5py writes with libver="latest".
    Choices choices(data, size);
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (choices.byte() % 4 == 3) H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
    Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    if (!f.valid()) std::abort();  // the fuzzing machine, not the input: stop
    build(choices, f.get());
  }
  // RODFLOW_FUZZ_VERBOSE=1 prints each input's outcome (to see what an input builds).
  static const bool verbose = std::getenv("RODFLOW_FUZZ_VERBOSE") != nullptr;
  try {
    const rodflow::schema::TrajectoryReader r(path);
    rodflow::schema::Frame frame;
    std::size_t read = 0;
    for (; read < std::min<std::size_t>(r.frames(), 3); ++read) r.read(read, frame);
    if (verbose) std::printf("read: %zu bodies, %zu of %zu frames\n", r.header().bodies(), read, r.frames());
  } catch (const rodflow::Error& e) {
    if (verbose) std::printf("error: %s\n", e.what());
  }
  return 0;
}
