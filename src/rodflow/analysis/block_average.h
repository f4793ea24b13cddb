// Standard errors of time averages by block (batch) averaging, with the block length chosen from
// the integrated autocorrelation time.
//
// Method (Flyvbjerg & Petersen, J. Chem. Phys. 91 (1989) 461, doi:10.1063/1.457480; Sokal,
// "Monte Carlo methods in statistical mechanics", Cargese lectures 1996, Sec. 3):
//   1. every per-frame quantity the analysis needs is an additive sum (counts, sums of v, z v,
//      orientation moments, ...). BlockSeries keeps these sums per base block of consecutive
//      frames (one frame per base block until max_blocks is reached, then pairs of base blocks
//      are merged and the base length doubles: memory stays bounded for any run length);
//   2. an estimator f maps a record of sums to values (a slice mean, an LS slope, S, ...). The
//      series f(base block b) gives the normalised autocorrelation rho(t) and the integrated
//      autocorrelation time tau_int = 1/2 + sum_{t=1}^{M} rho(t), with Sokal's automatic window:
//      the smallest M with M >= c tau_int(M), c = 5;
//   3. the block length is L = ceil(6 tau_int) base blocks (so blocks are several correlation
//      times long: the batch-mean variance is then within ~1/6 of its large-L limit for an
//      exponential correlation), capped so that at least min_blocks (8) blocks remain; when the
//      cap binds the error may be underestimated and `capped` says so;
//   4. f is evaluated on the sums of each block of L base blocks (ratio estimators are formed
//      per block, not averaged per frame); the standard error is sd(block values)/sqrt(blocks).
//      The reported value itself is f of the sums over the whole window.
#pragma once
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace rodflow::analysis {

// tau_int of a series (in samples) with Sokal's window constant c; 0.5 for white noise.
// Non-finite samples are skipped. Returns 0.5 for fewer than 4 samples or zero variance.
double integrated_autocorrelation_time(std::span<const double> x, double c = 5.0);

// L = ceil(6 tau_int), at least 1, at most samples / min_blocks (and at least 1).
std::size_t block_length(double tau_int, std::size_t samples, std::size_t min_blocks, bool* capped = nullptr);

// Mean and standard error of a plain series by block averaging (step 3-4 with f = identity).
struct BlockResult {
  double value = 0.0;   // f of the whole window
  double error = 0.0;   // standard error (NaN when fewer than 2 finite blocks)
  double tau_int = 0.5; // in base blocks
  std::size_t block_length = 1;  // in base blocks
  std::size_t blocks = 0;        // finite blocks used
  bool capped = false;
};
BlockResult block_average(std::span<const double> x, std::size_t min_blocks = 8);

// Per-frame records of additive sums, kept per base block (see above).
class BlockSeries {
 public:
  BlockSeries() = default;
  BlockSeries(std::size_t width, std::size_t max_blocks = 1024);

  // Starts a new frame and returns its record to add into (the current base block's sums).
  std::span<double> begin_frame();
  void reset();

  std::size_t width() const { return width_; }
  std::size_t blocks() const { return frames_.size(); }
  std::size_t frames() const { return frames(0, blocks()); }
  std::size_t frames_per_block() const { return frames_per_block_; }
  std::span<const double> block(std::size_t b) const { return {data_.data() + b * width_, width_}; }
  // Sums over every frame, and over the base blocks [first, first + count) (clamped to the
  // blocks there are); likewise the frame count.
  std::vector<double> total() const { return total(0, blocks()); }
  std::vector<double> total(std::size_t first, std::size_t count) const;
  std::size_t frames(std::size_t first, std::size_t count) const;

 private:
  std::size_t width_ = 0;
  std::size_t max_blocks_ = 1024;
  std::size_t frames_per_block_ = 1;
  std::vector<double> data_;
  std::vector<std::size_t> frames_;
};

// Vector-valued estimator over records of sums.
using Estimator = std::function<std::vector<double>(std::span<const double> sums)>;

// The base blocks [first, first + count) of a series (clamped to the blocks there are): the
// halves of the drift test (drift_test.h), read in place.
struct BlockRange {
  std::size_t first = 0;
  std::size_t count = static_cast<std::size_t>(-1);
};

// Applies steps 2-4 to every component of f over the blocks of range: value from the total
// sums, error from blocks.
std::vector<BlockResult> block_estimate(const BlockSeries& series, const Estimator& f, std::size_t min_blocks = 8,
                                        BlockRange range = {});

}  // namespace rodflow::analysis
