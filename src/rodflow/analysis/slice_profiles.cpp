// Per-slice profiles over the shared block series (slice_profiles.h).
#include "rodflow/analysis/slice_profiles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rodflow/analysis/derivatives.h"
#include "rodflow/analysis/solid_fraction.h"

namespace rodflow::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The quantities of the basic per-slice estimator, in its output order.
enum BasicQuantity : std::size_t { kQv = 0, kQSlope, kQOmega, kQPhi, kQSPlanar, kQSDirector3d, kQSQtensor, kQThetaBar, kQZMean, kQCount };
}  // namespace

std::vector<int> usable_slices(std::span<const double> total, const SliceRecordLayout& layout, double min_bodies,
                               std::vector<double>* bodies_per_frame) {
  const std::size_t n = layout.slices();
  const double frames = total[SliceRecordLayout::kFramesField];
  std::vector<int> usable(n, 0);
  bodies_per_frame->resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double count = layout.slice(total, k)[kN];
    (*bodies_per_frame)[k] = count / frames;
    usable[k] = (*bodies_per_frame)[k] >= std::max(min_bodies, 1e-300) && count >= 2.0;
  }
  return usable;
}

void SliceProfiles::accumulate(std::span<double> s, const BodySample& b) {
  s[kN] += 1.0;
  s[kZ] += b.z;
  s[kZZ] += b.z * b.z;
  s[kV] += b.vx;
  s[kVV] += b.vx * b.vx;
  s[kZV] += b.z * b.vx;
  s[kW] += b.wy;
  s[kWW] += b.wy * b.wy;
  OrientationMoments m;
  m.add(b.u);
  s[kC2] += m.c2;
  s[kS2] += m.s2;
  for (std::size_t j = 0; j < 6; ++j) s[kUU + j] += m.uu[j];
}

void SliceProfiles::accumulate_volume(std::span<double> record, const SliceRecordLayout& layout,
                                      const UniformAxis& slices, const geometry::ClumpTemplate& t, double z, double uz,
                                      double phi_scale) {
  const auto [zlo, zhi] = clump_z_extent(t, z, uz);
  const long k0 = std::max(0L, slices.bin(std::max(zlo, 0.0)));
  const long klast = static_cast<long>(slices.bins()) - 1;
  long k1 = slices.bin(zhi);
  if (k1 < 0) k1 = zhi >= slices.hi() ? klast : -1;
  if (!(k1 >= 0 && zhi > 0.0 && zlo < slices.hi())) return;
  const std::size_t first = static_cast<std::size_t>(k0);
  if (k0 == k1 && zlo >= slices.edge(first) && zhi < slices.edge(first + 1)) {
    layout.slice(record, first)[kPhi] += t.volume * phi_scale;
    return;
  }
  double below = clump_volume_below(t, z, uz, slices.edge(first));
  for (long kk = k0; kk <= k1; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    const double next = clump_volume_below(t, z, uz, slices.edge(k + 1));
    layout.slice(record, k)[kPhi] += (next - below) * phi_scale;
    below = next;
  }
}

void SliceProfiles::reduce(const SliceSeries& ss, Profiles* profiles, CaseSetup* setup) {
  const SliceRecordLayout& layout = ss.layout;
  const std::size_t n = layout.slices();
  const std::vector<double> total = ss.series.total();
  // Pooled theta_bar per slice (unmirrored), the reference of the block estimates' unwrapping.
  std::vector<double> tb_pooled(n);
  for (std::size_t k = 0; k < n; ++k) tb_pooled[k] = slice_moments(layout.slice(total, k)).theta_bar_deg();
  const Estimator basic = [&](std::span<const double> sums) {
    std::vector<double> out(n * kQCount, kNaN);
    const double fr = sums[SliceRecordLayout::kFramesField];
    for (std::size_t k = 0; k < n; ++k) {
      const auto s = layout.slice(sums, k);
      double* o = &out[k * kQCount];
      o[kQPhi] = fr > 0 ? s[kPhi] / fr : kNaN;
      if (!ss.usable[k] || s[kN] <= 0) continue;
      o[kQv] = s[kV] / s[kN];
      o[kQSlope] = least_squares_slope(s[kN], s[kZ], s[kV], s[kZZ], s[kZV]);
      o[kQOmega] = s[kW] / s[kN];
      const OrientationMoments m = slice_moments(s);
      o[kQSPlanar] = m.S_planar();
      o[kQSDirector3d] = m.S_director3d();
      o[kQSQtensor] = m.S_qtensor();
      o[kQThetaBar] = tb_pooled[k] + fold_axial_deg(m.theta_bar_deg() - tb_pooled[k]);
      o[kQZMean] = s[kZ] / s[kN];
    }
    return out;
  };
  const auto B = block_estimate(ss.series, basic, ss.min_blocks);
  std::size_t capped = 0, finite = 0;
  for (const auto& b : B) {
    if (!std::isfinite(b.value)) continue;
    ++finite;
    capped += b.capped ? 1 : 0;
  }
  setup->blocks_capped = capped;
  if (capped > 0)
    setup->notices.push_back(std::to_string(capped) + " of " + std::to_string(finite) +
                             " profile values have a correlation time longer than the window allows (" +
                             std::to_string(ss.series.frames()) + " frames, at least " + std::to_string(ss.min_blocks) +
                             " blocks): their blocks are shorter than 6 tau_int and the errors may be underestimated");
  Profiles& P = *profiles;
  auto put = [&](std::size_t k, std::size_t q, std::vector<double>* value, std::vector<double>* error) {
    value->push_back(B[k * kQCount + q].value);
    if (error) error->push_back(B[k * kQCount + q].error);
  };
  for (std::size_t k = 0; k < n; ++k) {
    put(k, kQZMean, &P.z_mean, nullptr);
    put(k, kQv, &P.v, &P.v_err);
    put(k, kQSlope, &P.dvdz_inslice, &P.dvdz_inslice_err);
    put(k, kQOmega, &P.omega_y, &P.omega_err);
    put(k, kQPhi, &P.phi, &P.phi_err);
    put(k, kQSPlanar, &P.S_planar, &P.S_planar_err);
    put(k, kQSDirector3d, &P.S_director3d, &P.S_director3d_err);
    put(k, kQSQtensor, &P.S_qtensor, &P.S_qtensor_err);
    put(k, kQThetaBar, &P.theta_bar, &P.theta_bar_err);
  }
}

}  // namespace rodflow::analysis
