// SceneHints: the few settings the LIGGGHTS importer takes from a scene file (docs/scene-file.md):
// [scene] aspect_ratio and spheres_per_clump, [run] dt. Everything else in the file is kept
// only as text for the trajectory's /parameters/scene. This is deliberately not the scene-file
// module (minimal_dem owns that): it reads these three keys with toml++ and nothing more.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "rodflow/schema/trajectory.h"

namespace rodflow::io {

struct SceneHints {
  std::optional<double> aspect_ratio;
  std::optional<int> spheres_per_clump;  // 0: the paper's rule for aspect_ratio
  std::optional<double> dt;              // only when > 0 (0 means "default" in a scene file)
  std::string toml;                      // the whole file
};

// Throws DataError "FILE:LINE: ..." for an unreadable file, a TOML syntax error or a key of
// the wrong type.
SceneHints read_scene_hints(const std::filesystem::path& path);

// The scene keys `rodflow analyze --scene` takes where the trajectory has none: shear_start =
// [run] settle_time (the drive starts after the deposition), aspect_ratio, ly, v_tilde, mu_p,
// mu_w, m_tilde, psi_deg, seed (the case table's columns and the series of the report), lx (when
// > 0) and kind. The file is validated by scene::load_file before this is called.
void apply_scene_file(const std::filesystem::path& path, schema::SceneParameters& scene);

}  // namespace rodflow::io
