// Report tables: Markdown, LaTeX and CSV renderings with their escaping, and the number formats
// every report uses (value ± error with the error to two significant digits).
#include "rodflow/report/table.h"

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::report {
namespace {

Table sample() {
  Table t;
  t.caption = "cases";
  t.header = {"case", "S", "k"};
  t.rows = {{"cs_R2", format_with_error(0.4123, 0.0131), "0.31"}, {"a|b_c,\"d\"", "1", "2"}};
  return t;
}

TEST(Table, Markdown) {
  const std::string md = to_markdown(sample());
  EXPECT_NE(md.find("| case | S | k |\n|---|---|---|\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| cs_R2 | 0.412 ± 0.013 | 0.31 |"), std::string::npos) << md;
  EXPECT_NE(md.find("a\\|b_c"), std::string::npos) << md;  // a pipe would split the cell
}

TEST(Table, Latex) {
  const std::string tex = to_latex(sample(), "tab:cases");
  EXPECT_NE(tex.find("cs\\_R2 & 0.412 $\\pm$ 0.013 & 0.31 \\\\"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\label{tab:cases}"), std::string::npos);
  EXPECT_NE(tex.find("\\begin{tabular}{lll}"), std::string::npos);
}

TEST(Table, CsvQuotesOnlyWhenNeeded) {
  const std::string csv = to_csv(sample());
  EXPECT_NE(csv.find("case,S,k\n"), std::string::npos);
  EXPECT_NE(csv.find("\"a|b_c,\"\"d\"\"\",1,2\n"), std::string::npos) << csv;
}

TEST(Table, RaggedRowsAreAnError) {
  Table t = sample();
  t.rows[1].pop_back();
  EXPECT_THROW(to_markdown(t), DataError);
}

TEST(Table, NumberFormats) {
  EXPECT_EQ(format_with_error(2.6143, 0.0512), "2.614 ± 0.051");
  EXPECT_EQ(format_with_error(123.4, 12.0), "123 ± 12");
  EXPECT_EQ(format_with_error(0.5, 0.0), "0.5");
  EXPECT_EQ(format_value(std::nan("")), "nan");
  EXPECT_EQ(format_value(0.123456, 3), "0.123");
}

}  // namespace
}  // namespace rodflow::report
