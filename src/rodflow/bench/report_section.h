// Sections of a benchmark report written into a report directory: a table goes to a CSV file and
// into the Markdown with a pointer to that file; a figure is rendered under figures/ (or, without
// gnuplot, its script is kept and the Markdown says why there is no image); a value with its
// error becomes one cell; printf-style lines of the terminal summaries become strings.
#pragma once
#include <filesystem>
#include <ostream>
#include <string>

#include "rodflow/report/figure.h"
#include "rodflow/report/table.h"

namespace rodflow::bench {

// Validates the table, writes DIR/CSV and appends its Markdown and "(CSV: `CSV`)".
void add_table(const std::filesystem::path& dir, std::ostream& md, const report::Table& t, const std::string& csv);

// Renders into DIR/figures and appends the image link (or the note that it was not rendered).
void add_figure(const std::filesystem::path& dir, std::ostream& md, const report::Figure& f);

// "nan" for a non-finite value, the value alone (4 digits) without a positive error, else v ± e.
std::string value_cell(double value, double error);

// printf into a string (lines of up to 1023 characters).
__attribute__((format(printf, 1, 2))) std::string strprintf(const char* format, ...);

}  // namespace rodflow::bench
