// The `rodflow` commands that produce and analyse one realisation of a campaign, as argument
// vectors (docs/campaign.md): one definition for every executor, so that the local executor's
// child processes and the Slurm executor's job scripts run the same commands on the same files:
//   simulated:  rodflow simulate <name>.scene.toml -o <name>.h5 --json [extra]   > <name>.simulate.json
//   dump:       rodflow import liggghts DUMPS -o <name>.h5 --json [import options] [extra] > <name>.import.json
//   then:       rodflow analyze <name>.h5 -o <name>.analysis.h5 --json --group <case> --replica <k>
//               [analysis options]                                               > <name>.analyze.json
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "rodflow/campaign/plan.h"

namespace rodflow::campaign {

using Args = std::vector<std::string>;

// A subcommand of this binary (args without the program name) and where its stdout goes.
struct SelfCommand {
  Args args;
  std::filesystem::path stdout_file;
};

// The trajectory's producer: `simulate` for a simulated case (extra: --threads, progress,
// checkpoint options), `import liggghts` for a dump (extra: progress options).
SelfCommand produce_command(const CasePlan& plan, const Args& extra);
// `rodflow analyze` of the realisation into `out` (default: plan.analysis, log <name>.analyze.json)
// with the case's analysis options, or `options` in their place.
SelfCommand analyze_command(const CasePlan& plan);
SelfCommand analyze_command(const CasePlan& plan, const std::filesystem::path& out, const Args& options,
                            const std::filesystem::path& log);

// The JSON files the commands print into.
std::filesystem::path produce_log(const CasePlan& plan);  // <name>.simulate.json | <name>.import.json
std::filesystem::path analyze_log(const CasePlan& plan);  // <name>.analyze.json

void append(Args& to, const Args& more);

}  // namespace rodflow::campaign
