// The options that describe LIGGGHTS dump input, shared by `rodflow import liggghts` and
// `rodflow analyze` on dumps (commands.h: DumpFlags): one definition, the same meanings.
#include "commands.h"
#include "rodflow/io/liggghts_import.h"
#include "rodflow/scene/scene.h"

namespace rodflow::tools {

void add_dump_options(CLI::App* cmd, DumpFlags& f) {
  auto add = [&](CLI::Option* o) {
    f.given.push_back(o);
    return o;
  };
  add(cmd->add_option("--dt", f.dt,
                      "time step: time = step * dt, in the dump's units (seconds with --units si; default: the "
                      "scene's [run] dt, else time = step)"));
  add(cmd->add_option("--units", f.units,
                      "the dump's units: reduced (d = 1, as rodflow's; default) or si (LIGGGHTS `units si`: "
                      "converted with --diameter and --gravity)"));
  f.diameter_option = add(
      cmd->add_option("--diameter", f.diameter, "--units si: the grain sphere diameter d, m (rodflow's unit of length)"));
  f.gravity_option = add(
      cmd->add_option("--gravity", f.gravity, "--units si: the gravitational acceleration g, m/s^2 (default 9.81)"));
  f.density_option = add(cmd->add_option(
      "--density", f.density,
      "--units si: the grain density, kg/m^3, for the unit of mass m (default: from the dump's mass column)"));
  add(cmd->add_option("--author", f.author, "the trajectory's H5MD author (default: $USER)"));
  add(cmd->add_option("--spheres-per-clump", f.spheres_per_clump,
                      "without a mol column: N consecutive atom ids per clump (default: the scene's template, else 1)"));
  add(cmd->add_option("--grain-types", f.grain_types, "atom types of grains (default 1); others are walls")
          ->delimiter(','));
  add(cmd->add_option("--wall-types", f.wall_types, "atom types of walls (default: every non-grain type)")
          ->delimiter(','));
  add(cmd->add_option("--rigidity-tolerance", f.rigidity_tolerance,
                      "max sphere-spacing deviation from the template, d"));
  add(cmd->add_option("--gzip", f.gzip, "HDF5 gzip level of the trajectory (0 = off)")->check(CLI::Range(0, 9)));
  add(cmd->add_option("--threads", f.threads,
                      "worker threads parsing the dump frames and building their bodies (0: one per core, one "
                      "fewer when no trajectory is written, as the thread taking the frames in order then parses "
                      "too; the output is the same whatever the count)")
          ->check(CLI::NonNegativeNumber));
}

bool DumpFlags::any_given() const {
  for (const CLI::Option* o : given)
    if (o->count() > 0) return true;
  return false;
}

io::ImportOptions DumpFlags::import_options(const std::vector<std::string>& inputs, const std::string& scene) const {
  io::ImportOptions o;
  std::vector<std::filesystem::path> named(inputs.begin(), inputs.end());
  o.inputs = io::expand_inputs(named);  // a quoted 'dump.*.txt' is expanded here
  if (dt != 0.0) o.dt = dt;
  if (!scene.empty()) (void)scene::load_file(scene);  // validated exactly as simulate validates it
  if (!scene.empty()) o.scene = scene;
  o.clumps.spheres_per_clump = spheres_per_clump;
  o.clumps.grain_types = grain_types;
  o.clumps.wall_types = wall_types;
  o.clumps.rigidity_tolerance = rigidity_tolerance;
  o.units = io::dump_units_from_string(units);
  if (diameter_option && *diameter_option) o.diameter = diameter;
  if (gravity_option && *gravity_option) o.gravity = gravity;
  if (density_option && *density_option) o.density = density;
  o.author = author;
  o.write.gzip_level = gzip;
  o.threads = threads;
  o.command_line = command_line();
  return o;
}

}  // namespace rodflow::tools
