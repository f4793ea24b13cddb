// Case profile readers: HDF5 analysis files (HDF5 C API) and CSV tables (case_reader.h).
#include "rodflow/fit/case_reader.h"

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_handle.h"

namespace rodflow::fit {
namespace {

constexpr double kNaN = CaseProfile::kUnknown;

// ------------------------------------------------------------------ HDF5
using H5Handle = hdf5::Handle;
using hdf5::link_exists;

// HDF5 prints its error stack on stderr unless told not to; the errors here become DataError.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

struct H5Reader {
  std::string file;
  hid_t fid;

  [[noreturn]] void fail(const std::string& what) const { throw DataError(file + ": " + what); }

  // A 1-D dataset converted to double; empty when absent.
  std::vector<double> doubles(const std::string& name, bool required) const {
    if (!link_exists(fid, name)) {
      if (required) fail("missing dataset " + name);
      return {};
    }
    H5Handle ds(H5Dopen2(fid, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) fail("cannot open dataset " + name);
    H5Handle space(H5Dget_space(ds.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank != 1) fail("dataset " + name + " has rank " + std::to_string(rank) + ", expected 1 (one value per slice)");
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.get(), &n, nullptr);
    std::vector<double> out(static_cast<std::size_t>(n));
    if (n == 0) return out;
    H5Handle type(H5Dget_type(ds.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls == H5T_ENUM) {  // e.g. h5py booleans: read the raw base integers
      H5Handle base(H5Tget_super(type.get()), H5Tclose);
      H5Handle native(H5Tget_native_type(base.get(), H5T_DIR_ASCEND), H5Tclose);
      std::vector<long long> raw(static_cast<std::size_t>(n));
      if (H5Dread(ds.get(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) < 0) {
        // Enum -> integer conversion is not available in every HDF5: copy the bytes.
        const std::size_t size = H5Tget_size(type.get());
        std::vector<unsigned char> bytes(size * static_cast<std::size_t>(n));
        if (H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0)
          fail("cannot read dataset " + name);
        for (std::size_t i = 0; i < out.size(); ++i) {
          bool nonzero = false;
          for (std::size_t b = 0; b < size; ++b) nonzero = nonzero || bytes[i * size + b] != 0;
          out[i] = nonzero ? 1.0 : 0.0;
        }
        return out;
      }
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<double>(raw[i]);
      return out;
    }
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) fail("dataset " + name + " is not numeric");
    if (H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      fail("cannot read dataset " + name);
    return out;
  }

  std::vector<std::uint8_t> flags(const std::string& name) const {
    const std::vector<double> v = doubles(name, false);
    std::vector<std::uint8_t> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] != 0 && !std::isnan(v[i]);
    return out;
  }
};

// The value of an attribute as text (numbers with 17 digits) and, when numeric and single, as double.
struct AttrValue {
  std::string text;
  double number = kNaN;
};

bool read_attribute(hid_t attr, AttrValue* out) {
  H5Handle type(H5Aget_type(attr), H5Tclose);
  H5Handle space(H5Aget_space(attr), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL || n < 1) return false;
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls == H5T_STRING) {
    if (H5Tis_variable_str(type.get()) > 0) {
      std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
      H5Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(mem.get(), H5T_VARIABLE);
      H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
      if (H5Aread(attr, mem.get(), ptrs.data()) < 0) return false;
      out->text = ptrs[0] ? ptrs[0] : "";
      H5Dvlen_reclaim(mem.get(), space.get(), H5P_DEFAULT, ptrs.data());
    } else {
      const std::size_t width = H5Tget_size(type.get());
      std::vector<char> buf(width * static_cast<std::size_t>(n) + 1, '\0');
      if (H5Aread(attr, type.get(), buf.data()) < 0) return false;
      out->text.assign(buf.data(), strnlen(buf.data(), width));
    }
    return true;
  }
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) return false;
  std::vector<double> v(static_cast<std::size_t>(n));
  if (H5Aread(attr, H5T_NATIVE_DOUBLE, v.data()) < 0) return false;
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  out->text = s.str();
  if (v.size() == 1) out->number = v[0];
  return true;
}

struct AttrCollector {
  std::map<std::string, std::string>* into;
  std::string prefix;
};

herr_t collect_attribute(hid_t loc, const char* name, const H5A_info_t*, void* data) {
  auto* c = static_cast<AttrCollector*>(data);
  H5Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
  AttrValue v;
  if (attr.valid() && read_attribute(attr.get(), &v)) (*c->into)[c->prefix + name] = v.text;
  return 0;
}

void collect_group(hid_t group, const std::string& prefix, std::map<std::string, std::string>* into, int depth);

herr_t collect_child(hid_t loc, const char* name, const H5L_info_t*, void* data) {
  auto* c = static_cast<AttrCollector*>(data);
  H5O_info_t info;
  if (H5Oget_info_by_name(loc, name, &info, H5P_DEFAULT) < 0 || info.type != H5O_TYPE_GROUP) return 0;
  H5Handle child(H5Gopen2(loc, name, H5P_DEFAULT), H5Gclose);
  if (child.valid()) collect_group(child.get(), c->prefix + name + ".", c->into, 1);
  return 0;
}

void collect_group(hid_t group, const std::string& prefix, std::map<std::string, std::string>* into, int depth) {
  AttrCollector c{into, prefix};
  hsize_t idx = 0;
  H5Aiterate2(group, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attribute, &c);
  if (depth < 3) {
    hsize_t lidx = 0;
    H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &lidx, collect_child, &c);
  }
}

double global_attribute(hid_t fid, const char* name) {
  if (!link_exists(fid, "/global")) return kNaN;
  if (H5Aexists_by_name(fid, "/global", name, H5P_DEFAULT) <= 0) return kNaN;
  H5Handle attr(H5Aopen_by_name(fid, "/global", name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  AttrValue v;
  return attr.valid() && read_attribute(attr.get(), &v) ? v.number : kNaN;
}

std::string file_stem_name(const std::filesystem::path& path) {
  std::string stem = path.filename().string();
  for (const char* suffix : {".analysis.h5", ".analysis.hdf5", ".h5", ".hdf5", ".csv"}) {
    const std::size_t n = std::strlen(suffix);
    if (stem.size() > n && stem.compare(stem.size() - n, n, suffix) == 0) return stem.substr(0, stem.size() - n);
  }
  return path.stem().string();
}

const std::string* find_parameter(const std::map<std::string, std::string>& p, const std::string& key) {
  // The key itself, or any "group.key" (shallowest first).
  if (auto it = p.find(key); it != p.end()) return &it->second;
  const std::string* best = nullptr;
  std::size_t best_depth = 1000;
  for (const auto& [k, v] : p) {
    if (k.size() > key.size() && k.compare(k.size() - key.size(), key.size(), key) == 0 &&
        k[k.size() - key.size() - 1] == '.') {
      const std::size_t depth = static_cast<std::size_t>(std::count(k.begin(), k.end(), '.'));
      if (depth < best_depth) {
        best = &v;
        best_depth = depth;
      }
    }
  }
  return best;
}

double parse_number(const std::string& text, bool* ok) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  *ok = end != begin && *end == '\0';
  return v;
}

// ------------------------------------------------------------------ CSV
std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

CaseProfile read_analysis_h5(const std::filesystem::path& path) {
  const std::string file = path.string();
  if (!std::filesystem::exists(path)) throw DataError(file + ": no such file");
  QuietHdf5 quiet;
  if (H5Fis_hdf5(file.c_str()) <= 0) throw DataError(file + ": not an HDF5 file");
  H5Handle fid(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!fid.valid()) throw DataError(file + ": cannot open");
  if (!link_exists(fid.get(), "/profiles"))
    throw DataError(file + ": no /profiles group (is this a rodflow analysis file? trajectories need `rodflow analyze` first)");
  const H5Reader r{file, fid.get()};

  CaseProfile c;
  c.source = file;
  c.z = r.doubles("/profiles/z", true);
  c.gdot = r.doubles("/profiles/gdot", true);
  c.gdot_err = r.doubles("/profiles/gdot_err", false);
  c.omega_paper = r.doubles("/profiles/omega_paper", true);
  c.omega_err = r.doubles("/profiles/omega_err", false);
  c.S = r.doubles("/profiles/S", false);
  c.S_err = r.doubles("/profiles/S_err", false);
  for (OrderParameter p : kAllOrderParameters) {
    const std::string base = std::string("/profiles/S_") + to_string(p);
    c.S_by[static_cast<int>(p)] = r.doubles(base, false);
    c.S_by_err[static_cast<int>(p)] = r.doubles(base + "_err", false);
  }
  c.theta_bar = r.doubles("/profiles/theta_bar", false);
  c.kinematic_ok = r.flags("/profiles/kinematic_ok");
  c.orientation_ok = r.flags("/profiles/orientation_ok");

  c.global_S = global_attribute(fid.get(), "S");
  c.global_S_err = global_attribute(fid.get(), "S_err");
  c.global_theta_bar = global_attribute(fid.get(), "theta_bar");
  c.aspect_ratio = global_attribute(fid.get(), "aspect_ratio");
  if (link_exists(fid.get(), "/parameters")) {
    H5Handle params(H5Gopen2(fid.get(), "/parameters", H5P_DEFAULT), H5Gclose);
    if (params.valid()) collect_group(params.get(), "", &c.parameters, 0);
  }
  if (std::isnan(c.aspect_ratio)) {
    if (const std::string* v = find_parameter(c.parameters, "aspect_ratio")) {
      bool ok = false;
      const double R = parse_number(*v, &ok);
      if (ok) c.aspect_ratio = R;
    }
  }
  for (const char* key : {"name", "case", "case_name"}) {
    if (auto it = c.parameters.find(key); it != c.parameters.end() && !it->second.empty()) {
      c.name = it->second;
      break;
    }
  }
  if (c.name.empty())
    if (auto it = c.parameters.find("scene.name"); it != c.parameters.end()) c.name = it->second;
  if (c.name.empty()) c.name = file_stem_name(path);
  // The definition of S: an order_parameter attribute on /profiles or /global, else /parameters.
  for (const char* object : {"/profiles", "/global"}) {
    if (!c.s_definition.empty() || !link_exists(fid.get(), object)) continue;
    if (H5Aexists_by_name(fid.get(), object, "order_parameter", H5P_DEFAULT) <= 0) continue;
    H5Handle attr(H5Aopen_by_name(fid.get(), object, "order_parameter", H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    AttrValue v;
    if (attr.valid() && read_attribute(attr.get(), &v)) c.s_definition = v.text;
  }
  if (c.s_definition.empty())
    if (const std::string* v = find_parameter(c.parameters, "order_parameter")) c.s_definition = *v;
  c.validate();
  return c;
}

CaseProfile read_profile_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw DataError(file + (std::filesystem::exists(path) ? ": cannot read" : ": no such file"));
  CaseProfile c;
  c.source = file;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;
  std::string line;
  int line_no = 0;
  auto where = [&] { return file + ":" + std::to_string(line_no) + ": "; };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      const std::string body = trim(t.substr(1));
      const std::size_t colon = body.find(':');
      if (colon == std::string::npos) continue;  // a plain comment
      const std::string key = lower(trim(body.substr(0, colon))), value = trim(body.substr(colon + 1));
      if (key == "case" || key == "name") {
        c.name = value;
      } else if (key == "aspect_ratio" || key == "r") {
        bool ok = false;
        c.aspect_ratio = parse_number(value, &ok);
        if (!ok) throw DataError(where() + "aspect_ratio '" + value + "' is not a number");
      } else if (key == "order_parameter") {
        c.s_definition = value;
      } else if (!key.empty() && key.find(' ') == std::string::npos) {
        c.parameters[key] = value;
      }
      continue;
    }
    if (columns.empty()) {
      columns = split_commas(t);
      for (std::size_t i = 0; i < columns.size(); ++i) {
        if (columns[i].empty()) throw DataError(where() + "empty column name in the header");
        for (std::size_t j = 0; j < i; ++j)
          if (columns[j] == columns[i]) throw DataError(where() + "column '" + columns[i] + "' appears twice");
      }
      values.resize(columns.size());
      continue;
    }
    const std::vector<std::string> fields = split_commas(t);
    if (fields.size() != columns.size())
      throw DataError(where() + std::to_string(fields.size()) + " fields, the header has " +
                      std::to_string(columns.size()));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string f = lower(fields[k]);
      double v = kNaN;
      if (f == "true") {
        v = 1;
      } else if (f == "false") {
        v = 0;
      } else if (!f.empty() && f != "nan" && f != "na") {
        bool ok = false;
        v = parse_number(fields[k], &ok);
        if (!ok) throw DataError(where() + "column '" + columns[k] + "': '" + fields[k] + "' is not a number");
      }
      values[k].push_back(v);
    }
  }
  if (columns.empty()) throw DataError(file + ": no header line (expected column names such as z,gdot,omega_paper,S)");
  auto column = [&](const std::string& name) -> std::vector<double> {
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == name) return values[k];
    return {};
  };
  auto has = [&](const std::string& name) { return std::find(columns.begin(), columns.end(), name) != columns.end(); };
  for (const char* required : {"z", "gdot", "omega_paper"})
    if (!has(required)) throw DataError(file + ": missing column '" + std::string(required) + "'");
  bool any_by = false;
  for (OrderParameter p : kAllOrderParameters) any_by = any_by || has(std::string("S_") + to_string(p));
  if (!has("S") && !any_by) throw DataError(file + ": missing column 'S' (or S_planar, S_director3d, S_qtensor)");
  if (values[0].empty()) throw DataError(file + ": the table has a header but no rows");
  c.z = column("z");
  c.gdot = column("gdot");
  c.gdot_err = column("gdot_err");
  c.omega_paper = column("omega_paper");
  c.omega_err = column("omega_err");
  c.S = column("S");
  c.S_err = column("S_err");
  for (OrderParameter p : kAllOrderParameters) {
    c.S_by[static_cast<int>(p)] = column(std::string("S_") + to_string(p));
    c.S_by_err[static_cast<int>(p)] = column(std::string("S_") + to_string(p) + "_err");
  }
  c.theta_bar = column("theta_bar");
  for (auto [name, target] : {std::pair{"kinematic_ok", &c.kinematic_ok}, std::pair{"orientation_ok", &c.orientation_ok}}) {
    const std::vector<double> v = column(name);
    target->resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!(v[i] == 0 || v[i] == 1))
        throw DataError(file + ": column '" + std::string(name) + "' must be 0 or 1 (row " + std::to_string(i + 1) + ")");
      (*target)[i] = static_cast<std::uint8_t>(v[i]);
    }
  }
  if (c.name.empty()) c.name = file_stem_name(path);
  c.validate();
  return c;
}

CaseProfile read_case_file(const std::filesystem::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".h5" || ext == ".hdf5") return read_analysis_h5(path);
  if (ext == ".csv") return read_profile_csv(path);
  throw DataError(path.string() + ": unknown file type '" + ext +
                  "' (expected an analysis file .h5 or a CSV profile table .csv)");
}

}  // namespace rodflow::fit
