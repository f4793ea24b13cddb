// Automatic strain thresholds and the notice for the slices they leave out (strain_criterion.h).
#include "rodflow/analysis/strain_criterion.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rodflow::analysis {
namespace {

std::string number(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// v to 3 significant digits, rounded down: a threshold that, as printed, admits a slice of strain v.
std::string admitting(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return "0";
  const double unit = std::pow(10.0, std::floor(std::log10(v)) - 2);
  for (double k = std::floor(v / unit + 1e-6); k > 0; --k) {
    const std::string text = number(k * unit);
    if (std::strtod(text.c_str(), nullptr) <= v) return text;
  }
  return "0";
}

}  // namespace

StrainThreshold resolve_strain_threshold(std::optional<double> given, double paper, double max_strain) {
  if (given) return {*given, StrainThresholdSource::kOption};
  if (std::isfinite(max_strain) && max_strain >= paper) return {paper, StrainThresholdSource::kPaper};
  return {std::isfinite(max_strain) ? kAutoStrainFraction * max_strain : 0.0, StrainThresholdSource::kRunLength};
}

std::string excluded_slices_notice(const std::string& which, const std::string& option, const StrainThreshold& t,
                                   double paper, double max_strain, std::span<const double> z,
                                   std::span<const double> strain, std::span<const int> has_data) {
  std::size_t with_data = 0, admitted = 0;
  std::string below;
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (!has_data[k]) continue;
    ++with_data;
    if (strain_reached(true, strain[k], t.value)) {
      ++admitted;
      continue;
    }
    below += (below.empty() ? "z = " : ", z = ") + number(z[k]) + " d at " + (below.empty() ? "strain " : "") +
             number(strain[k]) + " (" + option + " " + admitting(strain[k]) + (below.empty() ? " admits it)" : ")");
  }
  if (below.empty()) return "";
  std::string how;
  switch (t.source) {
    case StrainThresholdSource::kOption: how = option; break;
    case StrainThresholdSource::kPaper: how = "auto: the paper's"; break;
    case StrainThresholdSource::kRunLength:
      how = "auto: no slice reached the paper's " + number(paper) + "; " +
            (kAutoStrainFraction == 0.5 ? std::string("half") : number(kAutoStrainFraction) + " x") +
            " the largest local strain " + number(max_strain) + (t.raised ? ", raised to the kinematic threshold" : "");
      break;
  }
  return which + " strain threshold " + number(t.value) + " (" + how + "): admits " + std::to_string(admitted) + " of " +
         std::to_string(with_data) + " slices with data; below it: " + below;
}

}  // namespace rodflow::analysis
