// Sections of a benchmark report (rodflow/bench/report_section.h): a table's CSV file and its
// Markdown pointer, value cells, printf into a string.
#include "rodflow/bench/report_section.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_util.h"

namespace rodflow::bench {
namespace {

TEST(ReportSection, TableGoesToCsvAndMarkdown) {
  const test::TempDir dir;
  report::Table t;
  t.header = {"a", "b"};
  t.rows = {{"1", "2"}};
  std::ostringstream md;
  add_table(dir.path(), md, t, "t.csv");
  EXPECT_EQ(md.str(), report::to_markdown(t) + "\n(CSV: `t.csv`)\n\n");
  std::ifstream in(dir / "t.csv");
  std::stringstream csv;
  csv << in.rdbuf();
  EXPECT_EQ(csv.str(), report::to_csv(t));
}

TEST(ReportSection, ValueCells) {
  EXPECT_EQ(value_cell(std::numeric_limits<double>::quiet_NaN(), 0.1), "nan");
  EXPECT_EQ(value_cell(0.123456, 0), "0.1235");  // no error: four digits
  EXPECT_EQ(value_cell(0.123456, 0.01), "0.123 ± 0.010");
}

TEST(ReportSection, Strprintf) { EXPECT_EQ(strprintf("%-4s|%6.2f|%zu", "ab", 3.14159, std::size_t{7}), "ab  |  3.14|7"); }

}  // namespace
}  // namespace rodflow::bench
