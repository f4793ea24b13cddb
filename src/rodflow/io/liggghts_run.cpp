// Running LIGGGHTS on a deck (see liggghts_run.h).
#include "rodflow/io/liggghts_run.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>

#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/progress.h"
#include "rodflow/io/liggghts_import.h"

namespace rodflow::io {

namespace fs = std::filesystem;

std::string to_string(Launcher l) {
  switch (l) {
    case Launcher::kNone: return "none";
    case Launcher::kMpirun: return "mpirun";
    case Launcher::kSrun: return "srun";
  }
  return "none";
}

Launcher launcher_from_string(const std::string& text) {
  if (text == "none") return Launcher::kNone;
  if (text == "mpirun") return Launcher::kMpirun;
  if (text == "srun") return Launcher::kSrun;
  throw UsageError("launcher '" + text + "': expected none, mpirun or srun");
}

Launcher default_launcher(int ranks) { return ranks > 1 ? Launcher::kMpirun : Launcher::kNone; }

bool LaunchOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (program.empty()) return fail("program: the LIGGGHTS binary's name is empty");
  if (ranks < 1) return fail("ranks must be >= 1");
  if (launcher == Launcher::kNone && ranks > 1)
    return fail("launcher none runs one rank: " + std::to_string(ranks) + " ranks need mpirun or srun");
  return true;
}

void require_liggghts(const LaunchOptions& launch, const std::string& what) {
  if (!process::on_path(launch.program))
    throw DataError(what + ": '" + launch.program + "' not found on PATH (install the Debian package liggghts)");
  if (launch.launcher == Launcher::kMpirun && !process::on_path("mpirun"))
    throw DataError(what + ": 'mpirun' not found on PATH for " + std::to_string(launch.ranks) +
                    " ranks (install the Debian package openmpi-bin, or use one rank)");
  if (launch.launcher == Launcher::kSrun && !process::on_path("srun"))
    throw DataError(what + ": 'srun' not found on PATH (it runs inside a Slurm job)");
}

std::vector<std::string> liggghts_argv(const LaunchOptions& launch, const std::string& input, const std::string& log) {
  std::vector<std::string> argv;
  const std::string n = std::to_string(launch.ranks);
  switch (launch.launcher) {
    case Launcher::kNone: break;
    case Launcher::kMpirun:
      argv = {"mpirun", "--allow-run-as-root"};
      if (launch.oversubscribe) argv.push_back("--oversubscribe");
      argv.insert(argv.end(), launch.launcher_args.begin(), launch.launcher_args.end());
      argv.insert(argv.end(), {"-np", n});
      break;
    case Launcher::kSrun:
      argv = {"srun"};
      argv.insert(argv.end(), launch.launcher_args.begin(), launch.launcher_args.end());
      argv.insert(argv.end(), {"-n", n});
      break;
  }
  argv.insert(argv.end(), {launch.program, "-in", input, "-log", log});
  return argv;
}

process::ChildOptions combined_log(const fs::path& log, const fs::path& working_dir) {
  std::error_code ec;
  fs::remove(log, ec);
  process::ChildOptions o;
  o.stdout_file = log;
  o.stderr_file = log;
  o.append = true;  // both streams append to one file: neither overwrites the other
  o.working_dir = working_dir;
  return o;
}

std::vector<LoopTime> loop_times(const fs::path& log) {
  static const std::regex loop(R"(Loop time of ([0-9.eE+-]+) on ([0-9]+) procs for ([0-9]+) steps)");
  std::ifstream in(log);
  std::vector<LoopTime> out;
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, loop)) out.push_back({std::stod(m[1].str()), std::stoi(m[2].str()), std::stoll(m[3].str())});
  return out;
}

std::optional<std::int64_t> last_thermo_step(const fs::path& log) {
  std::ifstream in(log);
  std::optional<std::int64_t> step;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string first, w;
    if (!(words >> first) || first.find_first_not_of("0123456789") != std::string::npos) continue;
    bool numbers = false;  // at least one more word, every one a number (nan, inf included)
    while (words >> w) {
      char* end = nullptr;
      std::strtod(w.c_str(), &end);
      numbers = end == w.c_str() + w.size();
      if (!numbers) break;
    }
    if (numbers) step = std::stoll(first);
  }
  return step;
}

double DeckRun::rate() const {
  return wall_seconds > 0 ? static_cast<double>(grain_spheres) * static_cast<double>(steps) / wall_seconds : 0.0;
}

namespace {

// The last non-empty line of a text file ("" when unreadable).
std::string last_line(const fs::path& p) {
  std::ifstream in(p);
  std::string last;
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

std::int64_t inserted_grain_spheres(const fs::path& screen) {
  static const std::regex inserted(R"(rodflow: inserted ([0-9]+) grain spheres)");
  std::ifstream in(screen);
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, inserted)) return std::stoll(m[1].str());
  return -1;
}

}  // namespace

void remove_deck_outputs(const Deck& deck, const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const fs::path& f : match_files(dir / deck.dump_pattern)) fs::remove(f, ec);
  for (const std::string& f : {"log." + deck.name, "screen." + deck.name + ".txt", "top_force." + deck.name + ".txt"})
    fs::remove(dir / f, ec);
}

DeckRun run_deck(const Deck& deck, const fs::path& dir, const LaunchOptions& launch, const std::string& what,
                 const std::function<void(std::int64_t, double)>& progress, double progress_period) {
  std::string why;
  if (!launch.IsValid(&why)) throw UsageError(what + ": " + why);
  require_liggghts(launch, what);
  if (!fs::is_regular_file(dir / deck.main_input))
    throw DataError(what + ": no deck " + (dir / deck.main_input).string() + " (write_deck first)");
  remove_deck_outputs(deck, dir);
  DeckRun r;
  r.launch = launch;
  r.folder = dir;
  r.screen = dir / ("screen." + deck.name + ".txt");
  r.log = dir / ("log." + deck.name);
  r.grain_spheres = deck.grain_spheres;
  r.argv = liggghts_argv(launch, deck.main_input, r.log.filename().string());
  const Stopwatch clock;
  process::ChildResult result;
  {
    std::optional<Ticker> ticker;
    if (progress) ticker.emplace(progress_period, [&] {
      if (const auto step = last_thermo_step(r.log)) progress(*step, clock.seconds());
    });
    result = process::run(r.argv, combined_log(r.screen, dir));
  }
  r.wall_seconds = result.wall_seconds;
  r.core_seconds = r.wall_seconds * launch.ranks;
  const std::string command = "`" + process::command_line(r.argv) + "` in " + dir.string();
  if (!result.ok()) {
    const std::string last = last_line(r.screen);
    throw DataError(what + ": " + command + " failed (" +
                    (result.signal ? "killed by signal " + std::to_string(result.signal)
                                   : "exit " + std::to_string(result.exit_code)) +
                    "; its output: " + r.screen.string() + (last.empty() ? "" : "; last line: " + last) + ")");
  }
  r.loops = loop_times(r.log);
  const std::vector<LoopTime>& loops = r.loops;
  for (const LoopTime& l : loops) {
    r.steps += l.steps;
    r.loop_seconds += l.seconds;
  }
  r.procs = loops.empty() ? 0 : loops.back().procs;
  if (r.procs != launch.ranks)
    throw DataError(what + ": " + command + ": its log " + r.log.string() + " reports " + std::to_string(r.procs) +
                    " rank(s), not " + std::to_string(launch.ranks) +
                    (r.procs == 1 && launch.launcher == Launcher::kSrun
                         ? " (srun started separate one-rank runs: give srun its MPI plugin, e.g. --mpi=pmix)"
                         : ""));
  if (r.steps != deck.steps)
    throw DataError(what + ": " + command + ": its log " + r.log.string() + " reports " + std::to_string(r.steps) +
                    " steps, the deck runs " + std::to_string(deck.steps));
  r.grain_spheres_inserted = inserted_grain_spheres(r.screen);
  if (deck.dumps) r.dumps = match_files(dir / deck.dump_pattern);
  return r;
}

}  // namespace rodflow::io
