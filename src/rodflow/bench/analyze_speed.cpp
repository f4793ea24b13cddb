// The speed of the per-case analysis (see analyze_speed.h).
#include "rodflow/bench/analyze_speed.h"

#include <algorithm>
#include <cstdio>
#include <regex>

#include "rodflow/analysis/case_analysis.h"
#include "rodflow/bench/host.h"
#include "rodflow/bench/report_section.h"
#include "rodflow/bench/work_directory.h"
#include "rodflow/common/child_process.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::bench {

bool AnalyzeSpeedOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (trajectory.empty() && dump.empty()) return fail("trajectory must be given (or dump, for the dump-to-answer time)");
  if (repeat < 1) return fail("repeat must be >= 1");
  return true;
}

BaselineTiming parse_baseline_output(const std::string& output) {
  static const std::regex summary(R"(frames (\d+) clumps (\d+) .*seconds ([0-9.eE+-]+))");
  std::smatch m;
  if (!std::regex_search(output, m, summary))
    throw DataError("bench analyze: the baseline printed no 'frames F clumps C ... seconds T' line: " + output);
  return {std::stod(m[1]) * std::stod(m[2]), std::stod(m[3])};
}

namespace {

BaselineTiming best_baseline(const AnalyzeSpeedOptions& o, double* wall) {
  BaselineTiming base{0, 1e300};
  *wall = 1e300;
  for (int k = 0; k < o.repeat; ++k) {
    const process::ChildResult r = process::run_checked({o.python, o.baseline, o.dump}, "bench analyze: the baseline");
    const BaselineTiming t = parse_baseline_output(r.stdout_text);
    base = {t.clump_frames, std::min(base.seconds, t.seconds)};
    *wall = std::min(*wall, r.wall_seconds);
  }
  return base;
}

// `rodflow analyze DUMP` as the user runs it, from the dump to the analysis file.
std::string dump_to_answer(const AnalyzeSpeedOptions& o) {
  const WorkDirectory work({}, "rodflow-bench-analyze", false);
  std::vector<std::string> argv{"rodflow", "analyze", o.dump, "-o", (work.path() / "analysis.h5").string()};
  argv.insert(argv.end(), o.analyze_args.begin(), o.analyze_args.end());
  process::ChildOptions child;
  child.program = o.rodflow.empty() ? std::filesystem::path(process::self_executable()) : std::filesystem::path(o.rodflow);
  child.stderr_file = work.path() / "analyze.stderr";
  double wall = 1e300, cpu = 0;
  for (int k = 0; k < o.repeat; ++k) {
    const double cpu0 = children_cpu_seconds();
    const process::ChildResult r = process::run_checked(argv, "bench analyze: rodflow analyze on the dump", child);
    const double c = children_cpu_seconds() - cpu0;
    if (r.wall_seconds < wall) wall = r.wall_seconds, cpu = c;
  }
  std::string out = strprintf("dump to answer        rodflow analyze DUMP: %.3f s wall, %.3f s CPU (best of %d; parse, "
                              "clumps and analysis in memory, no trajectory file)\n",
                              wall, cpu, o.repeat);
  if (o.baseline.empty()) return out;
  double base_wall = 0;
  const BaselineTiming base = best_baseline(o, &base_wall);
  out += strprintf("numpy baseline        %.3f s (its own timing, without the interpreter's start; %.3f s as a "
                   "process; best of %d)\n",
                   base.seconds, base_wall, o.repeat);
  out += strprintf("dump to answer / baseline: %.1fx (baseline %.3f s / rodflow analyze DUMP %.3f s wall; by CPU "
                   "%.1fx)\n",
                   base.seconds / wall, base.seconds, wall, cpu > 0 ? base.seconds / cpu : 0.0);
  return out;
}

}  // namespace

std::string run_analyze_speed(const AnalyzeSpeedOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw UsageError("bench analyze: " + why);
  if (o.trajectory.empty()) return dump_to_answer(o);
  schema::TrajectoryReader reader(o.trajectory);
  const double work = static_cast<double>(reader.frames()) * static_cast<double>(reader.header().bodies());
  double read_best = 1e300, full_best = 1e300;
  double checksum = 0.0;
  for (int k = 0; k < o.repeat; ++k) {
    const Stopwatch read_clock;
    reader.for_each(0, reader.frames(), [&](const schema::Frame& f) { checksum += f.position[2]; });
    read_best = std::min(read_best, read_clock.seconds());
    const Stopwatch full_clock;
    analysis::AnalysisOptions options;
    analysis::CaseAnalysis a(reader.header(), reader.times(), options);
    reader.for_each(0, reader.frames(), [&](const schema::Frame& f) { a.accumulate(f); });
    const analysis::CaseResult r = a.reduce();
    checksum += static_cast<double>(r.global.window_frames);
    full_best = std::min(full_best, full_clock.seconds());
  }
  std::string out = strprintf("read frames only      %12.0f clump-frames/s  (%zu frames x %zu bodies, best %.4f s)\n",
                              work / read_best, reader.frames(), reader.header().bodies(), read_best);
  out += strprintf("full analysis         %12.0f clump-frames/s  (read + accumulate + reduce, best %.4f s)\n",
              work / full_best, full_best);
  out += strprintf("analysis without I/O  %12.0f clump-frames/s  (checksum %.6g)\n",
              full_best > read_best ? work / (full_best - read_best) : 0.0, checksum);
  if (o.dump.empty()) return out;
  if (o.baseline.empty()) return out + dump_to_answer(o);
  double base_wall = 0;
  const BaselineTiming base = best_baseline(o, &base_wall);
  out += strprintf("numpy baseline        %12.0f clump-frames/s  (parse dump + clumps + per-frame S, v(z); best %.4f s)\n",
              base.clump_frames / base.seconds, base.seconds);
  out += strprintf("full analysis / baseline: %.1fx (the analysis reads the imported trajectory; the baseline parses text)\n",
              (work / full_best) / (base.clump_frames / base.seconds));
  out += dump_to_answer(o);
  return out;
}

}  // namespace rodflow::bench
