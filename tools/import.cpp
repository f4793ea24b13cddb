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
#include "rodflow/scene/scene.h"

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
    double dt = 0.0;
    std::string scene;
    int spheres_per_clump = 0;
    std::vector<int> grain_types{1};
    std::vector<int> wall_types;
    double rigidity_tolerance = io::ClumpOptions{}.rigidity_tolerance;
    std::string units = "reduced";
    double diameter = 0.0, gravity = 0.0, density = 0.0;
    std::string author;
    int gzip = 1;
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
  cmd->add_option("--dt", opt->dt,
                  "time step: time = step * dt, in the dump's units (seconds with --units si; default: the scene's "
                  "[run] dt, else time = step)");
  cmd->add_option("--units", opt->units,
                  "the dump's units: reduced (d = 1, as rodflow's; default) or si (LIGGGHTS `units si`: converted "
                  "with --diameter and --gravity)");
  CLI::Option* diameter = cmd->add_option("--diameter", opt->diameter,
                                          "--units si: the grain sphere diameter d, m (rodflow's unit of length)");
  CLI::Option* gravity =
      cmd->add_option("--gravity", opt->gravity, "--units si: the gravitational acceleration g, m/s^2 (default 9.81)");
  CLI::Option* density = cmd->add_option(
      "--density", opt->density,
      "--units si: the grain density, kg/m^3, for the unit of mass m (default: from the dump's mass column)");
  cmd->add_option("--author", opt->author, "the trajectory's H5MD author (default: $USER)");
  cmd->add_option("--scene", opt->scene, "scene TOML: [scene] aspect_ratio, spheres_per_clump and [run] dt are used");
  cmd->add_option("--spheres-per-clump", opt->spheres_per_clump,
                  "without a mol column: N consecutive atom ids per clump (default: the scene's template, else 1)");
  cmd->add_option("--grain-types", opt->grain_types, "atom types of grains (default 1); others are walls")->delimiter(',');
  cmd->add_option("--wall-types", opt->wall_types, "atom types of walls (default: every non-grain type)")->delimiter(',');
  cmd->add_option("--rigidity-tolerance", opt->rigidity_tolerance, "max sphere-spacing deviation from the template, d");
  cmd->add_option("--gzip", opt->gzip, "HDF5 gzip level (0 = off)")->check(CLI::Range(0, 9));
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  add_progress_options(cmd, opt->progress);
  cmd->callback([opt, diameter, gravity, density] {
    io::ImportOptions o;
    std::vector<std::filesystem::path> given(opt->inputs.begin(), opt->inputs.end());
    o.inputs = io::expand_inputs(given);  // a quoted 'dump.*.txt' is expanded here
    o.output = opt->output;
    if (opt->dt != 0.0) o.dt = opt->dt;
    if (!opt->scene.empty()) (void)scene::load_file(opt->scene);  // validated exactly as simulate validates it
    if (!opt->scene.empty()) o.scene = opt->scene;
    o.clumps.spheres_per_clump = opt->spheres_per_clump;
    o.clumps.grain_types = opt->grain_types;
    o.clumps.wall_types = opt->wall_types;
    o.clumps.rigidity_tolerance = opt->rigidity_tolerance;
    o.units = io::dump_units_from_string(opt->units);
    if (*diameter) o.diameter = opt->diameter;
    if (*gravity) o.gravity = opt->gravity;
    if (*density) o.density = opt->density;
    o.author = opt->author;
    o.write.gzip_level = opt->gzip;
    o.command_line = command_line();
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
