// Shipped-data lookup: where the datasets directory (campaigns/*.toml manifests, liggghts/ dumps)
// is found at run time, with no source path compiled into the binary (docs/install.md, "Data
// lookup"). First match wins:
//   1. a directory given explicitly (a command's --data DIR), else $RODFLOW_DATA when set;
//   2. <directory of the running executable>/../share/rodflow: the installed layout
//      (P/bin/rodflow next to P/share/rodflow/datasets); a build tree mirrors it, since CMake
//      links <build>/share/rodflow/datasets to the source datasets at configure time.
// A directory counts when it holds datasets/ (a source tree or share/rodflow), or when it is a
// datasets directory itself (holds campaigns/).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rodflow {

// The inputs of the lookup, separated from the process so that tests can give their own.
struct DataSearch {
  std::optional<std::filesystem::path> given;       // --data DIR, or $RODFLOW_DATA
  std::string given_source;                         // how it was given, for messages: "--data", "RODFLOW_DATA"
  std::optional<std::filesystem::path> executable;  // the running binary (/proc/self/exe)
};

// The datasets directory inside dir: dir/datasets when it exists, else dir itself when it holds
// campaigns/; nullopt otherwise.
std::optional<std::filesystem::path> datasets_in(const std::filesystem::path& dir);

// The lookup above. A given directory that holds no datasets is an error (no silent fallback):
// throws DataError naming it and its source; nothing found throws DataError listing the places
// searched and how to set RODFLOW_DATA.
std::filesystem::path find_data_directory(const DataSearch& search);

// The running executable (/proc/self/exe resolved), or nullopt where it cannot be read.
std::optional<std::filesystem::path> executable_path();

// find_data_directory for this process: given (when not empty), else $RODFLOW_DATA, then the
// executable's share/rodflow; the result with symbolic links resolved.
std::filesystem::path data_directory(const std::filesystem::path& given = {});

}  // namespace rodflow
