// Campaign plan (issue 5 item 5): for each realisation of each case of a manifest (a case with
// replicas = N has N, named <case>.r1 .. <case>.rN, scene seed = the case's seed + k - 1; with
// N = 1 the realisation is named as the case and keeps its seed), the resolved scene (the same
// library calls as `rodflow scene --preset P --set k=v ...`: scene::preset, scene::set,
// scene::resolve, scene::to_toml), its cost in grain-sphere steps (minimal_dem's work measure:
// steps x spheres), the frames its trajectory must hold, the work file names, and whether an
// existing trajectory can be reused: a rodflow minimal_dem trajectory whose provenance records the
// SHA-256 of the same scene text and which holds every frame of the run (docs/trajectory-schema.md: a killed
// run keeps its complete frames, so a short file is a run to redo).
// A LIGGGHTS case (engine = "liggghts") has the same scene (seed + k - 1 for replica k, so its
// deck's seeds follow), the deck `rodflow deck` writes for it on `ranks` ranks (io/liggghts_deck.h:
// its steps, as LIGGGHTS counts them, give the cost, and its dumps the frames) in
// <work>/<name>.liggghts/, and an imported trajectory that is reused when it records the same
// scene text (`rodflow import liggghts --scene`) and holds every dump of the run.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "rodflow/campaign/manifest.h"

namespace rodflow::campaign {

// One realisation of a case: what it runs and where its files go.
struct CasePlan {
  const Case* spec = nullptr;
  std::string name;                  // realisation_name(): the work files' stem
  std::string group;                 // the case's name (`rodflow analyze --group`)
  int replica = 1;                   // 1..spec->replicas (`rodflow analyze --replica`)
  std::int64_t seed = 0;             // simulated: the scene's insertion seed
  std::string scene_toml;            // simulated: the scene file's text
  std::string scene_sha256;          // of scene_toml
  double aspect_ratio = 0;           // simulated: R
  std::int64_t bodies = 0;           // simulated: N_p
  std::int64_t spheres_per_body = 0;
  std::int64_t steps = 0;            // simulated: total steps (settle + prep + run)
  std::int64_t frames = 0;           // simulated: frames the complete trajectory holds
  double simulated_time = 0;         // simulated: settle + prep + run time
  double cost = 0;                   // grain-sphere steps (0 for imports)
  std::uintmax_t dump_bytes = 0;     // imports: the dumps' size
  std::filesystem::path scene_file, trajectory, analysis;  // work files
  // LIGGGHTS cases: the deck's folder, its dump pattern (dump.<name>.*.txt), the time step and the
  // time its driven stage starts (the first dump; `rodflow analyze --shear-start`).
  std::filesystem::path deck_dir;
  std::string dump_pattern;
  double dt = 0;
  double shear_start = 0;
  Engine engine() const { return spec->engine; }
  bool liggghts() const { return spec->simulated && spec->engine == Engine::kLiggghts; }
};

// Realisation `replica` (1..c.replicas) of a case. Throws DataError naming the manifest and case
// when the scene does not resolve or its seed + replica - 1 overflows.
CasePlan plan_case(const Manifest& m, const Case& c, const std::filesystem::path& work_dir, int replica = 1);
// Every realisation of a case, replica 1 first.
std::vector<CasePlan> plan_realisations(const Manifest& m, const Case& c, const std::filesystem::path& work_dir);

enum class Reuse { kMissing, kReusable, kStale, kForeign };
struct ReuseCheck {
  Reuse state = Reuse::kMissing;
  std::string reason;  // why it is stale or foreign
};
// kReusable: the trajectory matches the plan. kStale: re-simulate over it: a trajectory of the
// case's engine (minimal_dem; LIGGGHTS: a `liggghts import` that records a scene) of another scene,
// one of the other engine from the same scene text (the case changed engine), or an incomplete
// one. kForeign: anything else (another source, unreadable): not ours to overwrite.
ReuseCheck check_trajectory(const CasePlan& plan);

}  // namespace rodflow::campaign
