// The progress display (src/rodflow/common/progress.h): lines at a fixed interval of a fake
// clock, the live line redrawn and cleared, quiet silence, the ticker; and the lines of a real
// short `rodflow simulate` whose stderr is not a terminal.
#include <gtest/gtest.h>

#include <atomic>
#include <regex>
#include <string>
#include <thread>

#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/progress.h"
#include "test_util.h"

namespace rodflow {
namespace {

struct Fake {
  double now = 0;
  std::string text;
  int built = 0;  // how often a line was built
  ProgressOptions options(ProgressMode mode, double interval) {
    ProgressOptions o;
    o.mode = mode;
    o.interval = interval;
    o.clock = [this] { return now; };
    o.write = [this](std::string_view t) { text.append(t); };
    return o;
  }
  std::function<std::string()> line(const std::string& s) {
    return [this, s] {
      ++built;
      return s;
    };
  }
};

TEST(ProgressMeter, LinesModeWritesOneLinePerIntervalOfTheClock) {
  Fake f;
  ProgressMeter m(f.options(ProgressMode::kLines, 30));
  for (int second = 1; second <= 95; ++second) {  // an update every second for 95 s
    f.now = second;
    m.update(f.line("t=" + std::to_string(second)));
  }
  EXPECT_EQ(m.lines_written(), 3);  // at 30, 60, 90 s
  EXPECT_EQ(f.text, "t=30\nt=60\nt=90\n");
  EXPECT_EQ(f.built, 3) << "a line is only built when it is written";
  m.notice("rodflow: notice: x");
  m.finish();
  EXPECT_EQ(f.text, "t=30\nt=60\nt=90\nrodflow: notice: x\n") << "no live line to clear or end";
}

TEST(ProgressMeter, LiveModeRedrawsEveryUpdateAndClearsItForNotices) {
  Fake f;
  ProgressMeter m(f.options(ProgressMode::kLive, 30));
  m.update(f.line("a"));
  m.update(f.line("b"));
  m.notice("warning");
  m.update(f.line("c"));
  m.finish();
  EXPECT_EQ(f.text, "\ra\033[K\rb\033[K\r\033[Kwarning\n\rc\033[K\n");
  EXPECT_EQ(m.lines_written(), 0);
}

TEST(ProgressMeter, QuietWritesNoProgressButNotices) {
  Fake f;
  ProgressMeter m(f.options(ProgressMode::kQuiet, 1));
  for (int second = 1; second <= 10; ++second) {
    f.now = second;
    m.update(f.line("x"));
  }
  m.finish();
  EXPECT_EQ(f.text, "");
  EXPECT_EQ(f.built, 0);
  m.notice("rodflow: a warning");
  EXPECT_EQ(f.text, "rodflow: a warning\n");
}

TEST(ProgressMeter, ModeFromQuietAndTerminalAndIntervalChecked) {
  EXPECT_EQ(progress_mode(true, true), ProgressMode::kQuiet);
  EXPECT_EQ(progress_mode(false, true), ProgressMode::kLive);
  EXPECT_EQ(progress_mode(false, false), ProgressMode::kLines);
  for (ProgressMode mode : {ProgressMode::kLive, ProgressMode::kLines, ProgressMode::kQuiet})
    EXPECT_EQ(progress_mode_from_string(to_string(mode)), mode);
  EXPECT_THROW(progress_mode_from_string("loud"), UsageError);
  Fake f;
  std::string why;
  EXPECT_FALSE(f.options(ProgressMode::kLines, 0).IsValid(&why));
  EXPECT_NE(why.find("--progress-interval"), std::string::npos) << why;
  EXPECT_THROW(ProgressMeter(f.options(ProgressMode::kLines, -1)), UsageError);
}

TEST(Ticker, CallsItsTickAtItsPeriodUntilDestroyed) {
  std::atomic<int> ticks{0};
  {
    const Ticker t(0.01, [&] { ++ticks; });
    while (ticks.load() < 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const int at_stop = ticks.load();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(ticks.load(), at_stop) << "no tick after destruction";
}

// A 60-body CS cell of about 2 s of wall time (80000 steps), its stderr into a file (not a terminal).
TEST(ProgressCommand, SimulateWritesALineEveryIntervalWhenStderrIsAFileAndNoneWhenQuiet) {
  test::TempDir dir;
  const std::string scene = (dir / "s.toml").string();
  std::string out;
  ASSERT_EQ(test::run_rodflow("scene --preset cs --set lx=21 --set n_particles=60 --set kn=2e5 --set settle_time=0.5 "
                              "--set run_time=12 --set output_interval=0.05 -o " + scene, &out), 0) << out;
  const auto count_lines = [](const std::string& text) {
    const std::regex line(R"(rodflow simulate: \[\w+\] t = [0-9.]+ / [0-9.]+  \S+ steps/s  ETA \d+ s  max overlap \S+)");
    return std::distance(std::sregex_iterator(text.begin(), text.end(), line), std::sregex_iterator());
  };
  const Stopwatch clock;
  ASSERT_EQ(test::run_rodflow("simulate " + scene + " -o " + (dir / "t.h5").string() +
                              " --threads 1 --progress-interval 0.2", &out), 0) << out;
  const double wall = clock.seconds();
  const auto lines = count_lines(out);
  EXPECT_GE(lines, 2) << out;
  EXPECT_LE(lines, static_cast<long>(wall / 0.2) + 1) << "at most one line per interval\n" << out;
  ASSERT_EQ(test::run_rodflow("simulate " + scene + " -o " + (dir / "q.h5").string() + " --threads 1 --quiet", &out),
            0) << out;
  EXPECT_EQ(count_lines(out), 0) << out;
  EXPECT_EQ(out.find("\r"), std::string::npos) << "no live display off a terminal";
}

}  // namespace
}  // namespace rodflow
