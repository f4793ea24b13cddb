// Global orientation and the theta histogram over the shared block series (global_orientation.h).
#include "rodflow/analysis/global_orientation.h"

#include <limits>

#include "rodflow/analysis/mirror.h"
#include "rodflow/analysis/theory.h"

namespace rodflow::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

void GlobalOrientation::reduce(const SliceSeries& ss, const Profiles& P, OrderParameter order, double aspect_ratio,
                               GlobalResult* global) {
  const std::size_t n = ss.layout.slices();
  auto pooled_moments = [&](std::span<const double> sums) {
    OrientationMoments m;
    for (std::size_t k = 0; k < n; ++k) {
      if (!P.orientation_ok[k]) continue;
      const OrientationMoments mk = slice_moments(ss.layout.slice(sums, k));
      m.merge(mirrors_theta(P.dvdz[k]) ? mk.mirrored() : mk);
    }
    return m;
  };
  const double tb_global = pooled_moments(ss.series.total()).theta_bar_deg();
  const Estimator glob = [&](std::span<const double> sums) {
    const OrientationMoments m = pooled_moments(sums);
    return std::vector<double>{m.S_planar(), m.S_director3d(), m.S_qtensor(),
                               tb_global + fold_axial_deg(m.theta_bar_deg() - tb_global), m.s2d()};
  };
  const auto Gb = block_estimate(ss.series, glob, ss.min_blocks);
  GlobalResult& G = *global;
  G.S_planar = Gb[0].value;
  G.S_planar_err = Gb[0].error;
  G.S_director3d = Gb[1].value;
  G.S_director3d_err = Gb[1].error;
  G.S_qtensor = Gb[2].value;
  G.S_qtensor_err = Gb[2].error;
  G.theta_bar = Gb[3].value;
  G.theta_bar_err = Gb[3].error;
  G.s2d = Gb[4].value;
  const BlockResult& chosen = select_order(order, Gb[0], Gb[1], Gb[2]);
  G.S = chosen.value;
  G.S_err = chosen.error;
  G.aspect_ratio = aspect_ratio;
  G.jeffery_orbit_average = jeffery_orbit_average(aspect_ratio);
  G.talbot_rate = talbot_mean_rate(aspect_ratio, G.s2d, G.theta_bar);
}

void OrientationHistogram::accumulate(std::span<double> s, double theta, double wy, const UniformAxis& theta_axis) {
  const long tb = theta >= theta_axis.hi() ? static_cast<long>(theta_axis.bins()) - 1 : theta_axis.bin(theta);
  if (tb < 0) return;
  s[SliceRecordLayout::theta_count(static_cast<std::size_t>(tb))] += 1.0;
  s[SliceRecordLayout::theta_omega(static_cast<std::size_t>(tb))] += wy;
}

void OrientationHistogram::reduce(const SliceSeries& ss, const Profiles& P, const UniformAxis& theta_axis,
                                  double aspect_ratio, OrientationResult* orientation) {
  const std::size_t n = ss.layout.slices(), nb = ss.layout.theta_bins();
  OrientationResult& O = *orientation;
  O.theta_edges = theta_axis.edges();
  O.theta_centres = theta_axis.centres();
  const double bin_w = theta_axis.width();
  auto used = [&](std::size_t k) { return P.orientation_ok[k] && P.gdot[k] > 0.0; };
  const Estimator hist = [&](std::span<const double> sums) {
    std::vector<double> cnt(nb, 0.0), wsum(nb, 0.0), out(2 * nb, kNaN);
    double tot = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!used(k)) continue;
      const auto s = ss.layout.slice(sums, k);
      for (std::size_t b = 0; b < nb; ++b) {
        const std::size_t mb = mirrored_theta_bin(b, nb, mirrors_theta(P.dvdz[k]));
        const double c = s[SliceRecordLayout::theta_count(b)];
        cnt[mb] += c;
        // omega_paper / gdot = -omega_y sign(G) / |G| = -omega_y / G
        wsum[mb] += -s[SliceRecordLayout::theta_omega(b)] / P.dvdz[k];
        tot += c;
      }
    }
    for (std::size_t b = 0; b < nb; ++b) {
      out[b] = tot > 0 ? cnt[b] / (tot * bin_w) : kNaN;
      out[nb + b] = cnt[b] > 0 ? wsum[b] / cnt[b] : kNaN;
    }
    return out;
  };
  const auto H = block_estimate(ss.series, hist, ss.min_blocks);
  const std::vector<double> total = ss.series.total();
  for (std::size_t b = 0; b < nb; ++b) {
    O.pdf.push_back(H[b].value);
    O.pdf_err.push_back(H[b].error);
    O.omega_theta.push_back(H[nb + b].value);
    O.omega_theta_err.push_back(H[nb + b].error);
    O.jeffery.push_back(jeffery_rate(aspect_ratio, O.theta_centres[b]));
    double c = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (used(k)) c += ss.layout.slice(total, k)[SliceRecordLayout::theta_count(mirrored_theta_bin(b, nb, mirrors_theta(P.dvdz[k])))];
    O.counts.push_back(c);
  }
}

}  // namespace rodflow::analysis
