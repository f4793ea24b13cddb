// Clump templates: sphere counts, offsets and the exact mass properties of the union
// (clump_template.h; paper Sec. II and Table 1).
#include "rodflow/geometry/clump_template.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rodflow/common/error.h"

namespace rodflow::geometry {
namespace {

// Integral over u in [p, q] of sum_k c[k] u^k.
template <std::size_t N>
double integrate_polynomial(const std::array<double, N>& c, double p, double q) {
  double sum = 0.0;
  for (std::size_t k = 0; k < N; ++k) {
    const double e = static_cast<double>(k + 1);
    sum += c[k] * (std::pow(q, e) - std::pow(p, e)) / e;
  }
  return sum;
}

struct PaperCount {
  double aspect_ratio;
  int spheres;
};
// Table 1 of the paper: the counts that reproduce both m_p/m and N_p (see the header).
constexpr PaperCount kPaperCounts[] = {{1.2, 3}, {1.5, 4}, {1.8, 3}, {2.0, 3}, {3.0, 5}, {4.0, 7}};

}  // namespace

UnionProperties union_of_collinear_spheres(std::span<const double> centres_in, double r, double density) {
  if (centres_in.empty()) throw UsageError("clump: no spheres");
  if (!(r > 0.0)) throw UsageError("clump: sphere radius must be positive");
  std::vector<double> c(centres_in.begin(), centres_in.end());
  std::sort(c.begin(), c.end());
  const std::size_t n = c.size();
  // Piece i: x in [lo_i, hi_i] where sphere i is the outermost surface.
  double volume = 0.0, moment = 0.0, axial = 0.0, second = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double lo = c[i] - r, hi = c[i] + r;
    if (i > 0) lo = std::max(lo, std::min(0.5 * (c[i - 1] + c[i]), c[i - 1] + r));
    if (i + 1 < n) hi = std::min(hi, std::max(0.5 * (c[i] + c[i + 1]), c[i + 1] - r));
    if (hi <= lo) continue;  // a sphere swallowed by coincident neighbours
    const double p = lo - c[i], q = hi - c[i], x0 = c[i];
    // cross-section area / pi = r^2 - u^2
    volume += kPi * integrate_polynomial(std::array<double, 3>{r * r, 0.0, -1.0}, p, q);
    // first moment: (x0 + u)(r^2 - u^2)
    moment += kPi * integrate_polynomial(std::array<double, 4>{x0 * r * r, r * r, -x0, -1.0}, p, q);
    // axial inertia density: (pi/2) rho(x)^4 = (pi/2)(r^2-u^2)^2
    axial += 0.5 * kPi * integrate_polynomial(std::array<double, 5>{r * r * r * r, 0.0, -2.0 * r * r, 0.0, 1.0}, p, q);
    // transverse inertia about the origin: pi rho^2 (rho^2/4 + x^2), x = x0 + u
    // = pi (r^2-u^2)^2 / 4 + pi (r^2-u^2)(x0^2 + 2 x0 u + u^2)
    const double r2 = r * r;
    std::array<double, 5> t{0.25 * r2 * r2 + r2 * x0 * x0, 2.0 * r2 * x0, -0.5 * r2 + r2 - x0 * x0, -2.0 * x0,
                            0.25 - 1.0};
    second += kPi * integrate_polynomial(t, p, q);
  }
  UnionProperties out;
  out.volume = volume;
  out.centre = moment / volume;
  out.inertia_axial = density * axial;
  out.inertia_transverse = density * (second - volume * out.centre * out.centre);
  return out;
}

int default_sphere_count(double R) {
  if (!(R >= 1.0)) throw UsageError("clump: aspect ratio must be >= 1, got " + std::to_string(R));
  if (!(R < 1e6)) throw UsageError("clump: aspect ratio must be < 1e6 (2e6 spheres), got " + std::to_string(R));
  if (R == 1.0) return 1;
  for (const auto& pc : kPaperCounts)
    if (std::abs(R - pc.aspect_ratio) < 1e-9) return pc.spheres;
  // The count as a double first: converting an out-of-range double to int is undefined.
  const double count = std::ceil((R - 1.0) / 0.5 - 1e-12) + 1;
  if (!(count <= kMaxTemplateSpheres)) {
    std::ostringstream m;
    m << "clump: aspect ratio " << R << " would need " << count << " spheres, more than a template holds ("
      << kMaxTemplateSpheres << ")";
    throw UsageError(m.str());
  }
  return static_cast<int>(count);
}

ClumpTemplate make_clump_template(double R, int spheres, double diameter) {
  if (!(R >= 1.0) || !std::isfinite(R)) {
    std::ostringstream m;
    m << "clump: aspect ratio must be a finite number >= 1, got " << R;
    throw UsageError(m.str());
  }
  if (!(diameter > 0.0)) throw UsageError("clump: sphere diameter must be positive");
  ClumpTemplate t;
  t.aspect_ratio = R;
  t.diameter = diameter;
  bool paper = false;
  for (const auto& pc : kPaperCounts) paper = paper || std::abs(R - pc.aspect_ratio) < 1e-9;
  if (spheres == 0) {
    spheres = default_sphere_count(R);
    t.rule = R == 1.0 ? "single sphere"
             : paper  ? "paper Table 1 count"
                      : "smallest count with centre spacing <= d/2";
  } else {
    t.rule = "user count";
  }
  if (spheres < 1) throw UsageError("clump: sphere count must be >= 1");
  if (spheres > kMaxTemplateSpheres)
    throw UsageError("clump: " + std::to_string(spheres) + " spheres, more than a template holds (" +
                     std::to_string(kMaxTemplateSpheres) + ")");
  if (spheres == 1 && R != 1.0) throw UsageError("clump: one sphere can only make R = 1");
  if (spheres > 1 && R == 1.0) throw UsageError("clump: R = 1 is a single sphere (got " + std::to_string(spheres) + " spheres)");
  const double length = (R - 1.0) * diameter;
  const double spacing = spheres > 1 ? length / (spheres - 1) : 0.0;
  if (spacing >= diameter) {
    std::ostringstream m;
    m << "clump: " << spheres << " spheres over R = " << R << " are " << spacing
      << " d apart: they would not touch (need spacing < d)";
    throw UsageError(m.str());
  }
  t.spheres = spheres;
  std::vector<double> centres(spheres);
  for (int i = 0; i < spheres; ++i) centres[i] = -0.5 * length + i * spacing;
  const double r = 0.5 * diameter;
  const UnionProperties u = union_of_collinear_spheres(centres, r);
  t.offsets.resize(spheres);
  for (int i = 0; i < spheres; ++i) t.offsets[i] = centres[i] - u.centre;
  t.radii.assign(spheres, r);
  t.volume = u.volume;
  t.mass = kDensity * u.volume;
  t.mass_ratio = u.volume / (kPi / 6.0);  // mass of one d = 1 sphere is rho pi/6 = 1
  t.inertia = {u.inertia_axial, u.inertia_transverse, u.inertia_transverse};
  return t;
}

std::array<double, 4> quaternion_from_axis(const std::array<double, 3>& u) {
  // q = (1 + e_x.u, e_x x u) normalised: the rotation by the angle between e_x and u about
  // their common normal. For u = -e_x any perpendicular axis will do: pi about z.
  const double w = 1.0 + u[0];
  if (w < 1e-12) return {0.0, 0.0, 0.0, 1.0};
  const double qy = -u[2], qz = u[1];
  const double s = 1.0 / std::sqrt(w * w + qy * qy + qz * qz);
  return {w * s, 0.0, qy * s, qz * s};
}

}  // namespace rodflow::geometry
