// `rodflow bench import` (rodflow/bench/import_speed.h): the line printed for a measurement, and
// the options' messages.
#include "rodflow/bench/import_speed.h"

#include <gtest/gtest.h>

namespace rodflow::bench {
namespace {

TEST(ImportSpeed, Line) {
  ImportTiming t;
  t.seconds = 0.5;
  t.cpu_seconds = 0.25;
  t.summary.text_bytes = 10000000;
  t.summary.frames_parsed = 100;
  t.summary.bodies = 500;
  EXPECT_EQ(import_speed_line("parse", t),
            "parse                                  20.0 MB/s     200.0 frames/s  (10.0 MB, 100 frames x 500 bodies; "
            "best of runs: 0.500 s wall, 0.250 s CPU)\n");
}

TEST(ImportSpeed, OptionsNameTheField) {
  ImportSpeedOptions o;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "inputs must name at least one dump file");
  o.inputs = {"dump"};
  o.gzip = 10;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "gzip must be in 0..9");
}

}  // namespace
}  // namespace rodflow::bench
