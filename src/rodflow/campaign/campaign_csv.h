// The CSV tables of a campaign (docs/campaign.md): `campaign.csv` (one row per realisation: its
// source, cost and wall times) and the report's `cases.csv`, read back to print the case
// table. One codec for both: comma-separated cells, a header row, a cell quoted with '"' when it
// holds a comma, a quote or a newline (a quote inside doubled), every row ending in '\n'. The
// writer is the report's (report/table.h to_csv, which writes cases.csv); this is its reader.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "rodflow/report/table.h"

namespace rodflow::campaign {

// A header and rows of cells (the caption is not part of a CSV file).
using CsvTable = report::Table;

// The table as CSV text. Throws DataError when a row's length differs from the header's.
std::string format_csv(const CsvTable& table);

// Parses CSV text (the format above; "\r\n" line ends are accepted). Throws DataError
// "WHERE: line N: ..." for an unterminated quote or a row whose length differs from the header's.
CsvTable parse_csv(const std::string& text, const std::string& where);

// The table as aligned columns (two spaces between columns, widths in UTF-8 code points), each
// line indented by two spaces: how `rodflow reproduce` prints the case table.
void print_aligned(const CsvTable& table, std::ostream& os);

}  // namespace rodflow::campaign
