// SHA-256 (FIPS 180-4) of a byte string or a file, as 64 lowercase hex digits: provenance of
// the inputs of every trajectory, analysis and report.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace rodflow {

std::string sha256_hex(std::string_view bytes);
// Streams the file; throws DataError when it cannot be read.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace rodflow
