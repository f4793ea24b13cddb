#include "rodflow/report/table.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "rodflow/common/error.h"

namespace rodflow::report {

void Table::validate() const {
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (rows[r].size() != header.size())
      throw DataError("table '" + caption + "': row " + std::to_string(r) + " has " + std::to_string(rows[r].size()) +
                      " cells, header has " + std::to_string(header.size()));
}

namespace {

std::string markdown_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string latex_cell(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    switch (c) {
      case '&': case '%': case '$': case '#': case '_': case '{': case '}':
        out += '\\';
        out += c;
        break;
      case '\\': out += "\\textbackslash{}"; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      default:
        // UTF-8 "±" (0xC2 0xB1) and "–" (0xE2 0x80 0x93) become LaTeX math / dashes.
        if (static_cast<unsigned char>(c) == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xB1) {
          out += "$\\pm$";
          ++i;
        } else if (static_cast<unsigned char>(c) == 0xE2 && i + 2 < s.size() &&
                   static_cast<unsigned char>(s[i + 1]) == 0x80 && static_cast<unsigned char>(s[i + 2]) == 0x93) {
          out += "--";
          i += 2;
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string to_markdown(const Table& t) {
  t.validate();
  std::ostringstream o;
  if (!t.caption.empty()) o << "**" << t.caption << "**\n\n";
  o << "|";
  for (const auto& h : t.header) o << " " << markdown_cell(h) << " |";
  o << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) o << "---|";
  o << "\n";
  for (const auto& row : t.rows) {
    o << "|";
    for (const auto& c : row) o << " " << markdown_cell(c) << " |";
    o << "\n";
  }
  return o.str();
}

std::string to_latex(const Table& t, const std::string& label) {
  t.validate();
  std::ostringstream o;
  o << "\\begin{table}[ht]\n\\centering\n\\begin{tabular}{" << std::string(t.header.size(), 'l') << "}\n\\toprule\n";
  for (std::size_t i = 0; i < t.header.size(); ++i) o << (i ? " & " : "") << latex_cell(t.header[i]);
  o << " \\\\\n\\midrule\n";
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) o << (i ? " & " : "") << latex_cell(row[i]);
    o << " \\\\\n";
  }
  o << "\\bottomrule\n\\end{tabular}\n";
  if (!t.caption.empty()) o << "\\caption{" << latex_cell(t.caption) << "}\n";
  if (!label.empty()) o << "\\label{" << label << "}\n";
  o << "\\end{table}\n";
  return o.str();
}

std::string to_csv(const Table& t) {
  t.validate();
  std::ostringstream o;
  for (std::size_t i = 0; i < t.header.size(); ++i) o << (i ? "," : "") << csv_cell(t.header[i]);
  o << "\n";
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) o << (i ? "," : "") << csv_cell(row[i]);
    o << "\n";
  }
  return o.str();
}

std::string format_value(double v, int digits) {
  if (!std::isfinite(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string format_with_error(double v, double e) {
  if (!std::isfinite(v)) return "nan";
  if (!std::isfinite(e) || e <= 0.0) return format_value(v);
  // Decimal places that show the error with two significant digits.
  const int decimals = std::max(0, 1 - static_cast<int>(std::floor(std::log10(e))));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f ± %.*f", decimals, v, decimals, e);
  return buf;
}

}  // namespace rodflow::report
