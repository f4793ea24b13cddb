// The machine a benchmark runs on, as its reports quote it: the load average (the machine may be
// shared, so wall times include other users' load) and the CPU seconds this process and its
// finished children have used. (Whether a program is on PATH: process::on_path, common/child_process.h.)
#pragma once
#include <string>

namespace rodflow::bench {

// "0.52 0.40 0.33" (1, 5 and 15 minutes, two decimals); "unknown" when it cannot be read.
std::string load_average();

// CPU seconds (user + system, all threads) of this process, and of its waited-for children.
double process_cpu_seconds();
double children_cpu_seconds();

}  // namespace rodflow::bench
