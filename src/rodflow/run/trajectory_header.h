// The trajectory header of a minimal_dem run (docs/trajectory-schema.md): templates, bodies,
// walls, the observables' names and /parameters/scene, written once at the start of
// `rodflow simulate`. /parameters/scene is filled from ONE table of scene keys
// (scene_keys()): each key, where its value comes from (the resolved scene or the prepared
// run) and what it means; readers (the analysis, the report's case table) look these keys up.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "minimal_dem/preparation.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::run {

// One key of a trajectory's /parameters/scene.
struct SceneKey {
  enum class Type { kNumber, kString };
  const char* name;
  Type type;
  const char* meaning;
  std::function<double(const dem::Run&)> number;       // set when type == kNumber
  std::function<std::string(const dem::Run&)> string;  // set when type == kString
};

// Every key a minimal_dem trajectory carries in /parameters/scene, in one table.
const std::vector<SceneKey>& scene_keys();

// /parameters/scene of a prepared run: every key of scene_keys(), and the scene file's text.
schema::SceneParameters scene_parameters(const dem::Run& run, const std::string& scene_toml);

// Names of the per-frame observables, in the order of schema::Frame::observables
// (frame_observables.h fills them).
const std::vector<std::string>& observable_names();

// Where the header's provenance comes from.
struct HeaderSource {
  std::string scene_path;    // the scene file as the user named it
  std::string scene_toml;    // its text
  std::string command_line;  // the command as typed
  std::string author = "";   // the H5MD author (empty: schema::author_from_environment())
};

// The header of the trajectory of a prepared (not yet advanced) run.
schema::TrajectoryHeader make_header(const dem::Run& run, const HeaderSource& source);

}  // namespace rodflow::run
