// Progress display of a long command (`rodflow simulate`, `import`, `reproduce`) on standard error,
// in one of three modes: on a terminal the live display (one line redrawn in place at every
// update), otherwise (a batch log, a file) one plain line per `interval` seconds of wall clock,
// and nothing with --quiet. The commands build their line; this decides when it is written and
// how (ProgressMeter), and runs a callback at a fixed period for commands whose work happens in
// children (Ticker).
#pragma once
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace rodflow {

enum class ProgressMode { kLive, kLines, kQuiet };
std::string to_string(ProgressMode mode);  // live | lines | quiet
ProgressMode progress_mode_from_string(const std::string& text);  // throws UsageError

// --quiet wins; else the live display on a terminal, lines elsewhere.
ProgressMode progress_mode(bool quiet, bool terminal);
// kLive when standard error is a terminal (isatty(2)), unless quiet.
ProgressMode stderr_progress_mode(bool quiet);

// The default wall-clock interval of progress lines (--progress-interval), seconds.
inline constexpr double kDefaultProgressInterval = 30.0;

struct ProgressOptions {
  ProgressMode mode = ProgressMode::kLines;
  double interval = kDefaultProgressInterval;  // seconds between lines (kLines)
  // Monotonic seconds; unset: std::chrono::steady_clock.
  std::function<double()> clock;
  // Writes raw text (the live display's "\r...\033[K"); unset: standard error, flushed.
  std::function<void(std::string_view)> write;

  // Messages name the field (interval: --progress-interval).
  bool IsValid(std::string* why) const;
};

// Not thread-safe: one caller at a time (the runner serialises its own).
class ProgressMeter {
 public:
  explicit ProgressMeter(ProgressOptions options);  // throws UsageError when invalid
  // A new state: written now in live mode; in lines mode when `interval` has passed since the
  // last line (or since construction, for the first). `line` is only called when it is written.
  void update(const std::function<std::string()>& line);
  // A line that must be seen (a notice, a warning), in every mode: clears the live line first.
  void notice(const std::string& line);
  // Ends the live line (a newline after it), so that what follows starts a clean line.
  void finish();
  int lines_written() const { return lines_; }
  ProgressMode mode() const { return options_.mode; }

 private:
  void write(std::string_view text) const;
  ProgressOptions options_;
  double last_ = 0;
  bool live_shown_ = false;
  int lines_ = 0;
};

// Calls `tick` every `period` seconds on its own thread until destroyed (joins; a tick in progress
// finishes). For progress lines of work that runs in child processes.
class Ticker {
 public:
  Ticker(double period, std::function<void()> tick);
  ~Ticker();
  Ticker(const Ticker&) = delete;
  Ticker& operator=(const Ticker&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace rodflow
