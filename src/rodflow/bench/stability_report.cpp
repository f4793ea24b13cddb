// The stability matrix as a report (see stability_report.h).
#include "rodflow/bench/stability_report.h"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>

#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/version.h"

namespace rodflow::bench {

using report::format_value;

bool StabilityReportOptions::IsValid(std::string* why) const {
  try {
    const std::regex check(rows);
  } catch (const std::regex_error&) {
    if (why) *why = "rows: not a regular expression: " + rows;
    return false;
  }
  return true;
}

report::Table stability_table() {
  report::Table t;
  t.header = {"row", "what", "bodies", "dt", "steps", "NaN", "lost", "max overlap / d", "ledger", "verdict", "wall s"};
  return t;
}

std::vector<std::string> stability_cells(const StabilityResult& r) {
  const RunVerdict& v = r.verdict;
  const bool ran = !v.refused();
  auto cell = [&](double x) { return ran ? format_value(x, 3) : std::string("–"); };
  std::string ledger = "–";
  if (ran && std::isfinite(v.ledger)) ledger = format_value(v.ledger, 2) + (v.conservative ? " (closure)" : " (R decrease)");
  std::string verdict = r.verdict_text;
  for (char& c : verdict)
    if (c == '|' || c == '\n') c = ' ';
  return {r.row.name, r.row.description, ran ? std::to_string(v.bodies) : "–",
          std::isfinite(v.dt) ? format_value(v.dt, 3) : "–",
          ran ? std::to_string(v.steps) : "–", ran ? (v.nan ? "yes" : "no") : "–", ran ? std::to_string(v.lost) : "–",
          cell(v.max_overlap), ledger, verdict, format_value(v.wall_seconds, 3)};
}

std::string stability_markdown(const report::Table& t, bool small, const std::string& version,
                               const std::string& timestamp, int threads, double seconds) {
  std::ostringstream md;
  md << report::to_markdown(t) << "\n";
  md << "Bounds: max overlap < " << kOverlapBound << " d; ledger < " << kLedgerBound
     << " of the energy scale (R = E_0 + W_walls - E is the dissipation the ledger implies; it must not decrease). "
     << (small ? "Small (ctest) cells. " : "Bench cells. ") << "rodflow " << version << ", " << timestamp << ", "
     << threads << " threads, total " << format_value(seconds, 3) << " s.\n";
  return md.str();
}

StabilityReport run_stability(const StabilityReportOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw UsageError("bench stability: " + why);
  const std::regex pick(o.rows);
  const Stopwatch total;
  report::Table t = stability_table();
  StabilityReport out;
  for (const auto& row : stability_matrix(o.small ? MatrixSize::kTest : MatrixSize::kBench)) {
    if (!std::regex_search(row.name, pick)) continue;
    std::fprintf(stderr, "bench stability: %s ...\n", row.name.c_str());
    const StabilityResult r = run_row(row);
    out.failed += !r.ok;
    t.rows.push_back(stability_cells(r));
  }
  out.markdown = stability_markdown(t, o.small, kVersion, utc_timestamp(), omp_get_max_threads(), total.seconds());
  return out;
}

}  // namespace rodflow::bench
