// The per-case analysis of any input (pipeline/case_input.h): the shipped CS dump gives the same
// results whether its frames come through a trajectory file written by the import, from memory
// (gzip: the last timestep cannot be read ahead) or as the import finishes them (plain text);
// either way each warning of the import is shown once.
#include "rodflow/pipeline/case_input.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::pipeline {
namespace {

namespace fs = std::filesystem;

const fs::path kDump = test::data_dir() / "liggghts" / "cs_clump_R2" / "dump.cs_clump.txt.gz";
constexpr double kDumpDt = 2e-5;  // the timing deck's time step

io::ImportOptions dump_options(const fs::path& dump) {
  io::ImportOptions o;
  o.inputs = {dump};
  o.dt = kDumpDt;
  o.warn = [](const std::string&) {};
  return o;
}

void write_plain_copy(const fs::path& gz, const fs::path& out) {
  gzFile f = gzopen(gz.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  std::ofstream o(out, std::ios::binary);
  char buf[1 << 16];
  for (int n; (n = gzread(f, buf, sizeof buf)) > 0;) o.write(buf, n);
  gzclose(f);
}

// Equal, number for number, a NaN (a slice without the value) matching a NaN.
::testing::AssertionResult same_numbers(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << a.size() << " vs " << b.size() << " values";
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))))
      return ::testing::AssertionFailure() << "value " << i << ": " << a[i] << " vs " << b[i];
  return ::testing::AssertionSuccess();
}

// Equal, number for number (the same frames in the same order: no tolerance).
void expect_same(const analysis::CaseResult& a, const analysis::CaseResult& b) {
  EXPECT_EQ(a.global.S, b.global.S);
  EXPECT_EQ(a.global.theta_bar, b.global.theta_bar);
  EXPECT_EQ(a.global.k, b.global.k);
  EXPECT_EQ(a.global.window_frames, b.global.window_frames);
  EXPECT_TRUE(same_numbers(a.profiles.z, b.profiles.z));
  EXPECT_TRUE(same_numbers(a.profiles.v, b.profiles.v));
  EXPECT_TRUE(same_numbers(a.profiles.omega_y, b.profiles.omega_y));
}

TEST(CaseInput, DumpsFromMemoryAsTheyComeAndThroughATrajectoryGiveTheSameResult) {
  test::TempDir dir;
  const analysis::AnalysisOptions options;
  // Through a trajectory file: the import writes it, the analysis reads it.
  io::ImportOptions save = dump_options(kDump);
  save.output = dir / "traj.h5";
  CaseInput from_memory{{}, save, {}};
  const CaseOutcome memory = analyze_case(from_memory, options);  // gzip: frames held in memory
  ASSERT_TRUE(fs::exists(dir / "traj.h5"));
  const CaseOutcome file = analyze_case(CaseInput{dir / "traj.h5", std::nullopt, {}}, options);
  write_plain_copy(kDump, dir / "dump.txt");
  const CaseOutcome streamed = analyze_case(CaseInput{{}, dump_options(dir / "dump.txt"), {}}, options);
  EXPECT_GT(memory.result.global.window_frames, 0u);
  EXPECT_GT(memory.result.profiles.z.size(), 0u);
  expect_same(memory.result, file.result);
  expect_same(streamed.result, file.result);
  EXPECT_EQ(streamed.header.id, file.header.id);
}

TEST(CaseInput, AMissingTrajectoryIsADataError) {
  test::TempDir dir;
  EXPECT_THROW(analyze_case(CaseInput{dir / "none.h5", std::nullopt, {}}, analysis::AnalysisOptions{}), Error);
}


TEST(CaseInput, EachWarningIsShownOnceWhetherTheFramesAreStreamedOrHeld) {
  test::TempDir dir;
  write_plain_copy(kDump, dir / "dump.txt");
  for (const fs::path& dump : {kDump, dir / "dump.txt"}) {
    io::ImportOptions o = dump_options(dump);
    o.dt.reset();  // a notice: time = step
    std::vector<std::string> warnings;
    o.warn = [&](const std::string& m) { warnings.push_back(m); };
    (void)analyze_case(CaseInput{{}, o, {}}, analysis::AnalysisOptions{});
    std::size_t no_dt = 0;
    for (const auto& w : warnings) no_dt += w.find("no --dt") != std::string::npos;
    EXPECT_EQ(no_dt, 1u) << dump;
  }
}

TEST(CaseInput, AnImportThatFailsBeforeItsFirstFrameStillShowsItsWarnings) {
  test::TempDir dir;
  write_plain_copy(kDump, dir / "dump.txt");
  // The first frame alone, its last row cut short: dropped with a warning, then no complete frame.
  std::ifstream in(dir / "dump.txt", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t second = text.find("ITEM: TIMESTEP", 1);
  ASSERT_NE(second, std::string::npos);
  std::ofstream(dir / "cut.txt", std::ios::binary) << text.substr(0, second - 40);
  io::ImportOptions o = dump_options(dir / "cut.txt");
  std::vector<std::string> warnings;
  o.warn = [&](const std::string& m) { warnings.push_back(m); };
  EXPECT_THROW((void)analyze_case(CaseInput{{}, o, {}}, analysis::AnalysisOptions{}), DataError);
  std::size_t truncated = 0;
  for (const auto& w : warnings) truncated += w.find("is truncated") != std::string::npos;
  EXPECT_EQ(truncated, 1u);
}

}  // namespace
}  // namespace rodflow::pipeline
