// rodflow export: a trajectory -> XDMF (ParaView), GSD (OVITO, HOOMD) or a LAMMPS dump
// (export/export.h, docs/export.md). Prints a one-line summary (or JSON).
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/common/error.h"
#include "rodflow/export/export.h"

namespace rodflow::tools {

void register_export(CLI::App& root) {
  struct Options {
    std::string trajectory, format, output, frames;
    bool bodies = false, spheres = false, json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("export", "Write a trajectory for ParaView (xdmf), OVITO/HOOMD (gsd) or "
                                                "LAMMPS/LIGGGHTS tools (lammps); see docs/export.md");
  cmd->add_option("trajectory", opt->trajectory, "trajectory .h5")->required();
  cmd->add_option("--format", opt->format,
                  "xdmf: XDMF sidecar pointing into the trajectory (+ OUT.derived.h5); gsd: HOOMD GSD; "
                  "lammps: LAMMPS dump custom text")
      ->required();
  cmd->add_option("-o,--output", opt->output, "output file")->required();
  cmd->add_option("--frames", opt->frames,
                  "frames as a Python slice start:stop:step of 0-based indices (negative from the end), "
                  "or one index k (default: all)");
  auto* bodies = cmd->add_flag("--bodies", opt->bodies, "one point per rigid body (default of xdmf and gsd)");
  cmd->add_flag("--spheres", opt->spheres,
                "the spheres of each body (default of lammps; xdmf: a spheres block beside the bodies; "
                "gsd: one particle per sphere with particles/body)")
      ->excludes(bodies);
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  cmd->callback([opt] {
    exporting::ExportOptions options;
    if (!exporting::from_string(opt->format, &options.format))
      throw UsageError("--format " + opt->format + ": expected xdmf, gsd or lammps");
    if (opt->bodies) options.layout = exporting::ExportLayout::kBodies;
    if (opt->spheres) options.layout = exporting::ExportLayout::kSpheres;
    options.frames = exporting::parse_frame_slice(opt->frames);
    options.output = opt->output;
    const auto s = exporting::export_trajectory(opt->trajectory, options);
    nlohmann::ordered_json j;
    j["format"] = to_string(s.format);
    j["layout"] = to_string(s.layout);
    j["frames"] = s.frames;
    j["bodies"] = s.bodies;
    j["spheres"] = s.spheres;
    j["files"] = nlohmann::ordered_json::array();
    for (const auto& f : s.files) j["files"].push_back(f.string());
    if (opt->json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::string files = s.files.front().string();
    for (std::size_t i = 1; i < s.files.size(); ++i) files += " + " + s.files[i].string();
    std::printf("exported %zu frames x %zu bodies%s as %s -> %s\n", s.frames, s.bodies,
                s.spheres ? (" (" + std::to_string(s.spheres) + " spheres)").c_str() : "", to_string(s.format).c_str(),
                files.c_str());
  });
}

}  // namespace rodflow::tools
