// rodflow bench stability: the stiff and extreme matrix of issue 6 (rodflow/bench/stability.h),
// each row a short run of a downscaled cell with its verdicts, printed as a Markdown table (the
// README's "Stability matrix"). Exit 1 when a row fails. Not a test; tests/minimal_dem/
// test_stability.cpp runs the short rows.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "commands.h"
#include "rodflow/bench/stability.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/report/table.h"
#include "rodflow/version.h"

namespace rodflow::tools {

void register_bench_stability(CLI::App& bench) {
  struct Options {
    std::string rows = ".*", output;
    bool small = false;
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand("stability", "Stiff and extreme matrix: NaN, lost bodies, overlap, ledger, refusals");
  cmd->add_option("--rows", opt->rows, "run only the rows whose name matches this regex");
  cmd->add_flag("--small", opt->small, "the ctest cells (40 clumps, 1 time unit sheared)");
  cmd->add_option("-o,--output", opt->output, "also write the Markdown table to this file");
  cmd->add_option("--threads", opt->threads, "OpenMP threads (0 = all cores)");
  cmd->callback([opt] {
    if (opt->threads > 0) omp_set_num_threads(opt->threads);
    std::regex pick;
    try {
      pick = std::regex(opt->rows);
    } catch (const std::regex_error&) {
      throw UsageError("--rows: not a regular expression: " + opt->rows);
    }
    const Stopwatch total;
    report::Table t;
    t.header = {"row", "what", "bodies", "dt", "steps", "NaN", "lost", "max overlap / d", "ledger", "verdict", "wall s"};
    int failed = 0;
    for (const auto& row : bench::stability_matrix(opt->small ? bench::MatrixSize::kTest : bench::MatrixSize::kBench)) {
      if (!std::regex_search(row.name, pick)) continue;
      std::fprintf(stderr, "bench stability: %s ...\n", row.name.c_str());
      const bench::StabilityResult r = bench::run_row(row);
      const auto& v = r.verdict;
      failed += !r.ok;
      const bool ran = !v.refused();
      auto cell = [&](double x) { return ran ? report::format_value(x, 3) : std::string("–"); };
      std::string ledger = "–";
      if (ran && std::isfinite(v.ledger))
        ledger = report::format_value(v.ledger, 2) + (v.conservative ? " (closure)" : " (R decrease)");
      std::string verdict = r.verdict_text;
      for (char& c : verdict)
        if (c == '|' || c == '\n') c = ' ';
      t.rows.push_back({row.name, row.description, ran ? std::to_string(v.bodies) : "–", report::format_value(v.dt, 3),
                        ran ? std::to_string(v.steps) : "–", ran ? (v.nan ? "yes" : "no") : "–", ran ? std::to_string(v.lost) : "–",
                        cell(v.max_overlap), ledger, verdict, report::format_value(v.wall_seconds, 3)});
    }
    std::ostringstream md;
    md << report::to_markdown(t) << "\n";
    md << "Bounds: max overlap < " << bench::kOverlapBound << " d; ledger < " << bench::kLedgerBound
       << " of the energy scale (R = E_0 + W_walls - E is the dissipation the ledger implies; it must not decrease). "
       << (opt->small ? "Small (ctest) cells. " : "Bench cells. ") << "rodflow " << kVersion << ", " << utc_timestamp()
       << ", " << omp_get_max_threads() << " threads, total " << report::format_value(total.seconds(), 3) << " s.\n";
    std::fputs(md.str().c_str(), stdout);
    if (!opt->output.empty()) write_text_atomically(opt->output, md.str());
    if (failed) throw DataError("bench stability: " + std::to_string(failed) + " row(s) failed");
  });
}

}  // namespace rodflow::tools
