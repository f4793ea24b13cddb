// rodflow bench dem: speed of minimal_dem on the downscaled CS scene of the shipped LIGGGHTS
// timing runs (../shared/datasets/liggghts/README.md: 500 R = 2 clumps, Lx = 21, Ly = 10,
// kn = 5e6, dt = 2e-5, mu = 0.3; settling, then a timed shear segment). Prints
// grain-sphere-steps per second of the shear segment; LIGGGHTS 3.8 measured 6.0-7.4e6 on one
// core of this machine.
#include <omp.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "minimal_dem/preparation.h"
#include "rodflow/common/clock.h"

namespace rodflow::tools {

void register_bench_dem(CLI::App& bench) {
  struct Options {
    int clumps = 500;
    double settle = 7.0;
    std::int64_t shear_steps = 50000;
    int threads = 0;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand("dem", "minimal_dem speed on the downscaled CS scene (grain-sphere-steps/s)");
  cmd->add_option("--clumps", opt->clumps, "number of R = 2 clumps (Lx grows with it at 500 per Lx = 21)");
  cmd->add_option("--settle", opt->settle, "settling time before the timed shear segment");
  cmd->add_option("--shear-steps", opt->shear_steps, "timed shear steps (LIGGGHTS timing: 50000)");
  cmd->add_option("--threads", opt->threads, "OpenMP threads (0 = all cores)");
  cmd->add_flag("--json", opt->json, "print JSON");
  cmd->callback([opt] {
    if (opt->threads > 0) omp_set_num_threads(opt->threads);
    scene::Scene s = scene::preset(scene::Kind::kCs);
    // 500 clumps per Lx = 21 (whole bump periods), Ly = 10: the LIGGGHTS deck's load.
    s.lx = 21.0 * std::max(1, (opt->clumps + 250) / 500);
    s.n_particles = opt->clumps;
    s.kn = 5e6;
    s.mu_p = s.mu_w = 0.3;
    s.dt = 2e-5;
    s.settle_time = opt->settle;
    s.run_time = opt->shear_steps * s.dt;
    s = scene::resolve(s);
    Stopwatch setup_clock;
    dem::Run run(s);
    const std::int64_t settle_steps = std::llround(s.settle_time / s.dt);
    run.advance(settle_steps);
    const double settle_seconds = setup_clock.seconds();
    Stopwatch clock;
    run.advance(opt->shear_steps);
    const double seconds = clock.seconds();
    const double spheres = static_cast<double>(run.system().grain_spheres());
    const double rate = spheres * opt->shear_steps / seconds;
    const int threads = opt->threads > 0 ? opt->threads : omp_get_max_threads();
    if (opt->json) {
      nlohmann::ordered_json j;
      j["clumps"] = opt->clumps;
      j["grain_spheres"] = spheres;
      j["threads"] = threads;
      j["settle_steps"] = settle_steps;
      j["settle_seconds"] = settle_seconds;
      j["settle_kinetic_energy"] = run.settle_kinetic_energy();
      j["shear_steps"] = opt->shear_steps;
      j["shear_seconds"] = seconds;
      j["seconds_per_step"] = seconds / opt->shear_steps;
      j["grain_sphere_steps_per_second"] = rate;
      j["liggghts_1core_reference"] = {6.0e6, 7.4e6};
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("bench dem: %d R=2 clumps (%g grain spheres), %d threads: shear %.3g s/step, %.3g grain-sphere-steps/s "
                "(LIGGGHTS 3.8, 1 core: 6.0-7.4e6; ratio %.2f-%.2f); settling %lld steps in %.1f s, KE left %.3g\n",
                opt->clumps, spheres, threads, seconds / opt->shear_steps, rate, rate / 7.4e6, rate / 6.0e6,
                static_cast<long long>(settle_steps), settle_seconds, run.settle_kinetic_energy());
  });
}

}  // namespace rodflow::tools
