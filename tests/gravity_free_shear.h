// The SS cell without gravity that the top-wall load tests run in both engines (minimal_dem:
// tests/minimal_dem/test_top_wall_load.cpp; LIGGGHTS: tests/io/test_liggghts_deck.cpp), small
// enough for seconds: 400 spheres of diameter 1 +- 0.2 (no crystal), 9 d x 5.2 d, about 9 d deep,
// soft (kn = 5e4: P d/kn = 2e-4) with dt = t_c/20, the top wall driven at V = 5 and pushed by the
// default pressure M_w g/(Lx Ly) (480 m g on the wall). Deposited under gravity for 7 time units,
// then g = 0; the load tests measure over t = 17 .. 57, leaving out the drive's first 10 time units
// (a strain of about 5).
#pragma once
#include "rodflow/scene/scene.h"

namespace rodflow::test {

inline constexpr double kGravityFreeWindowStart = 17.0;  // settle_time + 10

inline scene::Scene gravity_free_shear() {
  scene::Scene s = scene::preset(scene::Kind::kSs);
  s.gravity = false;
  s.top_wall_load = scene::TopWallLoad::kPressure;
  s.aspect_ratio = 1.0;
  s.polydispersity = 0.2;
  s.n_particles = 400;
  s.lx = 9.0;
  s.ly = 5.0;
  s.kn = 5e4;
  s.dt = 3.5e-4;  // about t_c/20 at the lightest pair (t_c/10 is the engine's limit)
  s.v_tilde = 5.0;
  s.settle_time = 7.0;
  s.run_time = 50.0;
  s.output_interval = 1.0;
  s.threads = 1;
  return scene::resolve(s, "gravity-free shear scene");
}

}  // namespace rodflow::test
