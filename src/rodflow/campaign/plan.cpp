// Campaign plan: resolved scenes, costs, work files and trajectory reuse (see plan.h).
#include "rodflow/campaign/plan.h"

#include <cmath>
#include <limits>

#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/io/liggghts_deck.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/scene/scene.h"

namespace rodflow::campaign {
namespace fs = std::filesystem;

CasePlan plan_case(const Manifest& m, const Case& c, const fs::path& work_dir, int replica) {
  if (replica < 1 || replica > c.replicas)
    throw DataError(m.path.string() + ": case '" + c.name + "': no replica " + std::to_string(replica) + " (it has " +
                    std::to_string(c.replicas) + ")");
  CasePlan p;
  p.spec = &c;
  p.name = realisation_name(c, replica);
  p.group = c.name;
  p.replica = replica;
  p.scene_file = work_dir / (p.name + ".scene.toml");
  p.trajectory = work_dir / (p.name + ".h5");
  p.analysis = work_dir / (p.name + ".analysis.h5");
  if (!c.simulated) {
    for (const auto& d : c.dumps) p.dump_bytes += fs::file_size(d);
    return p;
  }
  scene::Scene s = scene::preset(scene::kind_from_string(c.preset));
  try {
    for (const auto& [k, v] : c.scene) scene::set(s, k, v);
    if (s.seed > std::numeric_limits<std::int64_t>::max() - (c.replicas - 1))
      throw DataError("seed " + std::to_string(s.seed) + " + " + std::to_string(c.replicas - 1) +
                      " (replicas - 1) overflows a 64-bit seed");
    s.seed += replica - 1;  // replica 1 is the case's own seed
    s = scene::resolve(s);
  } catch (const Error& e) {
    throw DataError(m.path.string() + ": case '" + c.name + "': " + e.what());
  }
  p.seed = s.seed;
  p.scene_toml = scene::to_toml(s);
  p.scene_sha256 = sha256_hex(p.scene_toml);
  p.aspect_ratio = s.aspect_ratio;
  p.bodies = s.n_particles;
  p.spheres_per_body = geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump).spheres;
  p.dt = s.dt;
  if (c.engine == Engine::kLiggghts) {
    // The deck `rodflow deck <name>.scene.toml --name <name> --ranks N` writes: from the scene
    // file's text, as that command reads it.
    io::Deck deck;
    try {
      io::DeckOptions o;
      o.name = p.name;
      o.ranks = c.ranks;
      deck = io::make_liggghts_deck(scene::from_toml(p.scene_toml, p.scene_file.string()), o);
    } catch (const Error& e) {
      throw DataError(m.path.string() + ": case '" + c.name + "': engine liggghts: " + e.what());
    }
    p.deck_dir = work_dir / (p.name + ".liggghts");
    p.dump_pattern = deck.dump_pattern;
    p.steps = deck.steps;
    p.frames = deck.dump_frames();
    p.shear_start = deck.shear_start();
    p.simulated_time = static_cast<double>(p.steps) * s.dt;
    p.cost = static_cast<double>(p.steps) * static_cast<double>(deck.grain_spheres);
    return p;
  }
  // As minimal_dem's Run counts them (minimal_dem/preparation.cpp): each stage rounded to steps.
  auto steps = [&](double t) { return static_cast<std::int64_t>(std::llround(t / s.dt)); };
  if (s.kind == scene::Kind::kCustom) p.steps = steps(s.settle_time + s.run_time);
  else if (s.kind == scene::Kind::kSsh) p.steps = steps(s.settle_time) + steps(s.prep_time) + steps(s.run_time);
  else p.steps = steps(s.settle_time) + steps(s.run_time);
  // As `rodflow simulate` writes them: the initial frame, then one every output_interval (the
  // last one at the end of the run).
  const std::int64_t every = std::max<std::int64_t>(1, std::llround(s.output_interval / s.dt));
  p.frames = 1 + (p.steps + every - 1) / every;
  p.simulated_time = p.steps * s.dt;
  p.cost = static_cast<double>(p.steps) * static_cast<double>(p.bodies * p.spheres_per_body);
  return p;
}

std::vector<CasePlan> plan_realisations(const Manifest& m, const Case& c, const fs::path& work_dir) {
  std::vector<CasePlan> out;
  for (int k = 1; k <= c.replicas; ++k) out.push_back(plan_case(m, c, work_dir, k));
  return out;
}

ReuseCheck check_trajectory(const CasePlan& plan) {
  ReuseCheck r;
  std::error_code ec;
  if (!fs::exists(plan.trajectory, ec)) return r;
  try {
    const schema::TrajectoryReader reader(plan.trajectory);
    const auto& header = reader.header();
    const auto& prov = header.provenance;
    // What made it: minimal_dem from a scene file (its first input), or a LIGGGHTS import that
    // records the scene file's text.
    const bool by_minimal_dem = prov.source == "minimal_dem";
    const bool by_liggghts = prov.source == "liggghts import" && !header.scene.toml.empty();
    const bool same_scene = by_minimal_dem ? !prov.inputs.empty() && prov.inputs.front().sha256 == plan.scene_sha256
                                           : by_liggghts && sha256_hex(header.scene.toml) == plan.scene_sha256;
    const bool own_engine = plan.liggghts() ? by_liggghts : by_minimal_dem;
    const bool other_engine = plan.liggghts() ? by_minimal_dem : by_liggghts;
    if (!own_engine && !(other_engine && same_scene)) {
      r.state = Reuse::kForeign;
      r.reason = "its source is '" + prov.source + "', not " +
                 (plan.liggghts() ? "a LIGGGHTS import with its scene (rodflow import liggghts --scene)" : "minimal_dem");
      return r;
    }
    if (!own_engine) {
      r.state = Reuse::kStale;
      r.reason = "it was made by " + std::string(by_minimal_dem ? "minimal_dem" : "LIGGGHTS") +
                 " from this scene; the case's engine is now " + to_string(plan.engine());
      return r;
    }
    if (!same_scene) {
      r.state = Reuse::kStale;
      r.reason = std::string("it was ") + (by_liggghts ? "run" : "simulated") + " from another scene (scene sha256 differs)";
      return r;
    }
    const auto frames = static_cast<std::int64_t>(reader.frames());
    const std::int64_t last = reader.steps().empty() ? -1 : reader.steps().back();
    if (frames != plan.frames || last != plan.steps) {
      r.state = Reuse::kStale;
      r.reason = "it is incomplete (" + std::to_string(frames) + " of " + std::to_string(plan.frames) +
                 " frames, last step " + std::to_string(last) + " of " + std::to_string(plan.steps) + ")";
      return r;
    }
    r.state = Reuse::kReusable;
    return r;
  } catch (const Error& e) {
    r.state = Reuse::kForeign;
    r.reason = std::string("it does not read as a rodflow trajectory (") + e.what() + ")";
    return r;
  }
}

}  // namespace rodflow::campaign
