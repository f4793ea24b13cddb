#include "rodflow/analysis/block_average.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rodflow::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> finite_only(std::span<const double> x) {
  std::vector<double> y;
  y.reserve(x.size());
  for (double v : x)
    if (std::isfinite(v)) y.push_back(v);
  return y;
}

double mean_and_sd_error(const std::vector<double>& b, double* mean) {
  const std::size_t n = b.size();
  double m = 0.0;
  for (double v : b) m += v;
  m = n ? m / static_cast<double>(n) : kNaN;
  if (mean) *mean = m;
  if (n < 2) return kNaN;
  double ss = 0.0;
  for (double v : b) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(n - 1) / static_cast<double>(n));
}
}  // namespace

double integrated_autocorrelation_time(std::span<const double> xs, double c) {
  const std::vector<double> x = finite_only(xs);
  const std::size_t n = x.size();
  if (n < 4) return 0.5;
  double m = 0.0;
  for (double v : x) m += v;
  m /= static_cast<double>(n);
  double c0 = 0.0;
  for (double v : x) c0 += (v - m) * (v - m);
  c0 /= static_cast<double>(n);
  if (!(c0 > 0.0)) return 0.5;
  double tau = 0.5;
  for (std::size_t t = 1; t < n / 2; ++t) {
    double ct = 0.0;
    for (std::size_t i = 0; i + t < n; ++i) ct += (x[i] - m) * (x[i + t] - m);
    ct /= static_cast<double>(n);
    tau += ct / c0;
    if (static_cast<double>(t) >= c * tau) break;
  }
  return std::max(tau, 0.5);
}

std::size_t block_length(double tau_int, std::size_t samples, std::size_t min_blocks, bool* capped) {
  std::size_t l = static_cast<std::size_t>(std::ceil(6.0 * std::max(tau_int, 0.0)));
  l = std::max<std::size_t>(l, 1);
  const std::size_t cap = std::max<std::size_t>(1, samples / std::max<std::size_t>(min_blocks, 1));
  const bool c = l > cap;
  if (capped) *capped = c;
  return c ? cap : l;
}

BlockResult block_average(std::span<const double> xs, std::size_t min_blocks) {
  BlockResult r;
  const std::vector<double> x = finite_only(xs);
  double m = 0.0;
  for (double v : x) m += v;
  r.value = x.empty() ? kNaN : m / static_cast<double>(x.size());
  r.tau_int = integrated_autocorrelation_time(x);
  r.block_length = block_length(r.tau_int, x.size(), min_blocks, &r.capped);
  std::vector<double> means;
  for (std::size_t i = 0; i + r.block_length <= x.size(); i += r.block_length) {
    double s = 0.0;
    for (std::size_t j = 0; j < r.block_length; ++j) s += x[i + j];
    means.push_back(s / static_cast<double>(r.block_length));
  }
  r.blocks = means.size();
  r.error = mean_and_sd_error(means, nullptr);
  return r;
}

BlockSeries::BlockSeries(std::size_t width, std::size_t max_blocks)
    : width_(width), max_blocks_(std::max<std::size_t>(max_blocks, 2) & ~std::size_t{1}) {
  // Address space only (pages are touched as blocks are added): no copy as the series grows, up
  // to 64 MB of it (a tall cell's wide records grow by doubling instead).
  if (max_blocks_ * width_ <= (std::size_t{8} << 20)) data_.reserve(max_blocks_ * width_);
  frames_.reserve(max_blocks_);
}

void BlockSeries::reset() {
  frames_per_block_ = 1;
  data_.clear();
  frames_.clear();
}

std::size_t BlockSeries::frames(std::size_t first, std::size_t count) const {
  first = std::min(first, frames_.size());
  const std::size_t end = first + std::min(count, frames_.size() - first);
  std::size_t n = 0;
  for (std::size_t b = first; b < end; ++b) n += frames_[b];
  return n;
}

std::span<double> BlockSeries::begin_frame() {
  if (frames_.empty() || frames_.back() >= frames_per_block_) {
    if (frames_.size() == max_blocks_) {  // merge pairs: base blocks twice as long
      const std::size_t half = max_blocks_ / 2;
      for (std::size_t b = 0; b < half; ++b) {
        for (std::size_t k = 0; k < width_; ++k)
          data_[b * width_ + k] = data_[(2 * b) * width_ + k] + data_[(2 * b + 1) * width_ + k];
        frames_[b] = frames_[2 * b] + frames_[2 * b + 1];
      }
      frames_.resize(half);
      data_.resize(half * width_);
      frames_per_block_ *= 2;
    }
    frames_.push_back(0);
    data_.resize(data_.size() + width_, 0.0);
  }
  frames_.back() += 1;
  return {data_.data() + (frames_.size() - 1) * width_, width_};
}

std::vector<double> BlockSeries::total(std::size_t first, std::size_t count) const {
  first = std::min(first, frames_.size());
  const std::size_t end = first + std::min(count, frames_.size() - first);
  std::vector<double> t(width_, 0.0);
  for (std::size_t b = first; b < end; ++b)
    for (std::size_t k = 0; k < width_; ++k) t[k] += data_[b * width_ + k];
  return t;
}

std::vector<BlockResult> block_estimate(const BlockSeries& series, const Estimator& f, std::size_t min_blocks,
                                        BlockRange range) {
  const std::size_t first = std::min(range.first, series.blocks());
  const std::size_t nb = std::min(range.count, series.blocks() - first);
  const std::vector<double> total = series.total(first, nb);
  const std::vector<double> value = f(total);
  const std::size_t m = value.size();
  // Component series over base blocks (a complete last block only: a partial one would weigh
  // differently).
  std::size_t usable = nb;
  if (nb > 1 && series.frames(first, nb) % series.frames_per_block() != 0) usable = nb - 1;
  std::vector<std::vector<double>> base(m, std::vector<double>(usable, kNaN));
  for (std::size_t b = 0; b < usable; ++b) {
    const std::vector<double> v = f(series.block(first + b));
    if (v.size() != m) throw std::logic_error("block_estimate: estimator changed its size");
    for (std::size_t i = 0; i < m; ++i) base[i][b] = v[i];
  }
  std::vector<BlockResult> out(m);
  for (std::size_t i = 0; i < m; ++i) {
    BlockResult& r = out[i];
    r.value = value[i];
    r.tau_int = integrated_autocorrelation_time(base[i]);
    r.block_length = block_length(r.tau_int, usable, min_blocks, &r.capped);
  }
  // f on the blocks of each distinct length once, shared by the components that use it.
  std::vector<std::size_t> lengths;
  for (const auto& r : out) lengths.push_back(r.block_length);
  std::sort(lengths.begin(), lengths.end());
  lengths.erase(std::unique(lengths.begin(), lengths.end()), lengths.end());
  std::vector<double> sums(series.width());
  for (std::size_t len : lengths) {
    std::vector<std::vector<double>> est(m);
    for (std::size_t b0 = 0; b0 + len <= usable; b0 += len) {
      std::fill(sums.begin(), sums.end(), 0.0);
      for (std::size_t b = b0; b < b0 + len; ++b) {
        const auto rec = series.block(first + b);
        for (std::size_t k = 0; k < sums.size(); ++k) sums[k] += rec[k];
      }
      const std::vector<double> v = len == 1 ? std::vector<double>() : f(sums);
      for (std::size_t i = 0; i < m; ++i) {
        if (out[i].block_length != len) continue;
        const double x = len == 1 ? base[i][b0] : v[i];
        if (std::isfinite(x)) est[i].push_back(x);
      }
    }
    for (std::size_t i = 0; i < m; ++i) {
      if (out[i].block_length != len) continue;
      out[i].blocks = est[i].size();
      out[i].error = mean_and_sd_error(est[i], nullptr);
    }
  }
  return out;
}

}  // namespace rodflow::analysis
