// At most J jobs at a time (campaign/job_pool.h): every job runs once, never more than J at
// once (and J at once when there is work for J), in order with J = 1, and the first error stops
// further jobs and reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "rodflow/campaign/job_pool.h"

namespace rodflow::campaign {
namespace {

TEST(JobPool, EveryJobOnceAndAtMostJAtATime) {
  for (int jobs : {1, 2, 3}) {
    std::vector<int> runs(7, 0);
    std::atomic<int> running{0}, peak{0};
    std::mutex m;
    run_jobs(runs.size(), jobs, [&](std::size_t i) {
      const int now = ++running;
      int p = peak.load();
      while (now > p && !peak.compare_exchange_weak(p, now)) {
      }
      // The first J jobs wait (at most 10 s) for each other: J at once must happen.
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (i < static_cast<std::size_t>(jobs) && peak.load() < jobs && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      {
        const std::lock_guard<std::mutex> hold(m);
        ++runs[i];
      }
      --running;
    });
    EXPECT_EQ(runs, std::vector<int>(7, 1)) << jobs;
    EXPECT_LE(peak.load(), jobs);
    EXPECT_EQ(peak.load(), jobs) << "the first " << jobs << " jobs ran together";
  }
}

TEST(JobPool, OneJobRunsInOrderInThisThread) {
  std::vector<std::size_t> order;
  const auto self = std::this_thread::get_id();
  run_jobs(4, 1, [&](std::size_t i) {
    EXPECT_EQ(std::this_thread::get_id(), self);
    order.push_back(i);
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(JobPool, TheFirstErrorStopsFurtherJobsAndIsRethrown) {
  std::atomic<int> started{0};
  try {
    run_jobs(100, 2, [&](std::size_t i) {
      ++started;
      if (i == 1) throw std::runtime_error("job 1 failed");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 1 failed");
  }
  EXPECT_LT(started.load(), 100);  // the other worker stops after its current job
}

}  // namespace
}  // namespace rodflow::campaign
