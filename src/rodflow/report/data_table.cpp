// Tables with a Markdown/LaTeX face and a numeric CSV face (data_table.h).
#include "rodflow/report/data_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rodflow/common/error.h"

namespace rodflow::report {
namespace {

constexpr const char* kMissing = "–";

// Decimal places that show `error` with two significant digits (as format_with_error does).
int decimals_for(double error) { return std::max(0, 1 - static_cast<int>(std::floor(std::log10(error)))); }

}  // namespace

Column text_column(const std::string& title, const std::string& description, const std::string& csv_name) {
  return {title, {{csv_name.empty() ? title : csv_name, true, "", description}}};
}

Column number_column(const std::string& title, const std::string& csv_name, const std::string& unit,
                     const std::string& description) {
  return {title, {{csv_name, false, unit, description}}};
}

Column value_error_column(const std::string& title, const std::string& csv_name, const std::string& unit,
                          const std::string& description) {
  return {title,
          {{csv_name, false, unit, description},
           {csv_name + "_err", false, unit, "standard error of " + csv_name}}};
}

Column interval_column(const std::string& title, const std::string& csv_name, const std::string& unit,
                       const std::string& description) {
  return {title,
          {{csv_name + "_lo", false, unit, "lower end: " + description},
           {csv_name + "_hi", false, unit, "upper end: " + description}}};
}

Column fraction_column(const std::string& title, const CsvColumn& numerator, const CsvColumn& denominator) {
  return {title, {numerator, denominator}};
}

Column csv_only(Column column) {
  column.title.clear();
  return column;
}

Column display_only(const std::string& title) { return {title, {}}; }

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

Cell text_cell(const std::string& text) { return {text.empty() ? kMissing : text, {text}}; }

Cell number_cell(double v, int digits) { return {std::isfinite(v) ? format_value(v, digits) : kMissing, {csv_number(v)}}; }

Cell count_cell(std::int64_t n) { return {std::to_string(n), {std::to_string(n)}}; }

Cell value_error_cell(double v, double e) {
  return {std::isfinite(v) ? format_with_error(v, e) : kMissing,
          {csv_number(v), std::isfinite(v) ? csv_number(e) : ""}};
}

Cell interval_cell(double lo, double hi, double error) {
  Cell c{kMissing, {csv_number(lo), csv_number(hi)}};
  if (!std::isfinite(lo) || !std::isfinite(hi)) return c;
  if (!std::isfinite(error) || error <= 0) {
    c.text = format_value(lo) + "–" + format_value(hi);
    return c;
  }
  const int d = decimals_for(error);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f–%.*f", d, lo, d, hi);
  c.text = buf;
  return c;
}

Cell fraction_cell(std::int64_t a, std::int64_t b) {
  return {std::to_string(a) + "/" + std::to_string(b), {std::to_string(a), std::to_string(b)}};
}

Cell custom_cell(std::string text, std::vector<double> numbers) {
  Cell c{text.empty() ? kMissing : std::move(text), {}};
  for (double v : numbers) c.csv.push_back(csv_number(v));
  return c;
}

Cell display_cell(std::string text) { return {text.empty() ? kMissing : std::move(text), {}}; }

void DataTable::validate() const {
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != columns.size())
      throw DataError("table '" + caption + "': row " + std::to_string(r) + " has " + std::to_string(rows[r].size()) +
                      " cells, the table has " + std::to_string(columns.size()) + " columns");
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (rows[r][c].csv.size() != columns[c].csv.size())
        throw DataError("table '" + caption + "': row " + std::to_string(r) + ", column '" + columns[c].title +
                        "' has " + std::to_string(rows[r][c].csv.size()) + " CSV cells, the column has " +
                        std::to_string(columns[c].csv.size()));
  }
}

Table DataTable::display() const {
  validate();
  Table t;
  t.caption = caption;
  for (const Column& c : columns)
    if (!c.title.empty()) t.header.push_back(c.title);
  for (const auto& row : rows) {
    std::vector<std::string> cells;
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (!columns[c].title.empty()) cells.push_back(row[c].text);
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::string to_csv(const DataTable& table) {
  table.validate();
  Table t;
  t.caption = table.caption;
  for (const Column& c : table.columns)
    for (const CsvColumn& k : c.csv) t.header.push_back(k.name);
  for (const auto& row : table.rows) {
    std::vector<std::string> cells;
    for (const Cell& cell : row) cells.insert(cells.end(), cell.csv.begin(), cell.csv.end());
    t.rows.push_back(std::move(cells));
  }
  return to_csv(t);
}

std::string units_csv(const DataTable& table) {
  Table t;
  t.header = {"column", "kind", "unit", "description"};
  for (const Column& c : table.columns)
    for (const CsvColumn& k : c.csv) t.rows.push_back({k.name, k.text ? "text" : "number", k.unit, k.description});
  return to_csv(t);
}

}  // namespace rodflow::report
