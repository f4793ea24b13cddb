// The machine a benchmark runs on, as its reports quote it: the load average (the machine may be
// shared, so wall times include other users' load) and the CPU seconds this process and its
// finished children have used, and their peak memory. (Whether a program is on PATH: process::on_path, common/child_process.h.)
#pragma once
#include <string>

namespace rodflow::bench {

// "0.52 0.40 0.33" (1, 5 and 15 minutes, two decimals); "unknown" when it cannot be read.
std::string load_average();

// CPU seconds (user + system, all threads) of this process, and of its waited-for children.
double process_cpu_seconds();
double children_cpu_seconds();

// Peak resident set of this process in bytes since the last reset_peak_memory() (VmHWM of
// /proc/self/status; 0 when it cannot be read), and the reset (Linux: "5" to
// /proc/self/clear_refs; false when the kernel refuses it, the peak then counts from the start).
double peak_memory_bytes();
bool reset_peak_memory();
// Peak resident set of the largest waited-for child process (or descendant), bytes.
double children_peak_memory_bytes();

}  // namespace rodflow::bench
