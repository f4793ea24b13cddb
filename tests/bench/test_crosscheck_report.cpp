// The cross-check report (rodflow/bench/crosscheck_report.h) rendered from a small constructed
// run: the comparison table, its CSV, the result section of report.md and the terminal summary,
// as exact text.
#include "rodflow/bench/crosscheck_report.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rodflow::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRoundOff = 1e-12;  // a slice centre shifted by 0.05 d

std::vector<ComparisonRow> rows() {
  return {{"v", 1.0, 0.5, 0.03, 0.45, 0.04}, {"S (global)", kNaN, 0.5, 0.01, 0.4, 0.01}, {"k (global)", kNaN, 1.0, kNaN, 1.0, 0.1}};
}

TEST(CrosscheckReport, ComparisonCsv) {
  EXPECT_EQ(comparison_csv(rows()),
            "quantity,z,minimal_dem,minimal_dem_err,liggghts,liggghts_err,difference,sigma_combined,score,agree\n"
            "\"v\",1,0.5,0.03,0.45,0.04,0.05,0.05,1,1\n"
            "\"S (global)\",nan,0.5,0.01,0.4,0.01,0.1,0.01414213562,7.071067812,0\n"
            "\"k (global)\",nan,1,nan,1,0.1,0,nan,nan,-1\n");
}

TEST(CrosscheckReport, TableCells) {
  const report::Table t = comparison_table(rows());
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0][1], "1");
  EXPECT_EQ(t.rows[0][6], "agree");
  EXPECT_EQ(t.rows[1][1], "global");
  EXPECT_EQ(t.rows[1][6], "DISAGREE");
  EXPECT_EQ(t.rows[2][4], "–");  // not comparable: no difference, score
  EXPECT_EQ(t.rows[2][5], "–");
  EXPECT_EQ(t.rows[2][6], "n/a");
}

CrosscheckRun small_run() {
  CrosscheckRun r;
  r.rows = rows();
  r.minimal_dem.wall_seconds = 12.5;
  r.liggghts.wall_seconds = 20.25;
  r.total_seconds = 40;
  r.figures = {"crosscheck_v"};
  return r;
}

TEST(CrosscheckReport, ResultSectionOfTheMarkdown) {
  const std::string md = crosscheck_markdown(small_run());
  const std::string result = "## Result: 1 of 2 comparisons agree\n\n" + report::to_markdown(comparison_table(rows())) +
                             "\n![crosscheck_v](figures/crosscheck_v.png)\n"
                             "\nFiles: `crosscheck.csv` (the table, numeric), `profiles_minimal_dem.csv`, "
                             "`profiles_liggghts.csv`, `scene.toml`, `figures/`.\n";
  ASSERT_GE(md.size(), result.size());
  EXPECT_EQ(md.substr(md.size() - result.size()), result);
  EXPECT_EQ(md.find("## Notes"), std::string::npos);  // none given
}

TEST(CrosscheckReport, NotesAndReusedTimings) {
  CrosscheckRun r = small_run();
  r.notes = "Why they differ.";
  r.reused = true;
  const std::string md = crosscheck_markdown(r);
  EXPECT_NE(md.find("\n## Notes\n\nWhy they differ.\n"), std::string::npos);
  EXPECT_NE(md.find("Wall times from the earlier run in the work directory"), std::string::npos);
}

TEST(CrosscheckReport, TerminalSummary) {
  EXPECT_EQ(crosscheck_summary(small_run(), "out", "/tmp/w"),
            report::to_markdown(comparison_table(rows())) +
                "\nbench crosscheck: 1 of 2 comparisons agree (|Δ| <= 2 σ_c); minimal_dem 12.5 s, LIGGGHTS 20.25 s "
                "(side by side), total 40 s -> out/report.md; work kept in /tmp/w\n");
}

TEST(CrosscheckReport, FigureOffsetsTheEnginesAndSkipsEmptySlices) {
  analysis::Profiles a;
  a.z = {1.0, 3.0};
  a.n = {0.0, 2.0};
  a.v = {0.1, 0.2};
  a.v_err = {0.01, kNaN};
  const report::Figure f = profile_figure(compared_profiles()[0], a, a, 5.0);
  EXPECT_EQ(f.name, "crosscheck_v");
  ASSERT_EQ(f.series.size(), 2u);
  ASSERT_EQ(f.series[0].x.size(), 1u);
  ASSERT_EQ(f.series[1].x.size(), 1u);
  EXPECT_NEAR(f.series[0].x[0], 2.95, kRoundOff);
  EXPECT_NEAR(f.series[1].x[0], 3.05, kRoundOff);
  EXPECT_EQ(f.series[0].y_err, std::vector<double>{0.0});  // a missing error is drawn as none
}

}  // namespace
}  // namespace rodflow::bench
