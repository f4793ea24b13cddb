// The commands of one realisation, shared by the executors (realisation_commands.h).
#include "rodflow/campaign/realisation_commands.h"

namespace rodflow::campaign {

namespace fs = std::filesystem;

void append(Args& to, const Args& more) { to.insert(to.end(), more.begin(), more.end()); }

fs::path produce_log(const CasePlan& p) {
  return p.trajectory.parent_path() / (p.name + (p.spec->simulated ? ".simulate.json" : ".import.json"));
}

fs::path analyze_log(const CasePlan& p) { return p.trajectory.parent_path() / (p.name + ".analyze.json"); }

SelfCommand produce_command(const CasePlan& p, const Args& extra) {
  const Case& c = *p.spec;
  SelfCommand cmd{{}, produce_log(p)};
  if (c.simulated) {
    switch (c.engine) {
      case Engine::kMinimalDem:
        cmd.args = {"simulate", p.scene_file.string(), "-o", p.trajectory.string(), "--json"};
        break;
    }
  } else {
    cmd.args = {"import", "liggghts"};
    for (const auto& d : c.dumps) cmd.args.push_back(d.string());
    append(cmd.args, {"-o", p.trajectory.string(), "--json"});
    append(cmd.args, to_arguments(c.import));
  }
  append(cmd.args, extra);
  return cmd;
}

SelfCommand analyze_command(const CasePlan& p, const fs::path& out, const Args& options, const fs::path& log) {
  SelfCommand cmd{{"analyze", p.trajectory.string(), "-o", out.string(), "--json", "--group", p.group, "--replica",
                   std::to_string(p.replica)},
                  log};
  append(cmd.args, options);
  return cmd;
}

SelfCommand analyze_command(const CasePlan& p) {
  return analyze_command(p, p.analysis, to_arguments(p.spec->analysis), analyze_log(p));
}

}  // namespace rodflow::campaign
