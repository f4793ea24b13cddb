// The campaign CSV codec (campaign/campaign_csv.h): what format_csv writes parse_csv reads back
// cell for cell (quotes, commas, newlines, UTF-8), bad text is refused naming the file and line,
// and print_aligned pads columns by code points.
#include <gtest/gtest.h>

#include <sstream>

#include "rodflow/campaign/campaign_csv.h"
#include "rodflow/common/error.h"

namespace rodflow::campaign {
namespace {

TEST(CampaignCsv, RoundTripsQuotedCells) {
  CsvTable t;
  t.header = {"case", "note", "S"};
  t.rows = {{"R1", "plain", "0.5"}, {"R2", "a, b", "\"quoted\""}, {"R3", "two\nlines", "–"}, {"", "", ""}};
  const std::string text = format_csv(t);
  EXPECT_EQ(text.substr(0, 11), "case,note,S");
  EXPECT_NE(text.find("R2,\"a, b\",\"\"\"quoted\"\"\"\n"), std::string::npos) << text;
  const CsvTable back = parse_csv(text, "t.csv");
  EXPECT_EQ(back.header, t.header);
  EXPECT_EQ(back.rows, t.rows);
}

TEST(CampaignCsv, AcceptsCrLfAndAMissingLastNewline) {
  const CsvTable t = parse_csv("a,b\r\n1,2\r\n3,4", "x.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"3", "4"}));
  EXPECT_TRUE(parse_csv("", "empty.csv").header.empty());
}

TEST(CampaignCsv, RefusesRaggedRowsAndOpenQuotesNamingTheFile) {
  try {
    parse_csv("a,b\n1,2\n3\n", "cases.csv");
    ADD_FAILURE() << "ragged row accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("cases.csv: row 3"), std::string::npos) << e.what();
  }
  try {
    parse_csv("a,b\n\"1,2\n", "cases.csv");
    ADD_FAILURE() << "open quote accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("cases.csv: line 2"), std::string::npos) << e.what();
  }
  CsvTable bad;
  bad.header = {"a", "b"};
  bad.rows = {{"1"}};
  EXPECT_THROW(format_csv(bad), DataError);
}

TEST(CampaignCsv, PrintsAlignedColumnsByCodePoints) {
  CsvTable t;
  t.header = {"case", "S"};
  t.rows = {{"R1", "0.5 ± 0.1"}, {"long_name", "–"}};
  std::ostringstream os;
  print_aligned(t, os);
  EXPECT_EQ(os.str(),
            "  case       S\n"
            "  R1         0.5 ± 0.1\n"
            "  long_name  –\n");
}

}  // namespace
}  // namespace rodflow::campaign
