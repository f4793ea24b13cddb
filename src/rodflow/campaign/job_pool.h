// At most J jobs at a time (issue 14 item 1, local executor): `rodflow reproduce --jobs J` runs
// the realisations of a campaign as J worker threads, each running one realisation's chain of
// child processes (simulate, analyze: common/child_process.h, blocking) at a time, so that at
// most J children run at once. Workers take jobs in index order; the runner maps indices to
// realisations costliest first (longest processing time first).
#pragma once
#include <cstddef>
#include <functional>

namespace rodflow::campaign {

// Calls job(i) for i = 0..n-1 on min(jobs, n) threads (jobs <= 1: in this thread, in order).
// When a job throws, no further job is started, the running ones finish, and the first
// exception (in time) is rethrown here.
void run_jobs(std::size_t n, int jobs, const std::function<void(std::size_t)>& job);

}  // namespace rodflow::campaign
