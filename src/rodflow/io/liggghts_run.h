// Running LIGGGHTS 3.8 on a deck of liggghts_deck.h as a child process (common/child_process.h,
// no shell), for `rodflow deck --run`, the campaigns' LIGGGHTS cases (docs/campaign.md#engines)
// and the benchmarks (`bench dem --vs-liggghts`, `bench crosscheck`):
//   - the command line under a launcher: `liggghts -in IN -log LOG` alone, behind
//     `mpirun --allow-run-as-root [--oversubscribe] -np N` (Open MPI refuses root without the
//     flag; --oversubscribe only for the benchmarks, which may run more ranks than free cores),
//     or behind `srun [ARGS] -n N` inside a Slurm job (ARGS: e.g. --mpi=pmix);
//   - the "Loop time of T on P procs for N steps" lines of its log (one per `run`) and the step
//     of its last thermo line (progress);
//   - run_deck: the earlier outputs of the deck in its folder removed (a killed run starts again
//     from the beginning: LIGGGHTS has no checkpoint here), LIGGGHTS run there with both output
//     streams in screen.<name>.txt, timed around the launcher (wall seconds, core-seconds = wall
//     x ranks: what the cores were held for), and checked: exit status, the ranks and the steps
//     its log reports against the deck's (a launcher that starts N separate one-rank runs, srun
//     without its MPI plugin, shows as P = 1).
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/common/child_process.h"
#include "rodflow/io/liggghts_deck.h"

namespace rodflow::io {

enum class Launcher { kNone, kMpirun, kSrun };
std::string to_string(Launcher launcher);                // none | mpirun | srun
Launcher launcher_from_string(const std::string& text);  // throws UsageError
// mpirun for more than one rank, else none.
Launcher default_launcher(int ranks);

struct LaunchOptions {
  std::string program = "liggghts";
  int ranks = 1;
  Launcher launcher = Launcher::kNone;       // kNone needs ranks = 1
  bool oversubscribe = false;                // mpirun --oversubscribe (benchmarks)
  std::vector<std::string> launcher_args;    // after mpirun / srun, before -np / -n
  // Messages name the field (ranks, launcher).
  bool IsValid(std::string* why) const;
};

// Throws DataError (starting with `what`) when the program or its launcher is not on PATH.
void require_liggghts(const LaunchOptions& launch, const std::string& what);

// [launcher ...] program -in INPUT -log LOG.
std::vector<std::string> liggghts_argv(const LaunchOptions& launch, const std::string& input, const std::string& log);

// Child options sending standard output and error both to `log` (emptied first), run in
// working_dir (empty: this process's).
process::ChildOptions combined_log(const std::filesystem::path& log, const std::filesystem::path& working_dir = {});

struct LoopTime {
  double seconds = 0;
  int procs = 0;
  std::int64_t steps = 0;
};
// Every "Loop time of" line of a LIGGGHTS log, in order (one per `run`); none when unreadable.
std::vector<LoopTime> loop_times(const std::filesystem::path& log);
// The step of the last thermo line of a log (a line whose first word is a whole number followed by
// more numbers); nullopt when there is none yet.
std::optional<std::int64_t> last_thermo_step(const std::filesystem::path& log);

// What a deck's run did.
struct DeckRun {
  std::vector<std::string> argv;  // the command, run in `folder`
  LaunchOptions launch;
  std::filesystem::path folder, screen, log;  // screen.<name>.txt (both streams), log.<name>
  double wall_seconds = 0;  // around the launcher
  double core_seconds = 0;  // wall_seconds x ranks
  std::vector<LoopTime> loops;  // the log's "Loop time" lines, one per `run`
  std::int64_t steps = 0;   // summed over them (= deck.steps)
  double loop_seconds = 0;  // summed likewise (LIGGGHTS's own timing, set-up excluded)
  int procs = 0;            // of the last "Loop time" line (= ranks)
  std::int64_t grain_spheres_inserted = -1;  // the deck's "rodflow: inserted N grain spheres" line (-1: none)
  std::vector<std::filesystem::path> dumps;  // written, in name order
  double rate() const;  // grain-sphere steps per wall second (deck.grain_spheres x steps / wall)
  std::int64_t grain_spheres = 0;  // the deck's
};

// Removes what an earlier run of the deck left in dir: its dumps, log.<name>, screen.<name>.txt
// and top_force.<name>.txt (never the deck's own files).
void remove_deck_outputs(const Deck& deck, const std::filesystem::path& dir);

// Runs the deck written in dir (write_deck) under `launch`: remove_deck_outputs, then LIGGGHTS,
// calling progress(step of the last thermo line, wall seconds so far) every progress_period
// seconds while it runs (when given). Throws DataError starting with `what` when it cannot start,
// fails (exit status and the screen file's last line), or its log does not report deck.steps
// steps on launch.ranks ranks.
DeckRun run_deck(const Deck& deck, const std::filesystem::path& dir, const LaunchOptions& launch, const std::string& what,
                 const std::function<void(std::int64_t step, double seconds)>& progress = {},
                 double progress_period = 1.0);

}  // namespace rodflow::io
