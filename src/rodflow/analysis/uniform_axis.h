// A histogram axis of equal bins (freud util/Histogram.h style): the slices along z (paper Sec. II:
// slices of thickness 2d, slice k = [lo + k h, lo + (k+1) h)) and the theta bins of pdf(theta).
#pragma once
#include <cmath>
#include <cstddef>
#include <vector>

namespace rodflow::analysis {

class UniformAxis {
 public:
  UniformAxis() = default;
  // Throws UsageError unless bins >= 1 and width > 0.
  UniformAxis(double lo, double width, std::size_t bins);

  double lo() const { return lo_; }
  double hi() const { return lo_ + width_ * static_cast<double>(bins_); }
  double width() const { return width_; }
  std::size_t bins() const { return bins_; }
  double centre(std::size_t k) const { return lo_ + width_ * (static_cast<double>(k) + 0.5); }
  double edge(std::size_t k) const { return lo_ + width_ * static_cast<double>(k); }
  std::vector<double> edges() const;
  std::vector<double> centres() const;
  // Bin of x ([edge k, edge k+1)), or -1 outside [lo, hi).
  long bin(double x) const {
    const double f = (x - lo_) / width_;
    if (!(f >= 0.0) || f >= static_cast<double>(bins_)) return -1;
    return static_cast<long>(f);
  }

 private:
  double lo_ = 0.0;
  double width_ = 1.0;
  std::size_t bins_ = 1;
};

}  // namespace rodflow::analysis
