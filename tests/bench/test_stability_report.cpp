// The stability matrix as a report (rodflow/bench/stability_report.h) from constructed results:
// the cells of a row that ran and of a refused one, the lines under the table, the row pattern.
#include "rodflow/bench/stability_report.h"

#include <gtest/gtest.h>

#include <limits>

namespace rodflow::bench {
namespace {

StabilityResult ran() {
  StabilityResult r;
  r.row.name = "base";
  r.row.description = "40 clumps";
  r.verdict.bodies = 40;
  r.verdict.dt = 1e-4;
  r.verdict.steps = 20000;
  r.verdict.lost = 0;
  r.verdict.max_overlap = 0.0042;
  r.verdict.ledger = 0.0031;
  r.verdict.conservative = false;
  r.verdict.wall_seconds = 2.5;
  r.ok = true;
  r.verdict_text = "FAIL: a | b\nc";
  return r;
}

TEST(StabilityReport, CellsOfARowThatRan) {
  const std::vector<std::string> expected = {"base", "40 clumps", "40", "0.0001", "20000", "no", "0",
                                             "0.0042", "0.0031 (R decrease)", "FAIL: a   b c", "2.5"};
  EXPECT_EQ(stability_cells(ran()), expected);  // '|' and newlines would break the Markdown table
}

TEST(StabilityReport, CellsOfARefusedRow) {
  StabilityResult r = ran();
  r.verdict.refusal = "dt above the stable limit";
  r.verdict_text = "refused: dt above the stable limit";
  const std::vector<std::string> cells = stability_cells(r);
  EXPECT_EQ(cells[2], "–");
  EXPECT_EQ(cells[3], "0.0001");  // the dt that was refused
  EXPECT_EQ(cells[5], "–");
  EXPECT_EQ(cells[8], "–");
  r.verdict.dt = std::numeric_limits<double>::quiet_NaN();  // refused before a dt was chosen
  EXPECT_EQ(stability_cells(r)[3], "–");
}

TEST(StabilityReport, LinesUnderTheTable) {
  report::Table t = stability_table();
  t.rows.push_back(stability_cells(ran()));
  EXPECT_EQ(stability_markdown(t, true, "9.9", "2026-01-01T00:00:00Z", 2, 12.5),
            report::to_markdown(t) +
                "\nBounds: max overlap < 0.02 d; ledger < 0.01 of the energy scale (R = E_0 + W_walls - E is the "
                "dissipation the ledger implies; it must not decrease). Small (ctest) cells. rodflow 9.9, "
                "2026-01-01T00:00:00Z, 2 threads, total 12.5 s.\n");
}

TEST(StabilityReport, RowPatternMustBeARegex) {
  StabilityReportOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.rows = "([";
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why, "rows: not a regular expression: ([");
}

}  // namespace
}  // namespace rodflow::bench
