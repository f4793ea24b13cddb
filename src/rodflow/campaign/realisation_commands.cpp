// The commands of one realisation, shared by the executors (realisation_commands.h).
#include "rodflow/campaign/realisation_commands.h"

#include <algorithm>
#include <charconv>

#include <nlohmann/json.hpp>

#include "rodflow/common/input_file.h"

namespace rodflow::campaign {

namespace fs = std::filesystem;

namespace {

std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
  return std::string(buf, r.ptr);
}

fs::path work_file(const CasePlan& p, const std::string& suffix) {
  return p.trajectory.parent_path() / (p.name + suffix);
}

}  // namespace

void append(Args& to, const Args& more) { to.insert(to.end(), more.begin(), more.end()); }

fs::path produce_log(const CasePlan& p) {
  if (!p.spec->simulated) return import_log(p);
  return work_file(p, p.liggghts() ? ".liggghts.json" : ".simulate.json");
}

fs::path import_log(const CasePlan& p) { return work_file(p, ".import.json"); }

fs::path analyze_log(const CasePlan& p) { return work_file(p, ".analyze.json"); }

std::vector<SelfCommand> produce_commands(const CasePlan& p, const ProduceOptions& o) {
  const Case& c = *p.spec;
  if (!c.simulated) {
    SelfCommand cmd{{"import", "liggghts"}, import_log(p)};
    for (const auto& d : c.dumps) cmd.args.push_back(d.string());
    append(cmd.args, {"-o", p.trajectory.string(), "--json"});
    append(cmd.args, to_arguments(c.import));
    append(cmd.args, o.progress);
    return {cmd};
  }
  switch (c.engine) {
    case Engine::kMinimalDem: {
      SelfCommand cmd{{"simulate", p.scene_file.string(), "-o", p.trajectory.string(), "--json"}, produce_log(p)};
      if (o.threads) append(cmd.args, {"--threads", std::to_string(*o.threads)});
      append(cmd.args, o.progress);
      if (o.checkpoint) append(cmd.args, {"--checkpoint", work_file(p, ".checkpoint.h5").string(), "--resume"});
      return {cmd};
    }
    case Engine::kLiggghts: {
      const io::Launcher launcher = o.launcher.value_or(io::default_launcher(c.ranks));
      SelfCommand deck{{"deck", p.scene_file.string(), "-o", p.deck_dir.string(), "--name", p.name, "--ranks",
                        std::to_string(c.ranks), "--run", "--launcher", io::to_string(launcher)},
                       produce_log(p)};
      for (const auto& a : o.launcher_args) deck.args.push_back("--launcher-arg=" + a);  // one word: a value starting with --
      deck.args.push_back("--json");
      append(deck.args, o.progress);
      SelfCommand import{{"import", "liggghts", (p.deck_dir / p.dump_pattern).string(), "-o", p.trajectory.string(),
                          "--json", "--dt", number_text(p.dt), "--scene", p.scene_file.string()},
                         import_log(p)};
      append(import.args, o.progress);
      return {deck, import};
    }
  }
  return {};
}

SelfCommand analyze_command(const CasePlan& p, const fs::path& out, const Args& options, const fs::path& log) {
  SelfCommand cmd{{"analyze", p.trajectory.string(), "-o", out.string(), "--json", "--group", p.group, "--replica",
                   std::to_string(p.replica)},
                  log};
  if (p.liggghts()) {
    // The imported trajectory carries the scene's text but not its drive: kind, V and the time the
    // drive starts come from the scene file and the deck.
    append(cmd.args, {"--scene", p.scene_file.string()});
    if (std::find(options.begin(), options.end(), "--shear-start") == options.end())
      append(cmd.args, {"--shear-start", number_text(p.shear_start)});
  }
  append(cmd.args, options);
  return cmd;
}

SelfCommand analyze_command(const CasePlan& p) {
  return analyze_command(p, p.analysis, to_arguments(p.spec->analysis), analyze_log(p));
}

std::optional<EngineRecord> read_engine_record(const CasePlan& p) {
  if (!p.spec->simulated) return std::nullopt;
  std::error_code ec;
  const fs::path log = produce_log(p);
  if (!fs::is_regular_file(log, ec)) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_input_file(log));
    EngineRecord r;
    if (p.liggghts()) {
      const nlohmann::json& l = j.at("liggghts");
      r.wall_seconds = l.value("wall_seconds", 0.0);
      r.cores = l.value("ranks", 0);
      r.rate = l.value("grain_sphere_steps_per_second", 0.0);
      r.steps = l.value("steps", 0.0);
    } else {
      r.wall_seconds = j.value("wall_seconds", 0.0);
      r.cores = j.value("threads", 0);
      r.rate = j.value("grain_sphere_steps_per_second", 0.0);
      r.steps = j.value("steps_this_run", 0.0);
    }
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // a run in progress or killed: its log is not JSON yet
  }
}

}  // namespace rodflow::campaign
