// rodflow inspect: what a trajectory file holds (source, frames, time span, bodies, R, box,
// walls, schema version), as text or JSON.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::tools {

void register_inspect(CLI::App& root) {
  struct Options {
    std::string path;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("inspect", "Summarise a rodflow trajectory file");
  cmd->add_option("trajectory", opt->path, "trajectory .h5")->required();
  cmd->add_flag("--json", opt->json, "print JSON");
  cmd->callback([opt] {
    schema::TrajectoryReader reader(opt->path);
    const auto& h = reader.header();
    const std::size_t frames = reader.frames();
    schema::Frame first, last;
    if (frames > 0) {
      reader.read(0, first);
      reader.read(frames - 1, last);
    }
    nlohmann::ordered_json j;
    j["file"] = opt->path;
    j["schema_version"] = std::to_string(reader.version().major) + "." + std::to_string(reader.version().minor);
    j["source"] = h.provenance.source;
    j["created"] = h.provenance.created;
    j["frames"] = frames;
    j["time_first"] = frames ? reader.times().front() : 0.0;
    j["time_last"] = frames ? reader.times().back() : 0.0;
    j["step_first"] = frames ? reader.steps().front() : 0;
    j["step_last"] = frames ? reader.steps().back() : 0;
    j["bodies"] = h.bodies();
    auto templates = nlohmann::ordered_json::array();
    for (const auto& t : h.templates)
      templates.push_back({{"aspect_ratio", t.aspect_ratio}, {"spheres", t.spheres}, {"mass", t.mass}});
    j["templates"] = templates;
    j["boundary"] = {to_string(h.boundary[0]), to_string(h.boundary[1]), to_string(h.boundary[2])};
    j["origin"] = h.origin;
    j["box_edges_first"] = first.box_edges;
    j["box_edges_last"] = last.box_edges;
    auto walls = nlohmann::ordered_json::array();
    for (std::size_t w = 0; w < h.walls.size(); ++w) {
      nlohmann::ordered_json wj{{"name", h.walls[w].name}, {"kind", h.walls[w].kind}};
      if (frames) wj["z_last"] = last.walls[w].position[2];
      walls.push_back(wj);
    }
    j["walls"] = walls;
    j["observables"] = h.observables;
    j["inputs"] = nlohmann::ordered_json::array();
    for (const auto& in : h.provenance.inputs) j["inputs"].push_back({{"path", in.path}, {"sha256", in.sha256}});
    j["notes"] = h.provenance.notes;
    if (opt->json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("%s: rodflow trajectory, schema %s, from %s\n", opt->path.c_str(),
                j["schema_version"].get<std::string>().c_str(), h.provenance.source.c_str());
    std::printf("frames %zu, t = %.6g .. %.6g (steps %lld .. %lld)\n", frames, j["time_first"].get<double>(),
                j["time_last"].get<double>(), static_cast<long long>(j["step_first"].get<std::int64_t>()),
                static_cast<long long>(j["step_last"].get<std::int64_t>()));
    std::printf("bodies %zu;", h.bodies());
    for (const auto& t : h.templates) std::printf(" template R = %g (%d spheres, m = %.5g)", t.aspect_ratio, t.spheres, t.mass);
    std::printf("\nbox origin (%g, %g, %g), edges (%g, %g, %g), boundary %s %s %s\n", h.origin[0], h.origin[1],
                h.origin[2], first.box_edges[0], first.box_edges[1], first.box_edges[2], to_string(h.boundary[0]).c_str(),
                to_string(h.boundary[1]).c_str(), to_string(h.boundary[2]).c_str());
    for (std::size_t w = 0; w < h.walls.size(); ++w)
      std::printf("wall %s (%s)%s\n", h.walls[w].name.c_str(), h.walls[w].kind.c_str(),
                  frames ? (", z at last frame " + std::to_string(last.walls[w].position[2])).c_str() : "");
    for (const auto& n : h.provenance.notes) std::printf("note: %s\n", n.c_str());
  });
}

}  // namespace rodflow::tools
