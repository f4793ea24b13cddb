#include "rodflow/report/figure.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"

namespace rodflow::report {
namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

const char* style_clause(SeriesStyle s) {
  switch (s) {
    case SeriesStyle::kLines: return "with lines lw 2";
    case SeriesStyle::kErrorBars: return "with yerrorbars pt 7 ps 0.8";
    case SeriesStyle::kLinesPoints: return "with linespoints pt 7 ps 0.8";
    case SeriesStyle::kPoints: break;
  }
  return "with points pt 7 ps 0.8";
}

}  // namespace

std::string gnuplot_script(const Figure& f) {
  std::ostringstream o;
  o.precision(10);
  o << "# rodflow figure '" << f.name << "': data inline; render with gnuplot 5\n";
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const auto& ser = f.series[s];
    if (ser.x.size() != ser.y.size() || (!ser.y_err.empty() && ser.y_err.size() != ser.y.size()))
      throw DataError("figure " + f.name + ": series '" + ser.title + "' has arrays of different lengths");
    o << "$data" << s << " << EOD\n";
    for (std::size_t i = 0; i < ser.x.size(); ++i) {
      if (!std::isfinite(ser.x[i]) || !std::isfinite(ser.y[i])) continue;
      if ((f.log_x && ser.x[i] <= 0) || (f.log_y && ser.y[i] <= 0)) continue;
      o << ser.x[i] << " " << ser.y[i];
      if (!ser.y_err.empty()) o << " " << (std::isfinite(ser.y_err[i]) ? ser.y_err[i] : 0.0);
      o << "\n";
    }
    o << "EOD\n";
  }
  o << "set title " << quoted(f.title) << " noenhanced\n";
  o << "set xlabel " << quoted(f.x_label) << " noenhanced\nset ylabel " << quoted(f.y_label) << " noenhanced\n";
  o << "set key outside right top box\nset grid\n";
  if (f.log_x) o << "set logscale x\n";
  if (f.log_y) o << "set logscale y\n";
  o << "plot ";
  bool first = true;
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    o << (first ? "" : ", \\\n     ") << "$data" << s << " using 1:2" << (f.series[s].y_err.empty() ? "" : ":3") << " "
      << style_clause(f.series[s].style) << " title " << quoted(f.series[s].title) << " noenhanced";
    first = false;
  }
  for (const auto& [expr, title] : f.functions) {
    o << (first ? "" : ", \\\n     ") << expr << " with lines dt 2 lw 2 title " << quoted(title) << " noenhanced";
    first = false;
  }
  if (first) o << "NaN notitle";
  o << "\n";
  return o.str();
}

bool gnuplot_available() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

RenderResult render(const Figure& f, const fs::path& dir) {
  RenderResult result;
  fs::create_directories(dir);
  const std::string body = gnuplot_script(f);
  const fs::path script = dir / (f.name + ".gp");
  write_text_atomically(script, body);
  result.files.push_back(script);
  if (!gnuplot_available()) {
    result.message = "gnuplot not installed: wrote " + script.string() + " only";
    return result;
  }
  for (const auto& [ext, terminal] : {std::pair<std::string, std::string>{"png", "pngcairo size 900,600 font 'Sans,11'"},
                                      {"svg", "svg size 900,600 dynamic font 'Sans,11'"}}) {
    AtomicOutput out(dir / (f.name + "." + ext));
    const fs::path driver = dir / (f.name + "." + ext + ".gp.tmp");
    write_text_atomically(driver, "set terminal " + terminal + "\nset output " + quoted(out.temporary_path().string()) +
                                      "\nload " + quoted(script.string()) + "\nset output\n");
    const std::string cmd = "gnuplot " + quoted(driver.string()) + " > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    fs::remove(driver);
    if (status != 0 || !fs::exists(out.temporary_path()) || fs::file_size(out.temporary_path()) == 0) {
      result.message = "gnuplot failed on " + script.string();
      return result;
    }
    out.commit();
    result.files.push_back(out.final_path());
  }
  result.rendered = true;
  return result;
}

}  // namespace rodflow::report
