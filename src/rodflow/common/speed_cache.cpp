// The cached minimal_dem speed of this machine (speed_cache.h).
#include "rodflow/common/speed_cache.h"

#include <unistd.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "rodflow/common/atomic_output.h"
#include "rodflow/common/input_file.h"

namespace rodflow {

namespace fs = std::filesystem;

fs::path dem_speed_cache_path() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return fs::path(xdg) / "rodflow" / "dem_speed.json";
  const char* home = std::getenv("HOME");
  if (home && *home) return fs::path(home) / ".cache" / "rodflow" / "dem_speed.json";
  return {};
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

void write_dem_speed(const fs::path& path, const DemSpeed& s) {
  nlohmann::ordered_json j;
  j["host"] = s.host;
  j["threads"] = s.threads;
  j["grain_sphere_steps_per_second"] = s.rate;
  j["clumps"] = s.clumps;
  j["date"] = s.date;
  if (s.liggghts_ranks > 0 && s.liggghts_rate > 0) {
    j["liggghts_ranks"] = s.liggghts_ranks;
    j["liggghts_grain_sphere_steps_per_second"] = s.liggghts_rate;
  }
  fs::create_directories(path.parent_path());
  write_text_atomically(path, j.dump(2) + "\n");
}

std::optional<DemSpeed> read_dem_speed(const fs::path& path) {
  std::error_code ec;
  if (path.empty() || !fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_input_file(path));
    DemSpeed s;
    s.host = j.value("host", "");
    s.threads = j.value("threads", 1);
    s.rate = j.value("grain_sphere_steps_per_second", 0.0);
    s.clumps = j.value("clumps", 0);
    s.date = j.value("date", "");
    s.liggghts_ranks = j.value("liggghts_ranks", 0);
    s.liggghts_rate = j.value("liggghts_grain_sphere_steps_per_second", 0.0);
    if (!(s.liggghts_rate > 0) || s.liggghts_ranks < 1) {  // no LIGGGHTS row (or a bad one): none
      s.liggghts_ranks = 0;
      s.liggghts_rate = 0;
    }
    if (!(s.rate > 0) || s.threads < 1) return std::nullopt;
    return s;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace rodflow
