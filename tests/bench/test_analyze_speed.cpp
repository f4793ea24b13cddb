// `rodflow bench analyze` (rodflow/bench/analyze_speed.h): the baseline's summary line and the
// options' messages.
#include "rodflow/bench/analyze_speed.h"

#include <gtest/gtest.h>

#include "rodflow/common/error.h"

namespace rodflow::bench {
namespace {

TEST(AnalyzeSpeed, BaselineSummaryLine) {
  const BaselineTiming t = parse_baseline_output("reading...\nframes 20 clumps 500 S_last 0.61 seconds 1.25\n");
  EXPECT_EQ(t.clump_frames, 10000.0);
  EXPECT_EQ(t.seconds, 1.25);
  EXPECT_THROW(parse_baseline_output("Traceback: ImportError numpy\n"), DataError);
}

TEST(AnalyzeSpeed, OptionsNameTheField) {
  AnalyzeSpeedOptions o;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "trajectory must be given (or dump, for the dump-to-answer time)");
  o.trajectory = "t.h5";
  o.repeat = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "repeat must be >= 1");
}

}  // namespace
}  // namespace rodflow::bench
