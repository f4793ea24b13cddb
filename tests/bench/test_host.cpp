// The machine a benchmark runs on (rodflow/bench/host.h): the load average's format, CPU seconds
// that only grow.
#include "rodflow/bench/host.h"

#include <gtest/gtest.h>

#include <regex>

namespace rodflow::bench {
namespace {

TEST(Host, LoadAverageHasThreeValuesWithTwoDecimals) {
  EXPECT_TRUE(std::regex_match(load_average(), std::regex(R"(\d+\.\d\d \d+\.\d\d \d+\.\d\d)"))) << load_average();
}

TEST(Host, CpuSecondsGrow) {
  const double t0 = process_cpu_seconds();
  volatile double x = 0;
  for (int k = 0; k < 2000000; ++k) x = x + 1e-9 * k;
  EXPECT_GT(process_cpu_seconds(), t0);
  EXPECT_GE(children_cpu_seconds(), 0.0);
}

}  // namespace
}  // namespace rodflow::bench
