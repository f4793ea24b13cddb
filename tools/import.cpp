// rodflow import liggghts: LIGGGHTS/LAMMPS dump files (reduced or SI units) -> a rodflow
// trajectory (io/liggghts_import.h).
// Prints a one-line summary (or JSON); warnings and progress go to stderr (a live line on a
// terminal, else a line every --progress-interval s; none with --quiet); bad input exits 1.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/io/liggghts_import.h"

namespace rodflow::tools {
namespace {

nlohmann::ordered_json summary_json(const io::ImportSummary& s, const std::string& output) {
  nlohmann::ordered_json j;
  j["output"] = output;
  j["frames"] = s.frames;
  j["frames_parsed"] = s.frames_parsed;
  j["bodies"] = s.bodies;
  j["aspect_ratio"] = s.aspect_ratio;
  j["spheres_per_clump"] = s.spheres_per_clump;
  j["membership"] = s.membership;
  j["mass"] = s.template_mass;
  j["mass_column"] = s.mass_column ? nlohmann::ordered_json(*s.mass_column) : nlohmann::ordered_json(nullptr);
  j["walls"] = s.walls;
  j["worst_rigidity_deviation"] = s.worst_rigidity;
  j["rigidity_tolerance"] = s.rigidity_tolerance;
  j["worst_omega_disagreement"] = s.worst_omega_disagreement;
  j["step_first"] = s.first_step;
  j["step_last"] = s.last_step;
  j["duplicates"] = s.duplicates;
  j["dropped"] = s.dropped;
  j["text_bytes"] = s.text_bytes;
  j["file_bytes"] = s.file_bytes;
  j["seconds"] = s.seconds;
  j["mb_per_s"] = s.megabytes_per_second();
  j["units"] = io::to_string(s.units);
  if (s.scale.known())
    j["scale"] = {
        {"d_m", s.scale.length_m},
        {"sqrt_d_over_g_s", s.scale.time_s},
        {"m_kg", s.scale.mass_kg > 0 ? nlohmann::ordered_json(s.scale.mass_kg) : nlohmann::ordered_json(nullptr)}};
  j["notes"] = s.notes;
  return j;
}

}  // namespace

void register_import(CLI::App& root) {
  CLI::App* import = root.add_subcommand("import", "Import dumps of other codes into the rodflow schema");
  import->require_subcommand(1);

  struct Options {
    std::vector<std::string> inputs;
    std::string output;
    std::string scene;
    DumpFlags dump;
    bool json = false;
    ProgressFlags progress;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = import->add_subcommand("liggghts", "Import LIGGGHTS/LAMMPS `dump custom` text files (plain or .gz)");
  cmd->add_option("dumps", opt->inputs,
                  "dump files (one or many frames each; ordered by timestep), or a quoted pattern such as "
                  "'run/dump.cs.*.txt' that rodflow expands")
      ->required();
  cmd->add_option("-o,--output", opt->output, "output trajectory (.h5)")->required();
  cmd->add_option("--scene", opt->scene, "scene TOML: [scene] aspect_ratio, spheres_per_clump and [run] dt are used");
  add_dump_options(cmd, opt->dump);
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  add_progress_options(cmd, opt->progress);
  cmd->callback([opt] {
    io::ImportOptions o = opt->dump.import_options(opt->inputs, opt->scene);
    o.output = opt->output;
    auto meter = std::make_shared<ProgressMeter>(opt->progress.options());
    o.warn = [meter](const std::string& m) { meter->notice("rodflow: " + m); };
    if (meter->mode() != ProgressMode::kQuiet)
      o.progress = [meter, clock = Stopwatch()](std::size_t frames, std::uint64_t bytes) {
        if (meter->mode() == ProgressMode::kLive && frames % 10 != 0) return;
        meter->update([&] {
          char line[160];
          std::snprintf(line, sizeof line, "%s%zu frames, %.1f MB read, %.1f MB/s",
                        meter->mode() == ProgressMode::kLines ? "rodflow import: " : "", frames, bytes / 1e6,
                        bytes / 1e6 / std::max(1e-9, clock.seconds()));
          return std::string(line);
        });
      };
    std::string why;
    if (!o.IsValid(&why)) throw UsageError(why);
    for (const auto& p : o.inputs) require_input_file(p);
    if (o.scene) require_input_file(*o.scene);
    prepare_output_directory(o.output, notice_line);
    io::ImportSummary s;
    try {
      s = io::import_liggghts(o);
    } catch (...) {
      meter->finish();  // the error line must start a clean line
      throw;
    }
    meter->finish();
    if (opt->json)
      std::cout << summary_json(s, opt->output).dump(2) << "\n";
    else
      std::cout << s.one_line() << " -> " << opt->output << "\n";
  });
}

}  // namespace rodflow::tools
