// The cross-check's engine runs: work-directory layout, a small job pool, engines.json (see
// crosscheck_runs.h).
#include "rodflow/bench/crosscheck_runs.h"

#include <cmath>
#include <exception>
#include <fstream>
#include <mutex>
#include <regex>
#include <thread>

#include "rodflow/io/liggghts_run.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"

namespace rodflow::bench {

namespace fs = std::filesystem;

std::string realisation_name(const std::string& engine, int k, int n) {
  return n == 1 ? engine : engine + ".r" + std::to_string(k);
}

RealisationFiles realisation_files(const fs::path& work, int k, int n) {
  RealisationFiles f;
  f.index = k;
  f.minimal_dem = realisation_name("minimal_dem", k, n);
  f.liggghts = realisation_name("liggghts", k, n);
  f.scene = work / (realisation_name("scene", k, n) + ".toml");
  f.minimal_dem_trajectory = work / (f.minimal_dem + ".h5");
  f.minimal_dem_log = work / (f.minimal_dem + ".log");
  f.liggghts_dir = work / f.liggghts;
  f.liggghts_trajectory = work / (f.liggghts + ".h5");
  return f;
}

std::map<std::string, double> run_jobs(const std::vector<EngineJob>& jobs, int workers, const std::string& what) {
  std::mutex lock;
  std::size_t next = 0;
  std::map<std::string, double> seconds;
  std::string failure;  // the first failed job's message
  std::exception_ptr error;
  auto work = [&] {
    for (;;) {
      std::size_t j;
      {
        const std::lock_guard<std::mutex> g(lock);
        if (next == jobs.size() || !failure.empty() || error) return;
        j = next++;
      }
      try {
        const process::ChildResult r = process::run(jobs[j].argv, jobs[j].options);
        const std::lock_guard<std::mutex> g(lock);
        if (r.ok())
          seconds[jobs[j].name] = r.wall_seconds;
        else if (failure.empty())
          failure = jobs[j].name + " failed (" +
                    (r.signal ? "signal " + std::to_string(r.signal) : "exit " + std::to_string(r.exit_code)) +
                    "), log " + jobs[j].log.string();
      } catch (...) {
        const std::lock_guard<std::mutex> g(lock);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < std::max(1, workers); ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (!failure.empty()) throw DataError(what + ": " + failure);
  return seconds;
}

void write_engines_record(const fs::path& file, const std::map<std::string, double>& seconds,
                          const nlohmann::ordered_json& extra) {
  nlohmann::ordered_json j;
  j["wall_seconds"] = nlohmann::ordered_json::object();
  for (const auto& [name, s] : seconds) j["wall_seconds"][name] = s;
  for (const auto& [key, value] : extra.items()) j[key] = value;
  write_text_atomically(file, j.dump(2) + "\n");
}

std::map<std::string, double> read_engines_record(const fs::path& file, const std::string& what) {
  std::map<std::string, double> seconds;
  std::ifstream in(file);
  if (!in) return seconds;
  try {
    nlohmann::json j;
    in >> j;
    if (j.contains("wall_seconds")) {
      for (const auto& [name, s] : j.at("wall_seconds").items()) seconds[name] = s.get<double>();
    } else {  // the single-run record
      seconds["minimal_dem"] = j.at("minimal_dem_seconds").get<double>();
      seconds["liggghts"] = j.at("liggghts_seconds").get<double>();
    }
  } catch (const std::exception& e) {
    throw DataError(what + ": " + file.string() + ": " + e.what());
  }
  return seconds;
}

double simulate_logged_seconds(const fs::path& log) {
  static const std::regex re(R"(; ([0-9.eE+-]+) s \()");
  std::ifstream in(log);
  double seconds = NAN;
  std::smatch m;
  for (std::string l; std::getline(in, l);)
    if (std::regex_search(l, m, re)) seconds = std::stod(m[1]);
  return seconds;
}

double liggghts_logged_seconds(const fs::path& log) {
  const std::vector<io::LoopTime> loops = io::loop_times(log);
  if (loops.empty()) return NAN;
  double seconds = 0;
  for (const io::LoopTime& l : loops) seconds += l.seconds;
  return seconds;
}

}  // namespace rodflow::bench
