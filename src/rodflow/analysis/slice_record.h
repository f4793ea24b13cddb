// The shared block series of the per-case analysis: the layout of one frame's record of additive
// sums (block_average.h keeps one such record per base block of frames). Every accumulator over
// the slices (slice_profiles.h, velocity_gradient.h, global_orientation.h,
// orientation_histogram.h) adds into, or reads from, this one record:
//
//   [frames, sum of the driving wall's v_x, slice 0, slice 1, ...]
//   slice k: n, sum z, sum z^2, sum v_x, sum v_x^2, sum z v_x, sum omega_y, sum omega_y^2,
//            solid volume fraction sum, sum cos 2theta, sum sin 2theta, six sums u_i u_j
//            (orientation.h), then per theta bin: count and sum omega_y.
// z is measured from the bottom reference (case_analysis.h); slices are the paper's (Sec. II).
#pragma once
#include <cstddef>
#include <span>

#include "rodflow/analysis/orientation.h"

namespace rodflow::analysis {

enum SliceField : std::size_t {
  kN = 0, kZ, kZZ, kV, kVV, kZV, kW, kWW, kPhi, kC2, kS2, kUU, kSliceFields = kUU + 6
};

class SliceRecordLayout {
 public:
  static constexpr std::size_t kFramesField = 0;      // frames in the record
  static constexpr std::size_t kDriveVxField = 1;     // sum of the driving wall's v_x
  static constexpr std::size_t kHead = 2;

  SliceRecordLayout() = default;
  SliceRecordLayout(std::size_t slices, std::size_t theta_bins) : slices_(slices), theta_bins_(theta_bins) {}

  std::size_t slices() const { return slices_; }
  std::size_t theta_bins() const { return theta_bins_; }
  std::size_t slice_width() const { return kSliceFields + 2 * theta_bins_; }
  std::size_t record_width() const { return kHead + slices_ * slice_width(); }

  std::span<const double> slice(std::span<const double> record, std::size_t k) const {
    return record.subspan(kHead + k * slice_width(), slice_width());
  }
  std::span<double> slice(std::span<double> record, std::size_t k) const {
    return record.subspan(kHead + k * slice_width(), slice_width());
  }
  // The count and sum omega_y of theta bin b inside a slice's sums.
  static std::size_t theta_count(std::size_t b) { return kSliceFields + 2 * b; }
  static std::size_t theta_omega(std::size_t b) { return kSliceFields + 2 * b + 1; }

 private:
  std::size_t slices_ = 0;
  std::size_t theta_bins_ = 0;
};

// The orientation moments stored in a slice's sums.
inline OrientationMoments slice_moments(std::span<const double> s) {
  OrientationMoments m;
  m.n = s[kN];
  m.c2 = s[kC2];
  m.s2 = s[kS2];
  for (int i = 0; i < 6; ++i) m.uu[static_cast<std::size_t>(i)] = s[kUU + static_cast<std::size_t>(i)];
  return m;
}

}  // namespace rodflow::analysis
