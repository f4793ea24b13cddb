// Input limits of a scene (docs/limits.md gives each with its reason): values beyond them are
// refused by scene::validate, naming the key, before anything is built from them (a clump
// template, a particle array, a bump lattice), so that a typing slip such as
// aspect_ratio = 1e9 fails at once instead of exhausting the memory.
#pragma once
#include <cstddef>
#include <cstdint>

namespace rodflow::scene::limits {

// [scene] aspect_ratio and [[body]] aspect_ratio: the paper's rods have R <= 4; at R = 20 a rod
// is twice the paper's cell width (10 d) and needs 39 spheres.
inline constexpr double kMaxAspectRatio = 20.0;
// [scene] spheres_per_clump: spheres closer than (R - 1)/63 d add nothing to the shape; the cost
// of a step grows with the sphere count.
inline constexpr int kMaxSpheresPerClump = 64;
// [scene] n_particles (given or derived from the area load): 1e6 clumps is about 200 times
// the paper's largest cell, days per unit of time.
inline constexpr std::int64_t kMaxParticles = 1'000'000;
// Grain spheres, n_particles times the spheres per clump: about 1 kB of memory each with its
// neighbour pairs, so 1e7 spheres need about 10 GB.
inline constexpr std::int64_t kMaxGrainSpheres = 10'000'000;
// [scene] lx, ly and every edge of a custom [box], in d: the paper's cells are at most 80 d
// long and `rodflow bench dem`'s 32000-clump bed is 1344 d long; 2000 d by 2000 d bumpy walls
// already hold about 2e6 spheres each.
inline constexpr double kMaxCellLength = 2000.0;
// [[body]] entries of a custom scene: verification scenes list a few bodies by hand, and the
// insertion check compares every pair of them.
inline constexpr std::int64_t kMaxCustomBodies = 10'000;
// [[wall]] entries: the engine marks the flat walls within reach of a sphere in a 32-bit mask.
inline constexpr std::size_t kMaxFlatWalls = 32;
// [run] skin, in d: the Verlet list holds every pair closer than d + skin; its size grows as
// (1 + skin)^3, and beyond 2 d a dense bed lists about 30 times the pairs in contact.
inline constexpr double kMaxSkin = 2.0;

}  // namespace rodflow::scene::limits
