#include "rodflow/analysis/uniform_axis.h"

#include <string>

#include "rodflow/common/error.h"

namespace rodflow::analysis {

UniformAxis::UniformAxis(double lo, double width, std::size_t bins) : lo_(lo), width_(width), bins_(bins) {
  if (!(width > 0.0) || !std::isfinite(width) || !std::isfinite(lo))
    throw UsageError("histogram axis: the bin width must be positive and finite (got " + std::to_string(width) + ")");
  if (bins < 1) throw UsageError("histogram axis: at least one bin is needed");
}

std::vector<double> UniformAxis::edges() const {
  std::vector<double> e(bins_ + 1);
  for (std::size_t k = 0; k <= bins_; ++k) e[k] = edge(k);
  return e;
}

std::vector<double> UniformAxis::centres() const {
  std::vector<double> c(bins_);
  for (std::size_t k = 0; k < bins_; ++k) c[k] = centre(k);
  return c;
}

}  // namespace rodflow::analysis
