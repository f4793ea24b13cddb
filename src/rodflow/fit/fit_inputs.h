// The cases of one `rodflow fit` run: a manifest (TOML) naming case files with optional
// overrides, and the loading of every case file (fit/case_reader.h) with the overrides applied,
// unique names checked and each input's SHA-256 and size recorded for the provenance.
//
// Manifest, paths relative to the manifest's folder:
//   cases = ["R1.analysis.h5", "R2.analysis.h5"]     # and/or (these come first)
//   [[case]]
//   file = "published/R4.csv"
//   name = "R4"            # optional: overrides the file's case name
//   aspect_ratio = 4.0     # optional: overrides the file's R
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "rodflow/fit/case_profile.h"
#include "rodflow/fit/fit_result_file.h"

namespace rodflow::fit {

struct CaseInput {
  std::filesystem::path file;
  std::string name;                            // override, "" for the file's
  double aspect_ratio = CaseProfile::kUnknown;  // override, NaN for the file's
};

// Throws DataError naming the manifest (and line) for bad TOML, unknown keys, wrong types.
std::vector<CaseInput> read_fit_manifest(const std::filesystem::path& path);

struct LoadedCases {
  std::vector<CaseProfile> cases;
  std::vector<FitInputRecord> inputs;  // path, sha256, bytes of each file, in order
};
// Reads every case file; throws DataError naming the file (bad file, or a case name that is
// also another file's).
LoadedCases load_cases(const std::vector<CaseInput>& inputs);

}  // namespace rodflow::fit
