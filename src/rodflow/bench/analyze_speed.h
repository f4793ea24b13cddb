// `rodflow bench analyze`: the speed of the full per-case analysis (analysis/case_analysis.h:
// streaming the trajectory, accumulating every frame, reduce) in clump-frames per second, with
// the frame reading alone measured beside it; best of several runs. Optionally a baseline
// script (a numpy reimplementation that parses the LIGGGHTS dump, rebuilds the clumps and
// computes per-frame S and v(z), printing "frames F clumps C ... seconds T") is run in the same
// session and its clump-frames/s and the ratio printed.
//
// With --dump, also the dump-to-answer time: `rodflow analyze DUMP -o OUT` run as a child process
// (the dump parsed and its clumps built in memory, no trajectory file; wall and CPU seconds,
// best of the runs) against the baseline's own time on the same dump in the same run, and the
// ratio baseline / rodflow. The trajectory is then optional.
#pragma once
#include <string>
#include <vector>

namespace rodflow::bench {

struct AnalyzeSpeedOptions {
  std::string trajectory;  // "" : only the dump-to-answer measurement (needs dump)
  int repeat = 3;
  std::string baseline;  // script ("" : none); needs dump
  std::string dump;      // the dump the trajectory was imported from
  std::string python = "/usr/bin/python3";
  std::vector<std::string> analyze_args;  // added to `rodflow analyze DUMP` (e.g. --dt 2e-5)
  std::string rodflow;   // the rodflow binary for the dump-to-answer run ("" : this one)
  bool IsValid(std::string* why) const;  // the message names the field
};

struct BaselineTiming {
  double clump_frames = 0;  // frames x clumps it processed
  double seconds = 0;       // its own timing
};

// The baseline's summary line in its output; DataError naming the output when there is none.
BaselineTiming parse_baseline_output(const std::string& output);

// The lines the command prints.
std::string run_analyze_speed(const AnalyzeSpeedOptions& o);

}  // namespace rodflow::bench
