// rodflow bench coverage: the measured 95% coverage of the collapse fit's interval of b on
// synthetic campaigns with a known b (rodflow/bench/coverage.h). Not a test;
// tests/fit/test_collapse_coverage.cpp asserts the band.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "rodflow/bench/coverage.h"
#include "rodflow/common/error.h"

namespace rodflow::tools {

void register_bench_coverage(CLI::App& bench) {
  struct Options {
    bench::CoverageSpec spec;
    std::string method = "jackknife-t";
    int campaigns = 400, bootstrap = 200;
    std::uint64_t seed = 1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand("coverage", "Coverage of the 95% interval of b on synthetic campaigns");
  cmd->add_option("--campaigns", opt->campaigns, "synthetic campaigns")->capture_default_str();
  cmd->add_option("--ci-method", opt->method, "jackknife-t | bootstrap-t")->capture_default_str();
  cmd->add_option("--bootstrap", opt->bootstrap, "bootstrap-t samples")->capture_default_str();
  cmd->add_option("--offset", opt->spec.realisation_offset_S, "sd of the realisation offset of S")->capture_default_str();
  cmd->add_option("--correlation", opt->spec.slice_correlation, "AR(1) slice correlation")->capture_default_str();
  cmd->add_option("--replicas", opt->spec.replicas, "replicas per aspect ratio")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "first campaign seed")->capture_default_str();
  cmd->callback([opt] {
    fit::CollapseFitOptions o;
    if (!fit::from_string(opt->method, &o.interval)) throw UsageError("--ci-method: '" + opt->method + "' is unknown");
    o.bootstrap_samples = opt->bootstrap;
    o.compare_forms = false;
    std::puts(bench::measure_coverage(opt->spec, o, opt->campaigns, opt->seed).BriefReport().c_str());
  });
}

}  // namespace rodflow::tools
