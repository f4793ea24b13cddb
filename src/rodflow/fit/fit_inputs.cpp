// The cases of one `rodflow fit` run (fit_inputs.h): manifest reader and case loading.
#include "rodflow/fit/fit_inputs.h"

#include <cmath>
#include <toml++/toml.h>

#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/fit/case_reader.h"

namespace rodflow::fit {

namespace fs = std::filesystem;

std::vector<CaseInput> read_fit_manifest(const fs::path& path) {
  toml::table t;
  try {
    t = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw DataError(path.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const fs::path base = path.parent_path();
  std::vector<CaseInput> out;
  for (const auto& [key, node] : t)
    if (key != "cases" && key != "case")
      throw DataError(path.string() + ": unknown key '" + std::string(key.str()) + "' (cases, [[case]])");
  // `cases` first, then the [[case]] tables, each in file order.
  for (const char* section : {"cases", "case"}) {
    const std::string key = section;
    const toml::node* found = t.get(key);
    if (!found) continue;
    const toml::node& node = *found;
    if (key == "cases") {
      const toml::array* a = node.as_array();
      if (!a) throw DataError(path.string() + ": 'cases' must be an array of file names");
      for (const auto& f : *a) {
        if (!f.is_string()) throw DataError(path.string() + ": 'cases' must hold file names (strings)");
        out.push_back({base / f.as_string()->get(), "", CaseProfile::kUnknown});
      }
    } else if (key == "case") {
      const toml::array* a = node.as_array();
      if (!a || !a->is_array_of_tables()) throw DataError(path.string() + ": 'case' must be [[case]] tables");
      for (const auto& entry : *a) {
        const toml::table& c = *entry.as_table();
        CaseInput in;
        for (const auto& [k, v] : c) {
          if (k == "file" && v.is_string()) {
            in.file = base / v.as_string()->get();
          } else if (k == "name" && v.is_string()) {
            in.name = v.as_string()->get();
          } else if (k == "aspect_ratio" && (v.is_floating_point() || v.is_integer())) {
            in.aspect_ratio = v.value<double>().value();
          } else {
            throw DataError(path.string() + ": [[case]] key '" + std::string(k.str()) +
                            "' is unknown or has the wrong type (file, name, aspect_ratio)");
          }
        }
        if (in.file.empty()) throw DataError(path.string() + ": a [[case]] has no 'file'");
        out.push_back(in);
      }
    }
  }
  return out;
}

LoadedCases load_cases(const std::vector<CaseInput>& inputs) {
  LoadedCases out;
  for (const CaseInput& in : inputs) {
    CaseProfile c = read_case_file(in.file);
    if (!in.name.empty()) c.name = in.name;
    if (!std::isnan(in.aspect_ratio)) c.aspect_ratio = in.aspect_ratio;
    c.validate();
    for (const auto& other : out.cases)
      if (other.name == c.name)
        throw DataError(c.source + ": case name '" + c.name + "' is also the name of " + other.source +
                        " (rename one in a manifest)");
    out.inputs.push_back({in.file.string(), sha256_file(in.file), static_cast<std::uint64_t>(fs::file_size(in.file))});
    out.cases.push_back(std::move(c));
  }
  return out;
}

}  // namespace rodflow::fit
