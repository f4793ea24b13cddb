// Report tables with two faces (report/data_table.h): report.md and tables.tex show "0.412 ± 0.013"
// and "–", the CSV has the value and its error in two number columns and empty cells for missing
// values; columns shown only on one face; the units sidecar lists every CSV column in order; a
// row or cell that does not match its columns is refused.
#include "rodflow/report/data_table.h"

#include <limits>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

DataTable sample() {
  DataTable t;
  t.caption = "Cases";
  t.columns = {text_column("case", "the case"), value_error_column("S ± err", "S", "1", "order parameter"),
               interval_column("95% CI", "b_ci95", "1", "interval of b"), number_column("L_y", "L_y", "d", "width"),
               fraction_column("slices used", {"slices_used", false, "1", "used"}, {"slices", false, "1", "all"}),
               csv_only(text_column("", "where k comes from", "k_source")), display_only("note")};
  t.rows.push_back({text_cell("cs_R2"), value_error_cell(0.41234, 0.0131), interval_cell(2.04, 3.071, 0.26),
                    number_cell(10), fraction_cell(3, 12), Cell{"", {"fit"}}, display_cell("steady")});
  t.rows.push_back({text_cell("dump"), value_error_cell(kNaN, kNaN), interval_cell(kNaN, kNaN, kNaN), number_cell(kNaN),
                    fraction_cell(0, 4), Cell{"", {""}}, display_cell("")});
  return t;
}

TEST(DataTable, CsvHoldsNumbersAndEmptyCells) {
  EXPECT_EQ(to_csv(sample()),
            "case,S,S_err,b_ci95_lo,b_ci95_hi,L_y,slices_used,slices,k_source\n"
            "cs_R2,0.41234,0.0131,2.04,3.071,10,3,12,fit\n"
            "dump,,,,,,0,4,\n");
}

TEST(DataTable, DisplayKeepsTheFormattedText) {
  const Table d = sample().display();
  EXPECT_EQ(d.header, (std::vector<std::string>{"case", "S ± err", "95% CI", "L_y", "slices used", "note"}));
  EXPECT_EQ(d.rows[0], (std::vector<std::string>{"cs_R2", "0.412 ± 0.013", "2.04–3.07", "10", "3/12", "steady"}));
  EXPECT_EQ(d.rows[1], (std::vector<std::string>{"dump", "–", "–", "–", "0/4", "–"}));
}

TEST(DataTable, UnitsSidecarListsEveryCsvColumn) {
  EXPECT_EQ(units_csv(sample()),
            "column,kind,unit,description\n"
            "case,text,,the case\n"
            "S,number,1,order parameter\n"
            "S_err,number,1,standard error of S\n"
            "b_ci95_lo,number,1,lower end: interval of b\n"
            "b_ci95_hi,number,1,upper end: interval of b\n"
            "L_y,number,d,width\n"
            "slices_used,number,1,used\n"
            "slices,number,1,all\n"
            "k_source,text,,where k comes from\n");
}

TEST(DataTable, MismatchedRowsAreRefused) {
  DataTable t = sample();
  t.rows[0].pop_back();
  EXPECT_THROW(to_csv(t), DataError);
  t = sample();
  t.rows[0][1] = text_cell("0.41 ± 0.01");  // one CSV cell where the column has two
  EXPECT_THROW(to_csv(t), DataError);
  EXPECT_EQ(csv_number(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(csv_number(std::numeric_limits<double>::infinity()), "");
}

}  // namespace
}  // namespace rodflow::report
