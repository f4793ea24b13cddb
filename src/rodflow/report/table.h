// A plain table (header + rows of already formatted cells) rendered as Markdown, LaTeX
// (booktabs tabular) or CSV (RFC 4180 quoting). Numbers are formatted by the caller with
// format_value / format_with_error so that every report shows the same digits.
#pragma once
#include <string>
#include <vector>

namespace rodflow::report {

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // Throws DataError when a row's width differs from the header's.
  void validate() const;
};

std::string to_markdown(const Table& table);
std::string to_latex(const Table& table, const std::string& label);
std::string to_csv(const Table& table);

// "0.123" with `digits` significant digits; "nan" for non-finite values.
std::string format_value(double value, int digits = 4);
// "0.412 ± 0.013": the error to 2 significant digits and the value to the same decimal place.
std::string format_with_error(double value, double error);

}  // namespace rodflow::report
