// Figures rendered with gnuplot: a Figure (axes, labels, series with optional error bars and
// model curves) becomes a self-contained gnuplot script (data inline as datablocks, kept beside
// the images so a user can restyle it) and is rendered to PNG (pngcairo) and SVG. When gnuplot is
// not installed, render() writes the script only and says so: reports still build.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace rodflow::report {

enum class SeriesStyle { kPoints, kLines, kErrorBars, kLinesPoints };

struct Series {
  std::string title;
  std::vector<double> x, y;
  std::vector<double> y_err;  // empty unless kErrorBars
  SeriesStyle style = SeriesStyle::kPoints;
};

struct Figure {
  std::string name;  // file stem: figures/<name>.png|svg|gp
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<Series> series;
  // Optional closed-form curve(s) in gnuplot syntax of x, e.g. "-0.5*x", with titles.
  std::vector<std::pair<std::string, std::string>> functions;
};

// Gnuplot script text for the figure (terminal and output are set by render()).
std::string gnuplot_script(const Figure& figure);

bool gnuplot_available();

struct RenderResult {
  bool rendered = false;  // PNG and SVG produced
  std::string message;    // why not, when not
  std::vector<std::filesystem::path> files;
};

// Writes dir/<name>.gp and, with gnuplot, dir/<name>.png and dir/<name>.svg (each atomically).
RenderResult render(const Figure& figure, const std::filesystem::path& dir);

}  // namespace rodflow::report
