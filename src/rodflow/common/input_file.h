// Checks on the files a user names on the command line, with one message format everywhere:
// "PATH: <reason>", the reason being the system's (errno) text ("No such file or directory",
// "Permission denied") or "is a directory". Every such problem is a DataError (exit code 1),
// in every subcommand. Missing output directories are created, with one line saying so.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

namespace rodflow {

// Throws DataError "PATH: reason" unless path is a regular file this process can read.
void require_input_file(const std::filesystem::path& path);

// Reads a whole input file (after require_input_file). Throws DataError "PATH: reason".
std::string read_input_file(const std::filesystem::path& path);

// Makes sure the directory an output file goes into exists: creates it when missing and calls
// notice("created directory DIR for OUTPUT"); throws DataError "DIR: reason" when it cannot be
// created or is not a directory.
void prepare_output_directory(const std::filesystem::path& output,
                              const std::function<void(const std::string&)>& notice);

}  // namespace rodflow
