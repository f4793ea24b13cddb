// Progress display: live on a terminal, a line per interval elsewhere, nothing when quiet
// (progress.h).
#include "rodflow/common/progress.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "rodflow/common/error.h"

namespace rodflow {

std::string to_string(ProgressMode mode) {
  switch (mode) {
    case ProgressMode::kLive: return "live";
    case ProgressMode::kLines: return "lines";
    case ProgressMode::kQuiet: return "quiet";
  }
  return "lines";
}

ProgressMode progress_mode_from_string(const std::string& text) {
  if (text == "live") return ProgressMode::kLive;
  if (text == "lines") return ProgressMode::kLines;
  if (text == "quiet") return ProgressMode::kQuiet;
  throw UsageError("progress mode '" + text + "': expected live, lines or quiet");
}

ProgressMode progress_mode(bool quiet, bool terminal) {
  if (quiet) return ProgressMode::kQuiet;
  return terminal ? ProgressMode::kLive : ProgressMode::kLines;
}

ProgressMode stderr_progress_mode(bool quiet) { return progress_mode(quiet, isatty(STDERR_FILENO) == 1); }

bool ProgressOptions::IsValid(std::string* why) const {
  if (!(interval > 0) || !std::isfinite(interval)) {
    if (why) *why = "progress interval must be a positive number of seconds (--progress-interval)";
    return false;
  }
  return true;
}

ProgressMeter::ProgressMeter(ProgressOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) throw UsageError(why);
  if (!options_.clock) {
    const auto start = std::chrono::steady_clock::now();
    options_.clock = [start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  }
  last_ = options_.clock();
}

void ProgressMeter::write(std::string_view text) const {
  if (options_.write) {
    options_.write(text);
    return;
  }
  std::fwrite(text.data(), 1, text.size(), stderr);
  std::fflush(stderr);
}

void ProgressMeter::update(const std::function<std::string()>& line) {
  switch (options_.mode) {
    case ProgressMode::kQuiet: return;
    case ProgressMode::kLive:
      write("\r" + line() + "\033[K");
      live_shown_ = true;
      return;
    case ProgressMode::kLines: {
      const double now = options_.clock();
      if (now - last_ < options_.interval) return;
      last_ = now;
      write(line() + "\n");
      ++lines_;
      return;
    }
  }
}

void ProgressMeter::notice(const std::string& line) {
  if (live_shown_) write("\r\033[K");
  live_shown_ = false;
  write(line + "\n");
}

void ProgressMeter::finish() {
  if (live_shown_) write("\n");
  live_shown_ = false;
}

Ticker::Ticker(double period, std::function<void()> tick) {
  const auto every = std::chrono::duration<double>(period);
  thread_ = std::thread([this, every, tick = std::move(tick)] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, every, [this] { return stop_; })) {
      lock.unlock();
      tick();
      lock.lock();
    }
  });
}

Ticker::~Ticker() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

}  // namespace rodflow
