// The speed of the LIGGGHTS dump import (see import_speed.h).
#include "rodflow/bench/import_speed.h"

#include <cstdio>
#include <filesystem>

#include "rodflow/bench/host.h"
#include "rodflow/bench/report_section.h"
#include "rodflow/bench/work_directory.h"
#include "rodflow/common/error.h"

namespace rodflow::bench {

ImportTiming best_import(const io::ImportOptions& o, int repeat) {
  ImportTiming best;
  for (int k = 0; k < repeat; ++k) {
    const double cpu0 = process_cpu_seconds();
    const io::ImportSummary s = io::import_liggghts(o);
    const double cpu = process_cpu_seconds() - cpu0;
    if (s.seconds < best.seconds) best = {s.seconds, cpu, s};
    if (!o.output.empty()) std::filesystem::remove(o.output);
  }
  return best;
}

std::string import_speed_line(const std::string& what, const ImportTiming& b) {
  return strprintf("%-34s %8.1f MB/s  %8.1f frames/s  (%.1f MB, %zu frames x %zu bodies; best of runs: %.3f s wall, %.3f s CPU)\n",
                what.c_str(), static_cast<double>(b.summary.text_bytes) / b.seconds / 1e6,
                static_cast<double>(b.summary.frames_parsed) / b.seconds, static_cast<double>(b.summary.text_bytes) / 1e6,
                b.summary.frames_parsed, b.summary.bodies, b.seconds, b.cpu_seconds);
}

bool ImportSpeedOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (inputs.empty()) return fail("inputs must name at least one dump file");
  if (repeat < 1) return fail("repeat must be >= 1");
  if (gzip < 0 || gzip > 9) return fail("gzip must be in 0..9");
  if (threads < 0) return fail("threads must be >= 0");
  return true;
}

std::string run_import_speed(const ImportSpeedOptions& opt, const std::string& command_line) {
  std::string why;
  if (!opt.IsValid(&why)) throw UsageError("bench import: " + why);
  io::ImportOptions o;
  for (const auto& p : opt.inputs) o.inputs.emplace_back(p);
  o.clumps.spheres_per_clump = opt.spheres_per_clump;
  o.threads = opt.threads;
  o.dt = 1.0;
  o.warn = [](const std::string&) {};
  o.command_line = command_line;
  std::string out = import_speed_line("parse + clumps (no output)", best_import(o, opt.repeat));
  const WorkDirectory work({}, "rodflow-bench-import", false);
  o.output = work.path() / "import.h5";
  o.write.gzip_level = opt.gzip;
  out += import_speed_line("full import (gzip " + std::to_string(opt.gzip) + ", sha256)", best_import(o, opt.repeat));
  return out;
}

}  // namespace rodflow::bench
