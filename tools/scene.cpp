// rodflow scene: writes a complete scene file (docs/scene-file.md) from a preset, with every default
// written out and the derived values (N_p, Lx, Ly for y-periodic scenes, dt) filled in.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/scene/scene.h"

namespace rodflow::tools {

void register_scene(CLI::App& root) {
  struct Options {
    std::string preset = "cs";
    std::vector<std::string> sets;
    std::string output;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("scene", "Write a complete scene file (TOML) from a preset");
  cmd->add_option("--preset", opt->preset, "cs | ss | ssh | custom")->required();
  cmd->add_option("--set", opt->sets, "key=value (key or section.key; repeatable)");
  cmd->add_option("-o,--output", opt->output, "scene file to write")->required();
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  cmd->callback([opt] {
    scene::Scene s = scene::preset(scene::kind_from_string(opt->preset));
    for (const auto& kv : opt->sets) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw UsageError("--set " + kv + ": expected key=value");
      scene::set(s, kv.substr(0, eq), kv.substr(eq + 1));
    }
    try {
      s = scene::resolve(s);
    } catch (const DataError& e) {
      throw UsageError(e.what());  // the values came from the command line
    }
    prepare_output_directory(opt->output, notice_line);
    write_text_atomically(opt->output, scene::to_toml(s));
    const auto t = geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump);
    if (opt->json) {
      nlohmann::ordered_json j;
      j["file"] = opt->output;
      j["kind"] = scene::to_string(s.kind);
      j["aspect_ratio"] = s.aspect_ratio;
      j["spheres_per_clump"] = t.spheres;
      j["mass_ratio"] = t.mass_ratio;
      j["n_particles"] = s.n_particles;
      j["lx"] = s.lx;
      j["ly"] = s.ly;
      j["dt"] = s.dt;
      j["smallest_effective_mass"] = scene::smallest_effective_mass(s);
      j["contact_time"] = scene::contact_time(s, scene::smallest_effective_mass(s));
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("%s: %s scene, R = %g (%d spheres, m_p/m = %.4f), N_p = %lld, Lx = %g, Ly = %g, dt = %.6g\n",
                opt->output.c_str(), scene::to_string(s.kind).c_str(), s.aspect_ratio, t.spheres, t.mass_ratio,
                static_cast<long long>(s.n_particles), s.lx, s.ly, s.dt);
  });
}

}  // namespace rodflow::tools
