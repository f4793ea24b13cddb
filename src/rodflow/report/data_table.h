// A report table with two faces (docs/report.md "CSV files"): every cell carries the text a reader
// sees in report.md and tables.tex ("0.412 ± 0.013", "3/12", "–" for a missing value) and the
// cells a script reads in the CSV file (numbers only: the value and its error in two columns,
// an empty cell for a missing value). Each column of the CSV has a name, a kind (text or number),
// a unit and a description, written beside it as NAME.units.csv (units_csv).
//
// Units are the reduced units of docs/conventions.md: lengths in d, velocities in sqrt(g d), rates
// in sqrt(g/d), times in sqrt(d/g), angles in degrees; "1" marks a dimensionless number.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "rodflow/report/table.h"

namespace rodflow::report {

// One column of the CSV file.
struct CsvColumn {
  std::string name;
  bool text = false;  // a text column (names, words); the others hold numbers or nothing
  std::string unit;   // "" for text
  std::string description;
};

// One column of the table: its title in Markdown/LaTeX ("" : shown only in the CSV) and the CSV
// columns it becomes (none: shown only in Markdown/LaTeX).
struct Column {
  std::string title;
  std::vector<CsvColumn> csv;
};

// A text column; the CSV name defaults to the title.
Column text_column(const std::string& title, const std::string& description, const std::string& csv_name = "");
// A number with its unit.
Column number_column(const std::string& title, const std::string& csv_name, const std::string& unit,
                     const std::string& description);
// A value and its error: CSV columns NAME and NAME_err.
Column value_error_column(const std::string& title, const std::string& csv_name, const std::string& unit,
                          const std::string& description);
// An interval: CSV columns NAME_lo and NAME_hi.
Column interval_column(const std::string& title, const std::string& csv_name, const std::string& unit,
                       const std::string& description);
// Two numbers shown as "a/b" (e.g. slices used / slices): CSV columns a and b.
Column fraction_column(const std::string& title, const CsvColumn& numerator, const CsvColumn& denominator);
// Only in the CSV / only in Markdown and LaTeX.
Column csv_only(Column column);
Column display_only(const std::string& title);

struct Cell {
  std::string text;              // Markdown / LaTeX
  std::vector<std::string> csv;  // one entry per CSV column of its Column
};

// Cells. Missing values (non-finite numbers, empty text) show as "–" and leave the CSV cell empty.
Cell text_cell(const std::string& text);
Cell number_cell(double value, int digits = 4);
Cell count_cell(std::int64_t n);
Cell value_error_cell(double value, double error);  // text: format_with_error
Cell interval_cell(double lo, double hi, double error);  // text "1.25–2.79" to the decimals the error sets
Cell fraction_cell(std::int64_t numerator, std::int64_t denominator);
// A cell whose text differs from its numbers (e.g. a value shown without its error).
Cell custom_cell(std::string text, std::vector<double> numbers);
Cell display_cell(std::string text);  // for a display_only column
// The CSV cell of one number: 10 significant digits, "" when not finite.
std::string csv_number(double value);

struct DataTable {
  std::string caption;
  std::vector<Column> columns;
  std::vector<std::vector<Cell>> rows;

  // Throws DataError when a row or a cell does not match the columns.
  void validate() const;
  // The table of report.md and tables.tex (to_markdown, to_latex).
  Table display() const;
};

// The CSV file: a header row of CSV names, then one row per table row (RFC 4180 quoting).
std::string to_csv(const DataTable& table);
// The units sidecar NAME.units.csv: "column,kind,unit,description", one row per CSV column, in order.
std::string units_csv(const DataTable& table);

}  // namespace rodflow::report
