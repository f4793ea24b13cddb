// Clump templates: rigid rods made of equal spheres whose centres lie on the body x axis
// (the paper's particles, Sec. II and Table 1). For an aspect ratio R = a/d the spheres span a
// length a: centres at -(R-1)d/2 ... +(R-1)d/2, evenly spaced.
//
// Volume, centre of mass and principal inertia of the union are exact: the union of collinear
// equal spheres is a solid of revolution whose radius profile is, piece by piece, that of the
// nearest sphere; each piece is a polynomial integral done in closed form (no Monte Carlo).
//
// Units: the paper's reduced units, d = 1 and rho = 6/pi so that one sphere has mass m = 1.
// Inertia is in m d^2, principal axes = body axes: I[0] about the rod axis, I[1] = I[2] across.
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

namespace rodflow::geometry {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDensity = 6.0 / kPi;  // rho: a d = 1 sphere has mass 1

struct ClumpTemplate {
  double aspect_ratio = 1.0;     // R = a/d
  double diameter = 1.0;         // d of every sphere
  int spheres = 1;               // sphere count
  std::vector<double> offsets;   // sphere centres along the body x axis, relative to the centre of mass
  std::vector<double> radii;     // sphere radii (all d/2)
  double volume = 0.0;           // union volume, d^3
  double mass = 0.0;             // rho * volume, m
  double mass_ratio = 0.0;       // mass / (mass of one d sphere) = m_p/m of Table 1
  std::array<double, 3> inertia{};  // principal moments about the centre of mass, m d^2
  std::string rule;              // how the sphere count was chosen
};

struct UnionProperties {
  double volume = 0.0;
  double centre = 0.0;         // centre of mass along the axis
  double inertia_axial = 0.0;  // about the axis (rho = density)
  double inertia_transverse = 0.0;  // about a transverse axis through the centre of mass
};

// Exact volume, centre and inertia of the union of equal spheres of `radius` centred at `centres`
// (sorted or not) on one line, with mass density `density`.
UnionProperties union_of_collinear_spheres(std::span<const double> centres, double radius,
                                           double density = kDensity);

// The most spheres a template holds: a guard of the arithmetic (the scene's own, physical limit
// is far lower: scene/limits.h, docs/limits.md).
inline constexpr int kMaxTemplateSpheres = 1 << 20;

// The default sphere count for aspect ratio R: the paper's counts at its six aspect ratios
// (pinned by Table 1's m_p/m and N_p: 3, 4, 3, 3, 5, 7 for R = 1.2, 1.5, 1.8, 2, 3, 4), otherwise
// the smallest count whose centre spacing is at most d/2 (the paper's minimum overlap); 1 at R = 1.
// Throws UsageError for R < 1 or a count above kMaxTemplateSpheres (an R of about 5e5).
int default_sphere_count(double aspect_ratio);

// Builds the template. spheres = 0 picks default_sphere_count(R). Throws UsageError for R < 1,
// a count < 1 or above kMaxTemplateSpheres, a single sphere with R != 1, or a spacing >= d (spheres would not touch).
ClumpTemplate make_clump_template(double aspect_ratio, int spheres = 0, double diameter = 1.0);

// The minimal rotation taking the body x axis (1,0,0), the rod axis, to the unit vector u, as a
// body-to-space quaternion (w, x, y, z); pi about z for u = -x.
std::array<double, 4> quaternion_from_axis(const std::array<double, 3>& u);

}  // namespace rodflow::geometry
