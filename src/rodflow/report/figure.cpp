#include "rodflow/report/figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <vector>

#include "rodflow/common/atomic_output.h"
#include "rodflow/common/error.h"

namespace rodflow::report {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kKeyRowsPerColumn = 12;  // a longer outside key continues in a second column
constexpr double kSinglePointHalfWidth = 0.25;  // an axis over one value spans it +-25% (at least +-0.5)
constexpr double kTickDecades = 2.0;            // log axes narrower than this get ticks at 2 and 5 too
constexpr std::size_t kTicks = 8, kPanelTicks = 5;  // most tick labels along a full-width / panel axis
constexpr double kPngDotsPerInch = 96.0;       // pngcairo sets type at 96 dpi: the PDF is the PNG's page at it

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The span of values on one axis (log: positive values only).
struct Span {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  bool log = false;
  void add(double v) {
    if (!std::isfinite(v) || (log && v <= 0)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  // The axis ends: the span with kRangeMargin on each side (a single value: +-kSinglePointHalfWidth
  // of it, at least 0.5; log axes: the same in decades).
  std::pair<double, double> ends() const {
    double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
    const double span = b - a;
    if (span > 0) {
      a -= kRangeMargin * span;
      b += kRangeMargin * span;
    } else {
      const double half = log ? 0.5 : std::max(0.5, kSinglePointHalfWidth * std::abs(a));
      a -= half;
      b += half;
    }
    if (log) a = std::pow(10.0, a), b = std::pow(10.0, b);
    return {a, b};
  }
  std::string range() const {
    const auto [a, b] = ends();
    std::ostringstream o;
    o.precision(10);
    o << "[" << a << ":" << b << "]";
    return o.str();
  }
  // Tick marks that fit: at most `most` on a linear axis (steps of 1, 2 or 5 x 10^k); on a log
  // axis the decades, with 2 and 5 between them when it spans fewer than kTickDecades decades,
  // every 1..9 x 10^k within one decade, and 1.2, 1.4, ... between them within half a decade
  // (a range of 0.07 to 0.15 gets labels above 0.1 too).
  std::string tics(const char* axis, std::size_t most) const {
    const auto [a, b] = ends();
    std::ostringstream o;
    o.precision(10);
    if (!log) {
      const double raw = (b - a) / static_cast<double>(most);
      const double mag = std::pow(10.0, std::floor(std::log10(raw)));
      double step = 10 * mag;
      for (double m : {1.0, 2.0, 5.0})
        if (m * mag >= raw) {
          step = m * mag;
          break;
        }
      o << "set " << axis << "tics " << step << "\n";
      return o.str();
    }
    const double decades = std::log10(b / a);
    const std::vector<double> mantissas = decades < 0.5   ? std::vector<double>{1, 1.2, 1.4, 1.6, 1.8, 2, 2.5, 3, 3.5, 4, 5, 6, 7, 8, 9}
                                          : decades < 1.0 ? std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}
                                          : decades < kTickDecades ? std::vector<double>{1, 2, 5}
                                                                   : std::vector<double>{1};
    o << "set " << axis << "tics (";
    bool first = true;
    for (int e = static_cast<int>(std::floor(std::log10(a))); e <= static_cast<int>(std::ceil(std::log10(b))); ++e)
      for (double m : mantissas) {
        const double v = m * std::pow(10.0, e);
        if (v < a || v > b) continue;
        o << (first ? "" : ", ") << v;
        first = false;
      }
    o << ")\n";
    return first ? "" : o.str();
  }
};

bool has_errors(const std::vector<double>& e) { return !e.empty(); }

// Every point of a series, its error bars included.
void add_series(const Series& s, Span* x, Span* y) {
  if (s.key_only) return;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    if ((x->log && s.x[i] <= 0) || (y->log && s.y[i] <= 0)) continue;
    const double ex = i < s.x_err.size() && std::isfinite(s.x_err[i]) ? std::abs(s.x_err[i]) : 0.0;
    const double ey = i < s.y_err.size() && std::isfinite(s.y_err[i]) ? std::abs(s.y_err[i]) : 0.0;
    for (double v : {s.x[i] - ex, s.x[i], s.x[i] + ex}) x->add(v);
    for (double v : {s.y[i] - ey, s.y[i], s.y[i] + ey}) y->add(v);
  }
}

std::string colour_clause(const Series& s) { return s.colour.empty() ? "" : " lc rgb " + quoted(s.colour); }

std::string style_clause(const Series& s) {
  const std::string pt = " pt " + std::to_string(s.point_type) + " ps 1.6";
  const std::string lw = " lw 3 dt " + std::to_string(s.dash_type);
  switch (s.style) {
    case SeriesStyle::kLines: return "with lines" + lw + colour_clause(s);
    case SeriesStyle::kErrorBars:
      if (has_errors(s.x_err)) return "with xyerrorbars" + pt + " lw 2" + colour_clause(s);
      if (has_errors(s.y_err)) return "with yerrorbars" + pt + " lw 2" + colour_clause(s);
      break;
    case SeriesStyle::kErrorLines:
      if (has_errors(s.x_err)) return "with xyerrorlines" + pt + " lw 2 dt " + std::to_string(s.dash_type) + colour_clause(s);
      if (has_errors(s.y_err)) return "with yerrorlines" + pt + " lw 2 dt " + std::to_string(s.dash_type) + colour_clause(s);
      return "with linespoints" + pt + lw + colour_clause(s);
    case SeriesStyle::kLinesPoints: return "with linespoints" + pt + lw + colour_clause(s);
    case SeriesStyle::kPoints: break;
  }
  return "with points" + pt + colour_clause(s);
}

std::string using_clause(const Series& s) {
  const bool bars = s.style == SeriesStyle::kErrorBars || s.style == SeriesStyle::kErrorLines;
  if (bars && has_errors(s.x_err)) return "using 1:2:4:3";
  if (bars && has_errors(s.y_err)) return "using 1:2:3";
  return "using 1:2";
}

// Panels sit at fixed places on the page (screen fractions), so that a key beside the last one
// does not squeeze it: plot areas between kPanelLeft and kPanelRight (kPanelRightWithKey when a
// panel has its key outside, which then starts at kPanelRightWithKey + kPanelKeyGap), kPanelGap
// apart (room for the next panel's tick labels and y label), from kPanelBottom to kPanelTop.
constexpr double kPanelLeft = 0.10, kPanelRight = 0.97, kPanelKeyGap = 0.02;
// The key beside the panels: its width from its longest entry, at kKeyCharWidth of the page per
// character of kFontPoints type and kKeySampleWidth for the line sample, within
// [kKeyMinWidth, kKeyMaxWidth]; the panels end kPanelKeyGap before it.
constexpr double kKeyCharWidth = 0.0085, kKeySampleWidth = 0.06, kKeyMinWidth = 0.12, kKeyMaxWidth = 0.40;
constexpr double kPanelGap = 0.09, kPanelBottom = 0.12, kPanelTop = 0.90;

// UTF-8 code points of a string (bytes that do not continue a character).
std::size_t code_points(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

struct PanelBox {
  bool placed = false;  // a panel of a multiplot (else gnuplot's own margins)
  double left = 0, right = 0, key_x = 0;
};

std::string key_clause(KeyPlace k, std::size_t entries, const PanelBox& box) {
  const std::string common = " Left reverse samplen 2 spacing 1.1 noenhanced";
  const std::string rows = " maxrows " + std::to_string(std::clamp(entries, std::size_t{1}, kKeyRowsPerColumn));
  switch (k) {
    case KeyPlace::kOutsideRight:
      if (box.placed) return "set key at screen " + std::to_string(box.key_x) + "," + std::to_string(kPanelTop) +
                             " left top vertical" + rows + common;
      return "set key outside right top vertical" + rows + common;
    // Inside keys without a background: gnuplot's width estimate of UTF-8 text is generous, and an
    // opaque box would hide the curves beside the text.
    case KeyPlace::kTopRight: return "set key inside right top" + common;
    case KeyPlace::kTopLeft: return "set key inside left top" + common;
    case KeyPlace::kBottomLeft: return "set key inside left bottom" + common;
    case KeyPlace::kBottomRight: return "set key inside right bottom" + common;
    case KeyPlace::kNone: break;
  }
  return "unset key";
}

// Data blocks of every series of the figure and its panels, numbered in order.
void write_data(const Figure& f, std::ostream& o, std::size_t* next) {
  for (const auto& ser : f.series) {
    if (ser.x.size() != ser.y.size() || (!ser.y_err.empty() && ser.y_err.size() != ser.y.size()) ||
        (!ser.x_err.empty() && ser.x_err.size() != ser.x.size()))
      throw DataError("figure " + f.name + ": series '" + ser.title + "' has arrays of different lengths");
    const std::size_t id = (*next)++;
    if (ser.key_only) continue;
    o << "$data" << id << " << EOD\n";
    for (std::size_t i = 0; i < ser.x.size(); ++i) {
      if (!std::isfinite(ser.x[i]) || !std::isfinite(ser.y[i])) continue;
      if ((f.log_x && ser.x[i] <= 0) || (f.log_y && ser.y[i] <= 0)) continue;
      o << ser.x[i] << " " << ser.y[i];
      if (!ser.y_err.empty() || !ser.x_err.empty())
        o << " " << (i < ser.y_err.size() && std::isfinite(ser.y_err[i]) ? ser.y_err[i] : 0.0);
      if (!ser.x_err.empty()) o << " " << (std::isfinite(ser.x_err[i]) ? ser.x_err[i] : 0.0);
      o << "\n";
    }
    o << "EOD\n";
  }
  for (const auto& p : f.panels) write_data(p, o, next);
}

// The settings and plot command of one set of axes (a panel: placed, fewer x ticks).
void write_plot(const Figure& f, std::ostream& o, std::size_t* next, bool title, const PanelBox& box) {
  const bool panel = box.placed;
  const std::string text = f.enhanced ? " enhanced" : " noenhanced";
  o << "unset logscale\nset autoscale\nset xtics autofreq\nset ytics autofreq\n";
  if (panel)
    o << "set lmargin at screen " << box.left << "\nset rmargin at screen " << box.right << "\nset bmargin at screen "
      << kPanelBottom << "\nset tmargin at screen " << kPanelTop << "\n";
  if (title) o << "set title " << quoted(f.title) << text << "\n";
  else o << "unset title\n";
  o << "set xlabel " << quoted(f.x_label) << text << "\nset ylabel " << quoted(f.y_label) << text << "\n";
  std::vector<std::string> titles;  // each shown once
  for (const auto& s : f.series)
    if (!s.title.empty() && std::find(titles.begin(), titles.end(), s.title) == titles.end()) titles.push_back(s.title);
  const std::size_t entries = f.functions.size() + titles.size();
  o << key_clause(f.key, entries, box) << "\nset grid\n";
  if (f.log_x) o << "set logscale x\n";
  if (f.log_y) o << "set logscale y\n";
  Span x, y;
  x.log = f.log_x;
  y.log = f.log_y;
  for (const auto& s : f.series) add_series(s, &x, &y);
  if (!x.empty()) o << "set xrange " << x.range() << "\n";
  if (f.x_tic_step > 0) o << "set xtics " << f.x_tic_step << "\n";
  else if (!x.empty()) o << x.tics("x", panel ? kPanelTicks : kTicks);
  if (!y.empty() && f.functions.empty()) o << "set yrange " << y.range() << "\n" << y.tics("y", kTicks);
  else o << "set ytics autofreq\n";
  o << "plot ";
  bool first = true;
  std::vector<std::string> shown;
  for (const auto& s : f.series) {
    const std::size_t id = (*next)++;
    const bool repeat = std::find(shown.begin(), shown.end(), s.title) != shown.end();
    if (!s.title.empty() && !repeat) shown.push_back(s.title);
    const std::string legend = s.title.empty() || repeat
                                   ? " notitle"
                                   : " title " + quoted(s.title) + (s.enhanced_title ? " enhanced" : " noenhanced");
    o << (first ? "" : ", \\\n     ");
    if (s.key_only) o << "keyentry " << style_clause(s) << legend;
    else o << "$data" << id << " " << using_clause(s) << " " << style_clause(s) << legend;
    first = false;
  }
  for (const auto& [expr, t] : f.functions) {
    o << (first ? "" : ", \\\n     ") << expr << " with lines dt 2 lw 3 title " << quoted(t) << " noenhanced";
    first = false;
  }
  if (first) o << "NaN notitle";
  o << "\n";
}

}  // namespace

std::string gnuplot_script(const Figure& f) {
  std::ostringstream o;
  o.precision(10);
  o << "# rodflow figure '" << f.name << "': data inline; render with gnuplot 5\n";
  o << "set encoding utf8\nset minussign\n";
  std::size_t next = 0;
  write_data(f, o, &next);
  next = 0;
  if (f.panels.empty()) {
    write_plot(f, o, &next, true, PanelBox{});
    return o.str();
  }
  next = f.series.size();  // the figure's own series come first in the data numbering
  o << "set multiplot title " << quoted(f.title) << (f.enhanced ? " enhanced" : " noenhanced") << "\n";
  std::size_t longest = 0;  // characters of the longest entry of a key beside the panels
  bool key_beside = false;
  for (const Figure& p : f.panels) {
    if (p.key != KeyPlace::kOutsideRight) continue;
    key_beside = true;
    for (const Series& s : p.series) longest = std::max(longest, code_points(s.title));
  }
  const double key_width =
      std::clamp(kKeySampleWidth + kKeyCharWidth * static_cast<double>(longest), kKeyMinWidth, kKeyMaxWidth);
  const double right = key_beside ? 1.0 - key_width - kPanelKeyGap : kPanelRight;
  const double n = static_cast<double>(f.panels.size());
  const double width = (right - kPanelLeft - kPanelGap * (n - 1)) / n;
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    PanelBox box;
    box.placed = true;
    box.left = kPanelLeft + static_cast<double>(i) * (width + kPanelGap);
    box.right = box.left + width;
    box.key_x = right + kPanelKeyGap;
    write_plot(f.panels[i], o, &next, !f.panels[i].title.empty(), box);
  }
  o << "unset multiplot\n";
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
  const std::string size = std::to_string(kWidth) + "," + std::to_string(kHeight);
  const std::string font = "font 'Sans," + std::to_string(kFontPoints) + "'";
  char pdf[128];
  std::snprintf(pdf, sizeof pdf, "pdfcairo size %.3fin,%.3fin %s", kWidth / kPngDotsPerInch, kHeight / kPngDotsPerInch,
                font.c_str());
  for (const auto& [ext, terminal] : {std::pair<std::string, std::string>{"png", "pngcairo size " + size + " " + font},
                                      {"svg", "svg size " + size + " dynamic " + font},
                                      {"pdf", std::string(pdf)}}) {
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
