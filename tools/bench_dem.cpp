// rodflow bench dem: the speed of minimal_dem on the downscaled CS scene of the shipped LIGGGHTS
// timing runs, optionally against LIGGGHTS on the same scene and with a dump's dump-to-answer
// time (rodflow/bench/dem_speed.h).
#include <iostream>
#include <memory>

#include "commands.h"
#include "rodflow/bench/dem_speed.h"
#include "rodflow/bench/dem_speed_report.h"

namespace rodflow::tools {

void register_bench_dem(CLI::App& bench) {
  struct Options {
    bench::DemSpeedOptions run;
    std::string clumps = "500", threads = "0", ranks = "1", scaling = "500,2000,8000,32000";
    bool json = false;
    bool no_cache = false;
  };
  auto opt = std::make_shared<Options>();
  bench::DemSpeedOptions& o = opt->run;
  CLI::App* cmd = bench.add_subcommand(
      "dem", "minimal_dem speed on the downscaled CS scene (grain-sphere-steps/s), optionally against LIGGGHTS");
  cmd->add_option("--clumps", opt->clumps, "R = 2 clump counts, e.g. 500,1000,2000 (Lx = 21 per 500 clumps)");
  cmd->add_option("--scaling", opt->scaling,
                  "clump counts of the scaling rows, beds tiled along x from the first --clumps bed (none: no scaling rows)")
      ->capture_default_str();
  cmd->add_option("--settle", o.settle, "settling time before the timed shear segment (LIGGGHTS timing: 7)");
  cmd->add_option("--shear-steps", o.shear_steps, "timed shear steps (LIGGGHTS timing: 50000)");
  cmd->add_option("--threads", opt->threads, "OpenMP thread counts, e.g. 1,2 (0 = all cores)");
  cmd->add_flag("--vs-liggghts", o.vs_liggghts, "also run the same scene with LIGGGHTS (deck writer) and print the ratio");
  cmd->add_option("--ranks", opt->ranks, "LIGGGHTS MPI ranks, 1 or 2 (e.g. 1,2)");
  cmd->add_option("--repeat", o.repeat, "rounds of every row, the engines alternating; each row keeps its best round");
  cmd->add_flag("--keep", o.keep, "keep the LIGGGHTS run folder");
  cmd->add_option("--dump", o.dump_to_answer.dump,
                  "also time `rodflow analyze DUMP` in the same run (dumps to answers), against --baseline")
      ->check(CLI::ExistingFile);
  cmd->add_option("--baseline", o.dump_to_answer.baseline, "numpy baseline script timed on --dump beside it")
      ->check(CLI::ExistingFile);
  cmd->add_option("--analyze-args", o.dump_to_answer.analyze_args,
                  "arguments added to `rodflow analyze DUMP` (e.g. --analyze-args=--dt,2e-5)")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_flag("--json", opt->json, "print JSON");
  cmd->add_flag("--no-cache", opt->no_cache,
                "do not cache the rate for `rodflow reproduce --dry-run` ($XDG_CACHE_HOME/rodflow/dem_speed.json)");
  cmd->callback([opt] {
    opt->run.clumps = bench::parse_int_list(opt->clumps, "bench dem: --clumps");
    opt->run.threads = bench::parse_int_list(opt->threads, "bench dem: --threads");
    opt->run.ranks = bench::parse_int_list(opt->ranks, "bench dem: --ranks");
    opt->run.scaling = opt->scaling == "none" ? std::vector<int>{} : bench::parse_int_list(opt->scaling, "bench dem: --scaling");
    if (!opt->no_cache) opt->run.cache = dem_speed_cache_path();
    const bench::DemSpeedResult r = bench::run_dem_speed(opt->run);
    if (!r.cached_to.empty()) notice_line("rate cached in " + r.cached_to.string() + " (rodflow reproduce --dry-run)");
    std::cout << (opt->json ? bench::dem_speed_json(r) : bench::dem_speed_table(r));
  });
}

}  // namespace rodflow::tools
