// rodflow bench analyze TRAJ: speed of the full per-case analysis (streaming the trajectory,
// accumulating every frame, reduce) in clump-frames per second, with the frame reading alone
// measured beside it; best of --repeat runs. With --baseline SCRIPT --dump DUMP it also runs, in
// the same run, the numpy baseline of issue 4 (../shared/bench/numpy_dump_baseline.py: parse the
// dump, rebuild clumps, per-frame S and v(z)) and prints its clump-frames/s and the ratio.
// Not a test.
#include <cstdio>
#include <cstdlib>
#include <regex>

#include "commands.h"
#include "rodflow/analysis/case_analysis.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::tools {

void register_bench_analyze(CLI::App& bench) {
  struct Options {
    std::string trajectory, baseline, dump, python = "/usr/bin/python3";
    int repeat = 3;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand("analyze", "Speed of `rodflow analyze` on a trajectory (clump-frames/s)");
  cmd->add_option("trajectory", opt->trajectory, "trajectory .h5")->required()->check(CLI::ExistingFile);
  cmd->add_option("--repeat", opt->repeat, "runs of each measurement (the best is shown)")->check(CLI::PositiveNumber);
  cmd->add_option("--baseline", opt->baseline, "numpy baseline script to time beside (needs --dump)")->check(CLI::ExistingFile);
  cmd->add_option("--dump", opt->dump, "the LIGGGHTS dump the baseline parses (the one TRAJ was imported from)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--python", opt->python, "interpreter for the baseline (with numpy)")->capture_default_str();
  cmd->callback([opt] {
    schema::TrajectoryReader reader(opt->trajectory);
    const double work = static_cast<double>(reader.frames()) * static_cast<double>(reader.header().bodies());
    double read_best = 1e300, full_best = 1e300;
    double checksum = 0.0;
    for (int k = 0; k < opt->repeat; ++k) {
      const Stopwatch read_clock;
      reader.for_each(0, reader.frames(), [&](const schema::Frame& f) { checksum += f.position[2]; });
      read_best = std::min(read_best, read_clock.seconds());
      const Stopwatch full_clock;
      analysis::AnalysisOptions o;
      analysis::CaseAnalysis a(reader.header(), reader.times(), o);
      reader.for_each(0, reader.frames(), [&](const schema::Frame& f) { a.accumulate(f); });
      const analysis::CaseResult r = a.reduce();
      checksum += r.global.window_frames;
      full_best = std::min(full_best, full_clock.seconds());
    }
    std::printf("read frames only      %12.0f clump-frames/s  (%zu frames x %zu bodies, best %.4f s)\n", work / read_best,
                reader.frames(), reader.header().bodies(), read_best);
    std::printf("full analysis         %12.0f clump-frames/s  (read + accumulate + reduce, best %.4f s)\n",
                work / full_best, full_best);
    std::printf("analysis without I/O  %12.0f clump-frames/s  (checksum %.6g)\n",
                full_best > read_best ? work / (full_best - read_best) : 0.0, checksum);
    if (opt->baseline.empty() || opt->dump.empty()) return;
    // The baseline prints "frames F clumps C S_last s seconds T"; best of --repeat runs.
    const std::regex line(R"(frames (\d+) clumps (\d+) .*seconds ([0-9.eE+-]+))");
    double base_best = 1e300, base_work = 0.0;
    for (int k = 0; k < opt->repeat; ++k) {
      const std::string cmdline = "'" + opt->python + "' '" + opt->baseline + "' '" + opt->dump + "' 2>&1";
      FILE* pipe = popen(cmdline.c_str(), "r");
      if (!pipe) throw DataError("cannot run the baseline: " + cmdline);
      std::string out;
      char buf[4096];
      while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
      const int status = pclose(pipe);
      std::smatch m;
      if (status != 0 || !std::regex_search(out, m, line)) throw DataError("the baseline failed: " + out);
      base_work = std::stod(m[1]) * std::stod(m[2]);
      base_best = std::min(base_best, std::stod(m[3]));
    }
    std::printf("numpy baseline        %12.0f clump-frames/s  (parse dump + clumps + per-frame S, v(z); best %.4f s)\n",
                base_work / base_best, base_best);
    std::printf("full analysis / baseline: %.1fx (the analysis reads the imported trajectory; the baseline parses text)\n",
                (work / full_best) / (base_work / base_best));
  });
}

}  // namespace rodflow::tools
