#include "rodflow/analysis/solid_fraction.h"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace rodflow::analysis {

namespace {

constexpr std::size_t kNodes = 24;

// Nodes phi_i on [0, pi] kept as cos(phi_i) and w_i sin(phi_i) (the Jacobian of s = m - w cos phi).
struct GaussLegendre {
  std::array<double, kNodes> cos_phi{}, w_sin_phi{};
  GaussLegendre() {
    gsl_integration_glfixed_table* t = gsl_integration_glfixed_table_alloc(kNodes);
    for (std::size_t i = 0; i < kNodes; ++i) {
      double x = 0.0, w = 0.0;
      gsl_integration_glfixed_point(0.0, std::numbers::pi, i, &x, &w, t);
      cos_phi[i] = std::cos(x);
      w_sin_phi[i] = w * std::sin(x);
    }
    gsl_integration_glfixed_table_free(t);
  }
};
const GaussLegendre& rule() {
  static const GaussLegendre g;
  return g;
}

// Area of the disk of squared radius rho2 on the side t < h of a chord at signed distance h.
double segment_area(double rho2, double h) {
  if (!(rho2 > 0.0)) return 0.0;
  const double rho = std::sqrt(rho2);
  if (h >= rho) return std::numbers::pi * rho2;
  if (h <= -rho) return 0.0;
  return rho2 * std::acos(-h / rho) + h * std::sqrt(rho2 - h * h);
}

struct Cell {
  double a, b;  // axial interval
  double s, r;  // sphere centre and radius owning it
};

// Power-diagram cells along the axis (upper envelope of the parabolas r^2 - (s - s_i)^2).
std::vector<Cell> axial_cells(const geometry::ClumpTemplate& t) {
  const std::size_t n = t.offsets.size();
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    lo = std::min(lo, t.offsets[i] - t.radii[i]);
    hi = std::max(hi, t.offsets[i] + t.radii[i]);
  }
  std::vector<double> cuts{lo, hi};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double ds = t.offsets[i] - t.offsets[j];
      if (ds == 0.0) continue;
      const double c = ((t.radii[j] * t.radii[j] - t.offsets[j] * t.offsets[j]) -
                        (t.radii[i] * t.radii[i] - t.offsets[i] * t.offsets[i])) / (2.0 * ds);
      if (c > lo && c < hi) cuts.push_back(c);
    }
  std::sort(cuts.begin(), cuts.end());
  std::vector<Cell> cells;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    if (!(b > a)) continue;
    const double m = 0.5 * (a + b);
    std::size_t best = 0;
    double p = -1e300;
    for (std::size_t i = 0; i < n; ++i) {
      const double q = t.radii[i] * t.radii[i] - (m - t.offsets[i]) * (m - t.offsets[i]);
      if (q > p) {
        p = q;
        best = i;
      }
    }
    if (p <= 0.0) continue;  // a gap between spheres that do not touch
    // Clip to where this sphere's own disk exists.
    const double ca = std::max(a, t.offsets[best] - t.radii[best]);
    const double cb = std::min(b, t.offsets[best] + t.radii[best]);
    if (cb > ca) {
      if (!cells.empty() && cells.back().s == t.offsets[best] && cells.back().r == t.radii[best] && cells.back().b == ca)
        cells.back().b = cb;
      else
        cells.push_back({ca, cb, t.offsets[best], t.radii[best]});
    }
  }
  return cells;
}

// Cached cells per template (templates are few and immutable during an analysis).
const std::vector<Cell>& cells_of(const geometry::ClumpTemplate& t) {
  thread_local const geometry::ClumpTemplate* last = nullptr;
  thread_local std::vector<double> last_offsets, last_radii;
  thread_local std::vector<Cell> cells;
  if (last != &t || last_offsets != t.offsets || last_radii != t.radii) {
    cells = axial_cells(t);
    last = &t;
    last_offsets = t.offsets;
    last_radii = t.radii;
  }
  return cells;
}

// int_a^b pi (r^2 - (s - c)^2) ds
double disk_integral(double a, double b, double c, double r) {
  auto F = [&](double s) { return r * r * s - (s - c) * (s - c) * (s - c) / 3.0; };
  return std::numbers::pi * (F(b) - F(a));
}

}  // namespace

double sphere_volume_below(double r, double zc, double zp) {
  const double h = std::clamp(zp - (zc - r), 0.0, 2.0 * r);  // cap height from the bottom
  return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
}

std::pair<double, double> clump_z_extent(const geometry::ClumpTemplate& t, double zc, double uz) {
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < t.offsets.size(); ++i) {
    const double z = zc + t.offsets[i] * uz;
    lo = std::min(lo, z - t.radii[i]);
    hi = std::max(hi, z + t.radii[i]);
  }
  return {lo, hi};
}

double clump_volume_below(const geometry::ClumpTemplate& t, double zc, double uz, double zp) {
  const auto [zlo, zhi] = clump_z_extent(t, zc, uz);
  if (zp <= zlo) return 0.0;
  if (zp >= zhi) return t.volume;
  uz = std::clamp(uz, -1.0, 1.0);
  const double sigma2 = 1.0 - uz * uz;
  const double D = zp - zc;
  double v = 0.0;
  const auto& cells = cells_of(t);
  if (sigma2 < 1e-24) {  // vertical axis: horizontal disks, below where z(s) < zp
    for (const Cell& c : cells) {
      double a = c.a, b = c.b;
      const double sstar = D / uz;  // z(s) = zp
      if (uz > 0) b = std::min(b, sstar);
      else a = std::max(a, sstar);
      if (b > a) v += disk_integral(a, b, c.s, c.r);
    }
    return v;
  }
  const double sigma = std::sqrt(sigma2);
  const GaussLegendre& gl = rule();
  for (const Cell& c : cells) {
    std::array<double, 4> cut{c.a, c.b, c.a, c.a};
    std::size_t nc = 2;
    const double B = D * uz + sigma2 * c.s;
    const double C = D * D + sigma2 * (c.s * c.s - c.r * c.r);
    const double disc = B * B - C;
    if (disc > 0.0) {
      const double q = std::sqrt(disc);
      for (double root : {B - q, B + q})
        if (root > c.a && root < c.b) cut[nc++] = root;
    }
    std::sort(cut.begin(), cut.begin() + static_cast<long>(nc));
    for (std::size_t k = 0; k + 1 < nc; ++k) {
      const double a = cut[k], b = cut[k + 1];
      if (!(b > a)) continue;
      const double m = 0.5 * (a + b), w = 0.5 * (b - a);
      // Classify by the midpoint: fully below, fully above, or a segment piece.
      const double hm = (D - m * uz) / sigma;
      const double rm2 = c.r * c.r - (m - c.s) * (m - c.s);
      if (hm * hm >= rm2) {
        if (hm > 0) v += disk_integral(a, b, c.s, c.r);
        continue;
      }
      double sum = 0.0;
      for (std::size_t i = 0; i < kNodes; ++i) {
        const double s = m - w * gl.cos_phi[i];
        const double rho2 = c.r * c.r - (s - c.s) * (s - c.s);
        sum += gl.w_sin_phi[i] * segment_area(rho2, (D - s * uz) / sigma);
      }
      v += sum * w;
    }
  }
  return v;
}

}  // namespace rodflow::analysis
