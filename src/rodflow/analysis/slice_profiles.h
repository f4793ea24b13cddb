// Per-slice profiles over the shared block series (slice_record.h; paper Sec. II, App. A):
// accumulate adds one body to its slice's sums (count, z, v_x, omega_y, orientation moments) and
// its exact volume to every slab it crosses (solid_fraction.h); reduce forms, per slice and with
// block-averaged errors (block_average.h): z_mean, v = <v_x>, the in-slice least-squares slope
// dv_x/dz, omega_y, the solid fraction phi, S by the three definitions (paper Eq. 1,
// orientation.h) and theta_bar (not yet mirrored: mirror.h).
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "rodflow/analysis/block_average.h"
#include "rodflow/analysis/case_result.h"
#include "rodflow/analysis/slice_record.h"
#include "rodflow/analysis/uniform_axis.h"
#include "rodflow/geometry/clump_template.h"

namespace rodflow::analysis {

// One body of a window frame, as the slice accumulators see it (z from the bottom reference).
struct BodySample {
  double z = 0, vx = 0, wy = 0;
  std::array<double, 3> u{};
};

// What every reduction over the shared series needs.
struct SliceSeries {
  const BlockSeries& series;
  SliceRecordLayout layout;
  std::vector<int> usable;  // slices with enough bodies (usable_slices)
  std::size_t min_blocks = 8;
};

// n per window frame, and the slices with at least min_bodies bodies per frame and 2 in all.
std::vector<int> usable_slices(std::span<const double> total, const SliceRecordLayout& layout, double min_bodies,
                               std::vector<double>* bodies_per_frame);

class SliceProfiles {
 public:
  // The body's kinematic and orientation sums, into its slice's sums.
  static void accumulate(std::span<double> slice_sums, const BodySample& body);
  // The body's volume into the phi sum of every slice it crosses (slices: the z axis), scaled by
  // phi_scale = 1 / slice volume.
  static void accumulate_volume(std::span<double> record, const SliceRecordLayout& layout, const UniformAxis& slices,
                                const geometry::ClumpTemplate& t, double z, double uz, double phi_scale);
  // Fills z_mean, v, dvdz_inslice, omega_y, phi, S_planar/director3d/qtensor and theta_bar (with
  // errors) and the count of values whose block length was capped (setup->blocks_capped, with a
  // notice).
  static void reduce(const SliceSeries& s, Profiles* profiles, CaseSetup* setup);
};

}  // namespace rodflow::analysis
