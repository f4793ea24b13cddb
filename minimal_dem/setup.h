// From a scene file (rodflow::scene::Scene, docs/scene-file.md) to the engine's Setup: templates,
// bodies, walls and the contact law. Custom scenes map one to one; the bumpy lattice of the
// paper's walls (fixed d = 1 spheres on a triangular lattice of spacing 1.5d, Sec. II) is built
// here for the presets.
#pragma once
#include <vector>

#include "minimal_dem/system.h"
#include "rodflow/scene/scene.h"

namespace rodflow::dem {

// The paper's bumpy-wall lattice (geometry/bump_lattice.h: spacing 1.5 d, rows centred between
// sidewalls or, with periodic y, an even number of rows) as sphere centres in the plane z = z0.
std::vector<Vec3> bump_lattice(double lx, double ly, double z0, bool periodic_y);

// The contact law, gravity, dt and skin of a (resolved) scene.
void apply_common(const scene::Scene& scene, Setup& setup);

// A custom scene: [box], [[wall]] planes (named "wall1", ...), [[body]]s. Throws UsageError
// for another kind.
Setup custom_setup(const scene::Scene& scene);

}  // namespace rodflow::dem
