// rodflow inspect: what a trajectory file holds (source, frames, time span, bodies, R, box,
// walls, schema version), as text or JSON; with --observables also the per-frame observables
// (kinetic energy, energy ledger, max overlap, contacts, top wall, ...) and the mean grain
// velocity, so that a user sees whether a run reached a steady or a flowing state.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rodflow/common/input_file.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::tools {

void register_inspect(CLI::App& root) {
  struct Options {
    std::string path;
    bool json = false, observables = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("inspect", "Summarise a rodflow trajectory file");
  cmd->add_option("trajectory", opt->path, "trajectory .h5")->required();
  cmd->add_flag("--json", opt->json, "print JSON");
  cmd->add_flag("--observables", opt->observables,
                "also print the per-frame observables and the mean grain velocity (CSV table; JSON: \"per_frame\")");
  cmd->callback([opt] {
    require_input_file(opt->path);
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
    j["author"] = h.author;
    if (h.scale.known())
      j["scale"] = {{"d_m", h.scale.length_m}, {"sqrt_d_over_g_s", h.scale.time_s}, {"m_kg", h.scale.mass_kg}};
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
    // Per frame: time, the header's observables, and the mean body velocity (vx, vy, vz).
    std::vector<std::string> columns{"time"};
    columns.insert(columns.end(), h.observables.begin(), h.observables.end());
    for (const char* c : {"mean_vx", "mean_vy", "mean_vz"}) columns.push_back(c);
    std::vector<std::vector<double>> rows;
    if (opt->observables)
      reader.for_each(0, frames, [&](const schema::Frame& f) {
        std::vector<double> row{f.time};
        row.insert(row.end(), f.observables.begin(), f.observables.end());
        double v[3] = {0, 0, 0};
        const std::size_t n = f.bodies();
        for (std::size_t b = 0; b < n; ++b)
          for (int a = 0; a < 3; ++a) v[a] += f.velocity[3 * b + a];
        for (double c : v) row.push_back(n ? c / static_cast<double>(n) : 0.0);
        rows.push_back(std::move(row));
      });
    if (opt->observables) {
      auto table = nlohmann::ordered_json::array();
      for (const auto& row : rows) {
        nlohmann::ordered_json r;
        for (std::size_t c = 0; c < columns.size(); ++c) r[columns[c]] = row[c];
        table.push_back(r);
      }
      j["per_frame"] = table;
    }
    if (opt->json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("%s: rodflow trajectory, schema %s, from %s, author %s\n", opt->path.c_str(),
                j["schema_version"].get<std::string>().c_str(), h.provenance.source.c_str(), h.author.c_str());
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
    if (h.scale.known()) {
      std::printf("units: 1 d = %.10g m, 1 sqrt(d/g) = %.10g s", h.scale.length_m, h.scale.time_s);
      if (h.scale.mass_kg > 0) std::printf(", 1 m = %.10g kg", h.scale.mass_kg);
      std::printf("\n");
    }
    for (const auto& n : h.provenance.notes) std::printf("note: %s\n", n.c_str());
    if (!opt->observables) return;
    for (std::size_t c = 0; c < columns.size(); ++c) std::printf("%s%s", c ? "," : "", columns[c].c_str());
    std::printf("\n");
    for (const auto& row : rows) {
      for (std::size_t c = 0; c < row.size(); ++c) std::printf("%s%.8g", c ? "," : "", row[c]);
      std::printf("\n");
    }
  });
}

}  // namespace rodflow::tools
