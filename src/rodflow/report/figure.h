// Figures rendered with gnuplot: a Figure (axes, labels, series with optional error bars and
// model curves, or panels side by side) becomes a self-contained gnuplot script (data inline as
// datablocks, kept beside the images so a user can restyle it) and is rendered to PNG (pngcairo),
// SVG and PDF (pdfcairo), sized for a projected talk: kWidth x kHeight pixels with kFontPoints
// type (docs/report.md "Figures"). The axis ranges are set from the data, error bars and sampled
// curves included, with a margin, so that no point or curve touches or leaves the frame. When
// gnuplot is not installed, render() writes the script only and says so: reports still build.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace rodflow::report {

inline constexpr int kWidth = 1600, kHeight = 1000;  // pixels of the PNG and SVG
inline constexpr int kFontPoints = 20;                // type size of every text (>= 16 pt when projected)
inline constexpr double kRangeMargin = 0.05;          // of the data span on each side (log axes: of the decades)

// kErrorLines: points with error bars joined by a line (profiles).
enum class SeriesStyle { kPoints, kLines, kErrorBars, kLinesPoints, kErrorLines };

struct Series {
  std::string title;  // legend entry; "" : none. A plot shows each title once (realisations of a case)
  std::vector<double> x, y;
  std::vector<double> y_err;  // kErrorBars, kErrorLines: vertical bars
  SeriesStyle style = SeriesStyle::kPoints;
  std::vector<double> x_err;  // kErrorBars, kErrorLines: horizontal bars too (empty: none)
  std::string colour;       // "#rrggbb"; "" : gnuplot's sequence
  int point_type = 7;       // gnuplot pt: 7 filled circle, 5 filled square, 9/11 triangles, 13 diamond
  int dash_type = 1;        // gnuplot dt: 1 solid, 2 dashed, 4 dash-dot
  bool key_only = false;    // only a legend entry (e.g. "dashed: −γ̇/2"); x, y unused
  bool enhanced_title = false;  // the title in enhanced text (a model's formula, "1 − S^{2.6}")
};

// A series with a title and a style and no data yet.
inline Series titled_series(std::string title, SeriesStyle style) {
  Series s;
  s.title = std::move(title);
  s.style = style;
  return s;
}

enum class KeyPlace { kOutsideRight, kTopRight, kTopLeft, kBottomLeft, kBottomRight, kNone };

struct Figure {
  std::string name;  // file stem: figures/<name>.png|svg|pdf|gp
  std::string title, x_label, y_label;
  // Title and labels in gnuplot's enhanced text (ω_θ subscript, S^b superscript, UTF-8 Greek);
  // series titles are always plain text (case names hold underscores).
  bool enhanced = false;
  bool log_x = false, log_y = false;
  double x_tic_step = 0;  // 0: chosen from the range (e.g. 30 for angles in degrees)
  KeyPlace key = KeyPlace::kOutsideRight;
  std::vector<Series> series;
  // Optional closed-form curve(s) in gnuplot syntax of x, e.g. "-0.5*x", with titles. The y range
  // is then left to gnuplot (it scales over the curves too); figures that must not clip a curve
  // give it as a sampled kLines series instead.
  std::vector<std::pair<std::string, std::string>> functions;
  // Panels side by side in one image: each its own axes, labels, key and series; the figure's
  // title heads them all (its own series and labels are then unused).
  std::vector<Figure> panels;
};

// Gnuplot script text for the figure (terminal and output are set by render()).
std::string gnuplot_script(const Figure& figure);

bool gnuplot_available();

struct RenderResult {
  bool rendered = false;  // PNG, SVG and PDF produced
  std::string message;    // why not, when not
  std::vector<std::filesystem::path> files;
};

// Writes dir/<name>.gp and, with gnuplot, dir/<name>.png, .svg and .pdf (each atomically).
RenderResult render(const Figure& figure, const std::filesystem::path& dir);

}  // namespace rodflow::report
