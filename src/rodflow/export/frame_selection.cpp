// Frame selection (frame_selection.h): Python slice semantics over frame indices.
#include "rodflow/export/frame_selection.h"

#include <algorithm>
#include <charconv>

#include "rodflow/common/error.h"

namespace rodflow::exporting {
namespace {

std::optional<long long> parse_part(const std::string& text, const std::string& part) {
  if (part.empty()) return std::nullopt;
  long long value = 0;
  const char* end = part.data() + part.size();
  const auto [ptr, ec] = std::from_chars(part.data(), end, value);
  if (ec != std::errc() || ptr != end)
    throw UsageError("--frames " + text + ": '" + part + "' is not an integer (expected start:stop:step)");
  return value;
}

// Python's slice index clamping for a positive step.
std::size_t clamp_index(long long index, std::size_t frames) {
  const long long n = static_cast<long long>(frames);
  if (index < 0) index += n;
  return static_cast<std::size_t>(std::clamp(index, 0LL, n));
}

}  // namespace

FrameSlice parse_frame_slice(const std::string& text) {
  std::vector<std::string> parts{""};
  for (char c : text) {
    if (c == ':')
      parts.emplace_back();
    else if (c != ' ')
      parts.back() += c;
  }
  if (parts.size() > 3) throw UsageError("--frames " + text + ": more than two ':' (expected start:stop:step)");
  FrameSlice slice;
  slice.start = parse_part(text, parts[0]);
  if (parts.size() == 1) {
    slice.single = slice.start.has_value();
    return slice;
  }
  slice.stop = parse_part(text, parts[1]);
  if (parts.size() == 3) {
    if (const auto step = parse_part(text, parts[2])) slice.step = *step;
    if (slice.step <= 0) throw UsageError("--frames " + text + ": the step must be a positive integer");
  }
  return slice;
}

std::vector<std::size_t> select_frames(const FrameSlice& slice, std::size_t frames, const std::string& file) {
  const long long n = static_cast<long long>(frames);
  std::vector<std::size_t> selected;
  if (slice.single) {
    const long long k = *slice.start < 0 ? *slice.start + n : *slice.start;
    if (k < 0 || k >= n)
      throw UsageError("--frames " + to_string(slice) + ": frame index out of range for " + file + " (" +
                       std::to_string(frames) + " frames, 0.." + std::to_string(n - 1) + ")");
    selected.push_back(static_cast<std::size_t>(k));
    return selected;
  }
  const std::size_t first = slice.start ? clamp_index(*slice.start, frames) : 0;
  const std::size_t last = slice.stop ? clamp_index(*slice.stop, frames) : frames;
  for (std::size_t i = first; i < last; i += static_cast<std::size_t>(slice.step)) selected.push_back(i);
  if (selected.empty())
    throw UsageError("--frames " + to_string(slice) + " selects no frame of " + file + " (" + std::to_string(frames) +
                     " frames)");
  return selected;
}

std::string to_string(const FrameSlice& slice) {
  const auto part = [](const std::optional<long long>& v) { return v ? std::to_string(*v) : std::string(); };
  if (slice.single) return part(slice.start);
  std::string text = part(slice.start) + ":" + part(slice.stop);
  if (slice.step != 1) text += ":" + std::to_string(slice.step);
  return text;
}

}  // namespace rodflow::exporting
