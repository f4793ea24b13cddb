// The cross-check report (rodflow/bench/crosscheck_report.h) rendered from a small constructed
// run of two realisations per engine: the comparison table, its CSV, the realisations table with
// the beds' kinetic energy at the start of shear, the result section of report.md, the one-run
// fallback's wording and the terminal summary, as exact text where it is short.
#include "rodflow/bench/crosscheck_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace rodflow::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRoundOff = 1e-12;  // a slice centre shifted by 0.05 d

std::vector<ComparisonRow> rows() {
  return {{"v", 1.0, {{0.4, 0.6}, {0.03, 0.03}}, {{0.45, 0.45}, {0.04, 0.04}}},
          {"S (global)", kNaN, {{0.5, 0.52}, {0.01, 0.01}}, {{0.4, 0.42}, {0.01, 0.01}}},
          {"k (global)", kNaN, {{1.0, 1.0}, {kNaN, kNaN}}, {{1.0, 1.2}, {0.1, 0.1}}}};
}

TEST(CrosscheckReport, ComparisonCsv) {
  EXPECT_EQ(comparison_csv(rows()),
            "quantity,z,minimal_dem,minimal_dem_sem,minimal_dem_sd,minimal_dem_block_err,minimal_dem_n,"
            "liggghts,liggghts_sem,liggghts_sd,liggghts_block_err,liggghts_n,difference,sigma_combined,score,basis,agree\n"
            "\"v\",1,0.5,0.1,0.1414213562,0.03,2,0.45,0,0,0.04,2,0.05,0.1,0.5,realisations,1\n"
            "\"S (global)\",nan,0.51,0.01,0.01414213562,0.01,2,0.41,0.01,0.01414213562,0.01,2,0.1,0.01414213562,"
            "7.071067812,realisations,0\n"
            "\"k (global)\",nan,1,0,0,nan,2,1.1,0.1,0.1414213562,0.1,2,-0.1,0.1,1,realisations,1\n");
}

TEST(CrosscheckReport, TableCells) {
  const report::Table t = comparison_table(rows());
  ASSERT_EQ(t.rows.size(), 3u);
  ASSERT_EQ(t.header.size(), 14u);
  EXPECT_EQ(t.rows[0][1], "1");
  EXPECT_EQ(t.rows[0][2], "0.50 ± 0.10");  // mean ± standard error over the realisations
  EXPECT_EQ(t.rows[0][3], "0.14");         // sd between the realisations
  EXPECT_EQ(t.rows[0][4], "0.03");         // mean block error
  EXPECT_EQ(t.rows[0][5], "4.7");          // sd / block error = 0.1414 / 0.03
  EXPECT_EQ(t.rows[0][7], "0");            // LIGGGHTS's two realisations are equal
  EXPECT_EQ(t.rows[0][12], "realisations");
  EXPECT_EQ(t.rows[0][13], "agree");
  EXPECT_EQ(t.rows[1][1], "global");
  EXPECT_EQ(t.rows[1][13], "DISAGREE");
  EXPECT_EQ(t.rows[2][4], "–");  // no block error: no ratio either
  EXPECT_EQ(t.rows[2][5], "–");
}

CrosscheckRun small_run() {
  CrosscheckRun r;
  r.replicas = 2;
  r.rows = rows();
  r.rest_threshold = 1e-3;
  r.minimal_dem.realisations = {{"minimal_dem.r1", 1, 12.5, 10, 5, 0.1, 16.0, 2e-5},
                                {"minimal_dem.r2", 2, 13.5, 10, 5, 0.1, 16.0, 3e-3}};
  r.liggghts.realisations = {{"liggghts.r1", 1, 20.0, 10, 5, 0.1, 16.0, 1e-5}, {"liggghts.r2", 2, 20.25, 10, 5, 0.1, 16.0, kNaN}};
  r.total_seconds = 40;
  r.figures = {"crosscheck_v"};
  return r;
}

TEST(CrosscheckReport, BedsNotAtRestAreNamed) {
  const CrosscheckRun r = small_run();
  EXPECT_EQ(r.not_at_rest(), (std::vector<std::string>{"minimal_dem.r2", "liggghts.r2"}));  // above, unmeasured
  EXPECT_NEAR(r.minimal_dem.wall_seconds(), 26.0, kRoundOff);
  const report::Table t = realisations_table(r);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"minimal_dem.r1", "1", "16", "2e-05", "yes", "0.5", "–", "1", "–", "12.5"}));
  EXPECT_EQ(t.rows[1][4], "NO");
  EXPECT_EQ(t.rows[3][3], "–");
  EXPECT_EQ(t.rows[3][4], "NO");
  EXPECT_NE(crosscheck_markdown(r).find("**Not at rest when the shear started:** minimal_dem.r2 liggghts.r2."),
            std::string::npos);
}

TEST(CrosscheckReport, RealisationsCsvHasEveryValue) {
  const std::string csv = realisations_csv(small_run());
  EXPECT_EQ(csv.substr(0, csv.find('\n') + 1), "quantity,z,engine,realisation,seed,value,block_err\n");
  EXPECT_NE(csv.find("\"v\",1,minimal_dem,2,2,0.6,0.03\n"), std::string::npos);
  EXPECT_NE(csv.find("\"k (global)\",nan,liggghts,2,2,1.2,0.1\n"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 2 * 2);  // rows x engines x realisations
}

TEST(CrosscheckReport, ResultSectionOfTheMarkdown) {
  const std::string md = crosscheck_markdown(small_run());
  const std::string result = "## Result: 2 of 3 comparisons agree\n\n" + report::to_markdown(comparison_table(rows())) +
                             "\n![crosscheck_v](figures/crosscheck_v.png)\n"
                             "\nFiles: `crosscheck.csv` (the table, numeric), `realisations.csv` (every row's value per "
                             "realisation), `profiles_<run>.csv` (each realisation's slice profiles), `scene.toml`, "
                             "`figures/`.\n";
  ASSERT_GE(md.size(), result.size());
  EXPECT_EQ(md.substr(md.size() - result.size()), result);
  EXPECT_EQ(md.find("## Notes"), std::string::npos);  // none given
  EXPECT_NE(md.find("seeds 1–2 (realisation k: seed 1 + k − 1)"), std::string::npos);
  EXPECT_NE(md.find("With 2 realisations the standard error itself is uncertain (about ±71%"), std::string::npos);
}

TEST(CrosscheckReport, OneRealisationSaysItFallsBackToBlockErrors) {
  CrosscheckRun r = small_run();
  r.replicas = 1;
  const std::string md = crosscheck_markdown(r);
  EXPECT_NE(md.find("σ_c falls back to the block errors of the single runs"), std::string::npos);
  EXPECT_NE(crosscheck_summary(r, "out", "").find("block errors of one realisation per engine"), std::string::npos);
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
                "\nbench crosscheck: 2 of 3 comparisons agree (|Δ| <= 2 σ_c, σ_c from 2 realisations per engine); "
                "NOT at rest at the start of shear: minimal_dem.r2 liggghts.r2; minimal_dem 26 s, LIGGGHTS 40.25 s "
                "(2 at a time), total 40 s -> out/report.md; work kept in /tmp/w\n");
}

TEST(CrosscheckReport, FigureShowsMeansAndRealisationsOffsetPerEngine) {
  std::vector<ComparisonRow> r = rows();
  r.push_back({"v", 3.0, {{kNaN, kNaN}, {0.1, 0.1}}, {{0.2, kNaN}, {kNaN, 0.1}}});  // a: no value; b: one, no error
  const report::Figure f = profile_figure(compared_profiles()[0], r, 5.0);
  EXPECT_EQ(f.name, "crosscheck_v");
  ASSERT_EQ(f.series.size(), 4u);  // two means, two sets of realisations
  ASSERT_EQ(f.series[0].x.size(), 1u);
  ASSERT_EQ(f.series[1].x.size(), 2u);
  EXPECT_NEAR(f.series[0].x[0], 0.95, kRoundOff);
  EXPECT_NEAR(f.series[1].x[0], 1.05, kRoundOff);
  EXPECT_NEAR(f.series[0].y_err[0], 0.1, kRoundOff);          // the standard error of the mean
  EXPECT_EQ(f.series[1].y_err[1], 0.0);                       // a missing error is drawn as none
  EXPECT_EQ(f.series[2].y, (std::vector<double>{0.4, 0.6}));  // minimal_dem's realisations
  EXPECT_EQ(f.series[3].x.size(), 3u);
}

}  // namespace
}  // namespace rodflow::bench
