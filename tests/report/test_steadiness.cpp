// The report's Steadiness rows (report/steadiness.h) from a hand-built analysis result: slices
// without data are not counted, the criteria's counts and lowest strains, the drift test's
// tested / flagged / untested counts and largest |z| over all slices and over the admitted ones,
// a result without the drift test (all untested), and the table and CSV shapes.
#include "rodflow/report/steadiness.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "test_util.h"

namespace rodflow::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Six slices: 0 has no data; 1-4 kinematic_ok, 2-4 orientation_ok; slice 5 has data but is not
// admitted. Drift: 1 steady, 2 flagged by k, 3 untested, 4 steady, 5 flagged by S (|z| = 6).
analysis::AnalysisFile make_file(bool with_drift) {
  analysis::AnalysisFile f;
  analysis::Profiles& p = f.result.profiles;
  p.z = {1, 3, 5, 7, 9, 11};
  p.v = {kNaN, 0.9, 0.7, 0.5, 0.3, 0.1};
  p.strain = {kNaN, 6.0, 12.5, 20.0, 11.0, 2.0};
  p.kinematic_ok = {0, 1, 1, 1, 1, 0};
  p.orientation_ok = {0, 0, 1, 1, 1, 0};
  if (with_drift) {
    p.S_drift_z = {kNaN, 0.5, 1.0, kNaN, -1.5, 6.0};
    p.k_drift_z = {kNaN, -1.0, -2.5, kNaN, kNaN, 0.0};
    p.drift_tested = {0, 1, 1, 0, 1, 1};
    p.steady_ok = {0, 1, 0, 0, 1, 0};
  }
  f.result.options.strain_kinematic = 5.0;
  f.result.options.strain_orientation = 10.0;
  f.result.setup.strain_kinematic = 5.0;  // the thresholds used (given: the options')
  f.result.setup.strain_orientation = 10.0;
  f.result.options.drift_threshold = 2.0;
  f.result.global.window_frames = 40;
  f.result.setup.window_start = 10.0;
  f.result.setup.t_end = 30.0;
  return f;
}

TEST(Steadiness, RowCountsAndExtremes) {
  const SteadinessRow r = steadiness_row("R2", make_file(true));
  EXPECT_EQ(r.name, "R2");
  EXPECT_EQ(r.slices, 5u);
  EXPECT_EQ(r.kinematic_ok, 4u);
  EXPECT_EQ(r.orientation_ok, 3u);
  EXPECT_EQ(r.min_strain_kinematic, 6.0);
  EXPECT_EQ(r.min_strain_orientation, 11.0);
  EXPECT_EQ(r.tested, 4u);
  EXPECT_EQ(r.flagged, 2u);
  EXPECT_EQ(r.untested, 1u);
  EXPECT_EQ(r.admitted_tested, 3u);
  EXPECT_EQ(r.admitted_flagged, 1u);
  EXPECT_EQ(r.max_abs_z, 6.0);
  EXPECT_EQ(r.admitted_max_abs_z, 2.5);
  EXPECT_EQ(r.window_frames, 40u);
}

TEST(Steadiness, WithoutTheDriftTestEverySliceIsUntested) {
  const SteadinessRow r = steadiness_row("old", make_file(false));
  EXPECT_EQ(r.tested, 0u);
  EXPECT_EQ(r.untested, 5u);
  EXPECT_TRUE(std::isnan(r.max_abs_z));
  EXPECT_TRUE(std::isnan(r.admitted_max_abs_z));
}

TEST(Steadiness, TablesAndSection) {
  const std::vector<SteadinessRow> rows = {steadiness_row("R2", make_file(true)), steadiness_row("old", make_file(false))};
  const Table t = steadiness_table(rows);
  t.validate();
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][6], "6 (5)");
  EXPECT_EQ(t.rows[0][11], "1/3");
  EXPECT_EQ(t.rows[0][12], "6 (2.5)");
  EXPECT_EQ(t.rows[1][12], "– (–)");
  const std::string csv = to_csv(steadiness_csv_table(rows));
  std::istringstream lines(csv);
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  const auto cells = [](const std::string& line) {
    std::vector<std::string> out;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) out.push_back(c);
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
  };
  ASSERT_EQ(cells(header).size(), 21u);
  EXPECT_EQ(cells(header)[14], "drift_flagged");
  EXPECT_EQ(cells(first)[14], "2");
  EXPECT_EQ(cells(header)[18], "max_abs_z");
  EXPECT_EQ(cells(second)[18], "");  // none: an empty cell, not "nan"
  EXPECT_EQ(cells(header)[8], "strain_kinematic_source");
  EXPECT_EQ(cells(first)[8], "option");
  const std::string md = steadiness_section(rows);
  EXPECT_EQ(md.rfind("## Steadiness\n", 0), 0u);
  EXPECT_NE(md.find("1 of 3 tested slices flagged; 6 slices with data untested"), std::string::npos) << md;
  EXPECT_EQ(md.find("below the paper's"), std::string::npos);
  std::vector<SteadinessRow> lowered = rows;
  lowered[0].strain_kinematic = 1.5;
  EXPECT_NE(steadiness_section(lowered).find("1 case analysed with thresholds below the paper's"), std::string::npos);
}

}  // namespace
}  // namespace rodflow::report
