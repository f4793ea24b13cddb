// rodflow clump: prints the clump template for an aspect ratio (geometry/clump_template.h).
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/geometry/clump_template.h"

namespace rodflow::tools {

void register_clump(CLI::App& root) {
  struct Options {
    double aspect_ratio = 2.0;
    int spheres = 0;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("clump", "Print the clump template (spheres, volume, mass, inertia) for R");
  cmd->add_option("--aspect-ratio,-R", opt->aspect_ratio, "aspect ratio R = a/d (>= 1)")->required();
  cmd->add_option("--spheres", opt->spheres, "sphere count (default: the paper's rule)");
  cmd->add_flag("--json", opt->json, "print JSON");
  cmd->callback([opt] {
    const auto t = geometry::make_clump_template(opt->aspect_ratio, opt->spheres);
    if (opt->json) {
      nlohmann::ordered_json j;
      j["aspect_ratio"] = t.aspect_ratio;
      j["spheres"] = t.spheres;
      j["diameter"] = t.diameter;
      j["offsets"] = t.offsets;
      j["radii"] = t.radii;
      j["volume"] = t.volume;
      j["mass"] = t.mass;
      j["mass_ratio"] = t.mass_ratio;
      j["inertia"] = t.inertia;
      j["rule"] = t.rule;
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("R = %g: %d spheres (%s), spacing %.6g d\n", t.aspect_ratio, t.spheres, t.rule.c_str(),
                t.spheres > 1 ? t.offsets[1] - t.offsets[0] : 0.0);
    std::printf("offsets:");
    for (double o : t.offsets) std::printf(" %.6g", o);
    std::printf("\nvolume %.6f d^3, mass m_p/m = %.6f, inertia (axial, transverse) = %.6f, %.6f m d^2\n", t.volume,
                t.mass_ratio, t.inertia[0], t.inertia[1]);
  });
}

}  // namespace rodflow::tools
