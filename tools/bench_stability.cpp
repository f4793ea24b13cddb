// rodflow bench stability: the stiff and extreme matrix (rodflow/bench/stability_report.h), each
// row a short run of a downscaled cell with its verdicts, printed as a Markdown table (the
// README's "Stability matrix"). Exit 1 when a row fails. Not a test; tests/bench/test_stability.cpp
// runs the short rows.
#include <omp.h>

#include <cstdio>
#include <memory>

#include "commands.h"
#include "rodflow/bench/stability_report.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"

namespace rodflow::tools {

void register_bench_stability(CLI::App& bench) {
  struct Options {
    bench::StabilityReportOptions run;
    std::string output;
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand("stability", "Stiff and extreme matrix: NaN, lost bodies, overlap, ledger, refusals");
  cmd->add_option("--rows", opt->run.rows, "run only the rows whose name matches this regex");
  cmd->add_flag("--small", opt->run.small, "the ctest cells (40 clumps, 1 time unit sheared)");
  cmd->add_option("-o,--output", opt->output, "also write the Markdown table to this file");
  cmd->add_option("--threads", opt->threads, "OpenMP threads (0 = all cores)");
  cmd->callback([opt] {
    if (opt->threads > 0) omp_set_num_threads(opt->threads);
    const bench::StabilityReport r = bench::run_stability(opt->run);
    std::fputs(r.markdown.c_str(), stdout);
    if (!opt->output.empty()) write_text_atomically(opt->output, r.markdown);
    if (r.failed) throw DataError("bench stability: " + std::to_string(r.failed) + " row(s) failed");
  });
}

}  // namespace rodflow::tools
