// DumpPipeline: the frames, warnings, dropped frames and first error of several files come out
// as DumpReader::next gives them, whatever the thread count and whether next() waits or parses
// frames itself (and it does parse them when the workers lag); the import built on it writes the
// same trajectory with 1 and 3 workers (also with centres followed between frames); stop()
// returns once no job runs.
#include "rodflow/io/dump_pipeline.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "io/dump_fixtures.h"
#include "rodflow/common/error.h"
#include "rodflow/io/liggghts_import.h"
#include "rodflow/schema/h5md_file.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

namespace fs = std::filesystem;

struct Collected {
  std::vector<DumpFrame> frames;
  std::vector<std::string> warnings;
  std::string error;
  std::size_t dropped = 0;
};

Collected serial(const std::vector<fs::path>& files) {
  Collected c;
  try {
    for (const auto& p : files) {
      DumpReader r(p, [&](const std::string& w) { c.warnings.push_back(w); });
      DumpFrame f;
      while (r.next(f)) c.frames.push_back(f);
      c.dropped += r.frames_dropped();
    }
  } catch (const DataError& e) {
    c.error = e.what();
  }
  return c;
}

Collected pipelined(const std::vector<fs::path>& files, int threads, NextCaller caller) {
  Collected c;
  DumpPipeline p(files, [&](const std::string& w) { c.warnings.push_back(w); }, threads, caller);
  try {
    if (DumpSlot* s = p.next()) c.frames.push_back(s->frame);  // the first before start(), as the import
    p.start([](DumpSlot& s) { s.built.step = s.frame.step; });
    while (DumpSlot* s = p.next()) {
      EXPECT_EQ(s->built.step, s->frame.step);  // the job ran on it
      c.frames.push_back(s->frame);
    }
  } catch (const DataError& e) {
    c.error = e.what();
  }
  c.dropped = p.dropped();
  return c;
}

void expect_same(const Collected& a, const Collected& b) {
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.dropped, b.dropped);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    const DumpFrame &x = a.frames[k], &y = b.frames[k];
    EXPECT_EQ(x.file, y.file);
    EXPECT_EQ(x.line, y.line);
    EXPECT_EQ(x.step, y.step);
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.x, y.x);  // parsed by the same code: bit for bit
    EXPECT_EQ(x.v, y.v);
    EXPECT_EQ(x.image, y.image);
  }
}

// Three files of frames; the second ends in a truncated frame, the third holds a bad row later on.
std::vector<fs::path> write_files(const test::TempDir& dir, bool bad_row) {
  auto scene = test::make_scene(3, 20);
  std::vector<std::string> text(3);
  for (int k = 0; k < 12; ++k) {
    text[static_cast<std::size_t>(k / 4)] += test::dump_frame(scene, 1000 + 10 * k, {});
    test::advance(scene, 0.01);
  }
  const std::string last = test::dump_frame(scene, 2000, {});
  text[1] += last.substr(0, last.size() / 2);  // cut inside the rows
  if (bad_row) {
    const std::size_t at = text[2].find("ITEM: ATOMS", text[2].size() / 2);
    const std::size_t row = text[2].find('\n', at) + 1;
    text[2].insert(row, "x");
  }
  std::vector<fs::path> files;
  for (std::size_t i = 0; i < 3; ++i) {
    files.push_back(dir / ("dump." + std::to_string(i) + ".txt"));
    if (i == 1)
      test::write_gz(files.back(), text[i]);
    else
      test::write_file(files.back(), text[i]);
  }
  return files;
}

TEST(DumpPipeline, FramesWarningsAndDroppedFramesAsTheSerialReader) {
  test::TempDir dir;
  const auto files = write_files(dir, false);
  const Collected reference = serial(files);
  ASSERT_EQ(reference.frames.size(), 12u);
  ASSERT_EQ(reference.warnings.size(), 1u);  // the truncated frame
  EXPECT_EQ(reference.dropped, 1u);
  for (NextCaller caller : {NextCaller::kWaits, NextCaller::kParses})
    for (int threads : {0, 1, 2, 3}) {
      SCOPED_TRACE(threads);
      expect_same(pipelined(files, threads, caller), reference);
    }
}

// With kParses, next() parses the frames the one slow worker has not taken yet; with kWaits it
// leaves them all to the worker.
TEST(DumpPipeline, NextParsesWaitingFramesWhenAskedTo) {
  test::TempDir dir;
  const auto files = write_files(dir, false);
  const Collected reference = serial(files);
  const std::thread::id caller_thread = std::this_thread::get_id();
  for (NextCaller caller : {NextCaller::kWaits, NextCaller::kParses}) {
    Collected c;
    std::atomic<int> by_caller{0};
    DumpPipeline p(files, [&](const std::string& w) { c.warnings.push_back(w); }, 1, caller);
    if (DumpSlot* s = p.next()) c.frames.push_back(s->frame);
    p.start([&](DumpSlot& s) {
      s.built.step = s.frame.step;
      if (std::this_thread::get_id() == caller_thread)
        ++by_caller;
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the worker lags
    });
    while (DumpSlot* s = p.next()) {
      EXPECT_EQ(s->built.step, s->frame.step);
      c.frames.push_back(s->frame);
    }
    c.dropped = p.dropped();
    expect_same(c, reference);
    if (caller == NextCaller::kParses)
      EXPECT_GT(by_caller.load(), 0) << "next() never parsed a frame itself";
    else
      EXPECT_EQ(by_caller.load(), 0);
  }
}

TEST(DumpPipeline, FirstErrorAsTheSerialReader) {
  test::TempDir dir;
  const auto files = write_files(dir, true);
  const Collected reference = serial(files);
  ASSERT_FALSE(reference.error.empty());
  EXPECT_NE(reference.error.find("dump.2.txt:"), std::string::npos) << reference.error;
  for (NextCaller caller : {NextCaller::kWaits, NextCaller::kParses})
    for (int threads : {1, 3}) {
      SCOPED_TRACE(threads);
      expect_same(pipelined(files, threads, caller), reference);
    }
}

// Regression: the import's workers ran on into a ClumpBuilder that the error leaving the import
// (a full disk) had destroyed, and crashed (signal 11 in 4 of 40 imports onto a full 2 MB tmpfs
// beside a second process). stop() returns only once no job runs any more.
TEST(DumpPipeline, StopWaitsForTheJobsRunning) {
  test::TempDir dir;
  const auto files = write_files(dir, false);
  for (int threads : {1, 3}) {
    std::atomic<int> running{0}, finished{0};
    {
      DumpPipeline p(files, nullptr, threads);
      ASSERT_NE(p.next(), nullptr);
      p.start([&](DumpSlot&) {
        ++running;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        ++finished;
      });
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (running == 0 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
      ASSERT_GT(running.load(), 0) << "no job started";
      p.stop();
      EXPECT_EQ(finished.load(), running.load()) << threads << " workers: a job still ran after stop()";
      const int after = finished;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      EXPECT_EQ(finished.load(), after) << "a job started after stop()";
    }  // the destructor after stop(): nothing left to join
  }
}

TEST(DumpPipeline, ImportWritesTheSameTrajectoryWithOneAndThreeWorkers) {
  // The shipped simple-shear dump: periodic y without iy, so centres are followed between frames
  // (ClumpBuilder::finish, in order).
  test::TempDir dir;
  std::vector<schema::TrajectoryReader> readers;
  for (int threads : {1, 3}) {
    ImportOptions o;
    o.inputs = {test::shipped("ss")};
    o.output = dir / ("t" + std::to_string(threads) + ".h5");
    o.dt = 2e-5;
    o.threads = threads;
    o.warn = [](const std::string&) {};
    const ImportSummary s = import_liggghts(o);
    EXPECT_EQ(s.frames, 30u);
    readers.emplace_back(o.output);
  }
  ASSERT_EQ(readers[0].frames(), readers[1].frames());
  for (std::size_t k = 0; k < readers[0].frames(); ++k) {
    const schema::Frame a = readers[0].read(k), b = readers[1].read(k);
    EXPECT_EQ(a.position, b.position) << k;
    EXPECT_EQ(a.image, b.image) << k;
    EXPECT_EQ(a.orientation, b.orientation) << k;
    EXPECT_EQ(a.velocity, b.velocity) << k;
    EXPECT_EQ(a.observables, b.observables) << k;
  }
}

}  // namespace
}  // namespace rodflow::io
