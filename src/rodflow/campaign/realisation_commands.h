// The `rodflow` commands that produce and analyse one realisation of a campaign, as argument
// vectors (docs/campaign.md): one definition for every executor, so that the local executor's
// child processes and the Slurm executor's job scripts run the same commands on the same files:
//   minimal_dem: rodflow simulate <name>.scene.toml -o <name>.h5 --json [--threads T] [progress]
//                [--checkpoint <name>.checkpoint.h5 --resume]                 > <name>.simulate.json
//   liggghts:    rodflow deck <name>.scene.toml -o <name>.liggghts --name <name> --ranks N --run
//                --launcher mpirun|srun|none [--launcher-arg=A ...] --json [progress] > <name>.liggghts.json
//                rodflow import liggghts '<name>.liggghts/dump.<name>.*.txt' -o <name>.h5 --json
//                --dt DT --scene <name>.scene.toml [progress]                  > <name>.import.json
//   dump:        rodflow import liggghts DUMPS -o <name>.h5 --json [import options] [progress] > <name>.import.json
//   then:        rodflow analyze <name>.h5 -o <name>.analysis.h5 --json --group <case> --replica <k>
//                [liggghts: --scene <name>.scene.toml --shear-start T0] [analysis options] > <name>.analyze.json
// (T0: the time of the deck's driven stage, its first dump). The executors differ only in the
// options they pass (ProduceOptions): threads, checkpoint, and mpirun or srun.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/campaign/plan.h"
#include "rodflow/io/liggghts_run.h"

namespace rodflow::campaign {

using Args = std::vector<std::string>;

// A subcommand of this binary (args without the program name) and where its stdout goes.
struct SelfCommand {
  Args args;
  std::filesystem::path stdout_file;
};

// What an executor adds to the producer commands.
struct ProduceOptions {
  Args progress;                // progress options of simulate, deck --run and import
  std::optional<int> threads;   // minimal_dem: --threads (unset: the scene's)
  bool checkpoint = false;      // minimal_dem: --checkpoint <name>.checkpoint.h5 --resume
  // LIGGGHTS: the launcher (local: mpirun for more than one rank; Slurm: srun) and its further
  // options ([executor.slurm] srun).
  std::optional<io::Launcher> launcher;  // unset: io::default_launcher(ranks)
  Args launcher_args;
};

// The commands that make the realisation's trajectory, in order: `simulate` (minimal_dem),
// `deck --run` then `import liggghts` (LIGGGHTS), `import liggghts` (a shipped dump).
std::vector<SelfCommand> produce_commands(const CasePlan& plan, const ProduceOptions& options);
// `rodflow analyze` of the realisation into `out` (default: plan.analysis, log <name>.analyze.json)
// with the case's analysis options, or `options` in their place (the engine's own options
// are added either way).
SelfCommand analyze_command(const CasePlan& plan);
SelfCommand analyze_command(const CasePlan& plan, const std::filesystem::path& out, const Args& options,
                            const std::filesystem::path& log);

// The JSON files the commands print into.
std::filesystem::path produce_log(const CasePlan& plan);  // <name>.simulate.json | .liggghts.json | .import.json
std::filesystem::path import_log(const CasePlan& plan);   // <name>.import.json (LIGGGHTS and dump cases)
std::filesystem::path analyze_log(const CasePlan& plan);  // <name>.analyze.json

// What the engine's JSON (produce_log of a simulated realisation) says about the run that made the
// trajectory: rodflow simulate's wall_seconds, threads and rate, or the LIGGGHTS run's, timed around
// its launcher (`rodflow deck --run --json`: liggghts.wall_seconds, ranks and rate).
struct EngineRecord {
  double wall_seconds = 0;
  int cores = 0;         // threads or ranks
  double rate = 0;       // grain-sphere steps per second
  double steps = 0;      // steps run by it (simulate after a resume: the remaining ones)
  double core_seconds() const { return wall_seconds * cores; }
};
// nullopt when the file is missing or not (yet) that JSON.
std::optional<EngineRecord> read_engine_record(const CasePlan& plan);

void append(Args& to, const Args& more);

}  // namespace rodflow::campaign
