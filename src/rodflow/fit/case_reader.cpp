// Case profile readers: analysis files (through the analysis-file codec, analysis/analysis_file.h)
// and CSV tables (case_reader.h).
#include "rodflow/fit/case_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "rodflow/analysis/analysis_file.h"
#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_file.h"

namespace rodflow::fit {
namespace {

constexpr double kNaN = CaseProfile::kUnknown;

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

std::vector<std::uint8_t> as_flags(const std::vector<double>& v) {
  std::vector<std::uint8_t> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] != 0 && !std::isnan(v[i]);
  return out;
}

// The drift-test columns (optional): /profiles/<name>, else /slices/<name>.
void read_drift_columns(const std::filesystem::path& path, CaseProfile* c) {
  const hdf5::Reader f(path);
  auto column = [&](const char* name) -> std::vector<double> {
    for (const char* group : {"/profiles/", "/slices/"})
      if (auto v = f.optional_dataset(std::string(group) + name)) return std::move(*v);
    return {};
  };
  c->S_drift_z = column("S_drift_z");
  c->k_drift_z = column("k_drift_z");
  c->steady_ok = as_flags(column("steady_ok"));
}

// group (text) and replica (a non-negative integer) from the /parameters attributes.
void read_realisation(const std::string& where, CaseProfile* c) {
  if (auto it = c->parameters.find("group"); it != c->parameters.end()) c->group = it->second;
  if (auto it = c->parameters.find("replica"); it != c->parameters.end()) {
    bool ok = false;
    const double k = parse_number(it->second, &ok);
    if (!ok || !(k >= 0) || k != std::floor(k) || k > 1e6)
      throw DataError(where + ": replica '" + it->second + "' is not a non-negative integer");
    c->replica = static_cast<int>(k);
  }
}

}  // namespace

CaseProfile read_analysis_h5(const std::filesystem::path& path) {
  analysis::AnalysisProfiles p = analysis::read_analysis_profiles(path);
  CaseProfile c;
  c.source = path.string();
  c.z = std::move(p.z);
  c.gdot = std::move(p.gdot);
  c.gdot_err = std::move(p.gdot_err);
  c.omega_paper = std::move(p.omega_paper);
  c.omega_err = std::move(p.omega_err);
  c.S = std::move(p.S);
  c.S_err = std::move(p.S_err);
  c.S_by[static_cast<int>(OrderParameter::kPlanar)] = std::move(p.S_planar);
  c.S_by_err[static_cast<int>(OrderParameter::kPlanar)] = std::move(p.S_planar_err);
  c.S_by[static_cast<int>(OrderParameter::kDirector3d)] = std::move(p.S_director3d);
  c.S_by_err[static_cast<int>(OrderParameter::kDirector3d)] = std::move(p.S_director3d_err);
  c.S_by[static_cast<int>(OrderParameter::kQtensor)] = std::move(p.S_qtensor);
  c.S_by_err[static_cast<int>(OrderParameter::kQtensor)] = std::move(p.S_qtensor_err);
  c.theta_bar = std::move(p.theta_bar);
  c.kinematic_ok = as_flags(p.kinematic_ok);
  c.orientation_ok = as_flags(p.orientation_ok);
  c.global_S = p.global_S.value_or(kNaN);
  c.global_S_err = p.global_S_err.value_or(kNaN);
  c.global_theta_bar = p.global_theta_bar.value_or(kNaN);
  c.aspect_ratio = p.global_aspect_ratio.value_or(kNaN);
  c.parameters = std::move(p.parameters);
  read_drift_columns(path, &c);
  read_realisation(c.source + ": /parameters", &c);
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
  if (p.order_parameter) c.s_definition = *p.order_parameter;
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
      } else if (key == "group" || key == "replica") {
        c.parameters[key] = value;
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
        if (std::isinf(v))  // nan is a missing value; an infinite one is bad data
          throw DataError(where() + "column '" + columns[k] + "': '" + fields[k] + "' is not finite");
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
  c.S_drift_z = column("S_drift_z");
  c.k_drift_z = column("k_drift_z");
  for (auto [name, target] : {std::pair{"kinematic_ok", &c.kinematic_ok}, std::pair{"orientation_ok", &c.orientation_ok},
                              std::pair{"steady_ok", &c.steady_ok}}) {
    const std::vector<double> v = column(name);
    target->resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!(v[i] == 0 || v[i] == 1))
        throw DataError(file + ": column '" + std::string(name) + "' must be 0 or 1 (row " + std::to_string(i + 1) + ")");
      (*target)[i] = static_cast<std::uint8_t>(v[i]);
    }
  }
  if (c.name.empty()) c.name = file_stem_name(path);
  read_realisation(file, &c);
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
