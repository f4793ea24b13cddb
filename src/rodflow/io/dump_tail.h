// The timestep of the last frame of a set of dump files, read from the end of the last file
// alone (for `rodflow analyze` on dumps, which needs the time of the last frame before the first
// one is analysed, so that it can analyse frames while the rest are still being read).
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace rodflow::io {

// The last frame's timestep when it can be told for sure without reading the files through: the
// last file (of files, in import order) is plain text ending in a newline, and its last
// "ITEM: TIMESTEP" starts a frame whose "ITEM: ATOMS" block has exactly NUMBER OF ATOMS rows
// after it, within the file's last 64 MB. nullopt otherwise (a gzip file, a truncated frame,
// anything unusual): the caller then reads every frame first.
std::optional<std::int64_t> last_timestep_hint(const std::vector<std::filesystem::path>& files);

}  // namespace rodflow::io
