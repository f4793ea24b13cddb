// The CSV tables of a campaign: one codec for writing, reading and printing them (campaign_csv.h).
#include "rodflow/campaign/campaign_csv.h"

#include <algorithm>
#include <ostream>

#include "rodflow/common/error.h"

namespace rodflow::campaign {
namespace {

std::size_t code_points(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

}  // namespace

std::string format_csv(const CsvTable& t) { return report::to_csv(t); }

CsvTable parse_csv(const std::string& text, const std::string& where) {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string> cells;
  std::string current;
  bool quoted = false, row_open = false;
  std::size_t line_no = 1, row_start = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (!row_open) row_start = line_no;
    row_open = true;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        current += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line_no;
        current += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(std::move(current));
      current.clear();
    } else if (c == '\n' || (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
      if (c == '\r') ++i;
      cells.push_back(std::move(current));
      current.clear();
      lines.push_back(std::move(cells));
      cells.clear();
      row_open = false;
      ++line_no;
    } else {
      current += c;
    }
  }
  if (quoted) throw DataError(where + ": line " + std::to_string(row_start) + ": unterminated quoted cell");
  if (row_open) {
    cells.push_back(std::move(current));
    lines.push_back(std::move(cells));
  }
  CsvTable t;
  if (lines.empty()) return t;
  t.header = std::move(lines.front());
  for (std::size_t r = 1; r < lines.size(); ++r) {
    if (lines[r].size() != t.header.size())
      throw DataError(where + ": row " + std::to_string(r + 1) + ": " + std::to_string(lines[r].size()) +
                      " cells, the header has " + std::to_string(t.header.size()));
    t.rows.push_back(std::move(lines[r]));
  }
  return t;
}

void print_aligned(const CsvTable& t, std::ostream& os) {
  std::vector<const std::vector<std::string>*> all{&t.header};
  for (const auto& r : t.rows) all.push_back(&r);
  std::vector<std::size_t> width;
  for (const auto* r : all)
    for (std::size_t i = 0; i < r->size(); ++i) {
      if (width.size() <= i) width.push_back(0);
      width[i] = std::max(width[i], code_points((*r)[i]));
    }
  for (const auto* r : all) {
    std::string out;
    for (std::size_t i = 0; i < r->size(); ++i) out += (*r)[i] + std::string(width[i] - code_points((*r)[i]) + 2, ' ');
    while (!out.empty() && out.back() == ' ') out.pop_back();
    os << "  " << out << "\n";
  }
}

}  // namespace rodflow::campaign
