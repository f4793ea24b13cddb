// Sections of a benchmark report (see report_section.h).
#include "rodflow/bench/report_section.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "rodflow/common/atomic_output.h"

namespace rodflow::bench {

void add_table(const std::filesystem::path& dir, std::ostream& md, const report::Table& t, const std::string& csv) {
  t.validate();
  write_text_atomically(dir / csv, report::to_csv(t));
  md << report::to_markdown(t) << "\n(CSV: `" << csv << "`)\n\n";
}

void add_figure(const std::filesystem::path& dir, std::ostream& md, const report::Figure& f) {
  const report::RenderResult r = report::render(f, dir / "figures");
  if (r.rendered)
    md << "![" << f.title << "](figures/" << f.name << ".png)\n\n";
  else
    md << "Figure `figures/" << f.name << ".gp` (not rendered: " << r.message << ")\n\n";
}

std::string value_cell(double value, double error) {
  if (!std::isfinite(value)) return "nan";
  if (!(std::isfinite(error) && error > 0)) return report::format_value(value, 4);
  return report::format_with_error(value, error);
}

std::string strprintf(const char* format, ...) {
  char buf[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

}  // namespace rodflow::bench
