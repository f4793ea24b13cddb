// Frame selection of `rodflow export --frames`: a Python-like slice "start:stop:step" over the
// frames of a trajectory (0-based; negative start/stop count from the end; an omitted part takes
// Python's default; a lone integer "k" selects frame k). docs/export.md describes it.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rodflow::exporting {

struct FrameSlice {
  std::optional<long long> start;  // unset: 0
  std::optional<long long> stop;   // unset: the frame count
  long long step = 1;              // > 0
  bool single = false;             // "k": frame k only (start holds k)
};

// Parses "a:b:s", "a:b", ":", "k", ... ("" is every frame). Throws UsageError naming the
// option and the reason (not a number, a zero or negative step, too many colons).
FrameSlice parse_frame_slice(const std::string& text);

// The frames the slice selects among `frames`, in increasing order. Throws UsageError when the
// selection is empty (naming the slice, the file and its frame count) or a single index is out
// of range.
std::vector<std::size_t> select_frames(const FrameSlice& slice, std::size_t frames, const std::string& file);

// The slice as typed ("a:b:s" with omitted parts left empty).
std::string to_string(const FrameSlice& slice);

}  // namespace rodflow::exporting
