// The sign conventions of the paper (Sec. II, Fig. 2; docs/conventions.md): profiles are
// reported as if every slice were sheared with dv_x/dz < 0, so
//   - theta is mirrored (theta -> -theta, u_z -> -u_z) in slices where dv_x/dz > 0;
//   - omega_paper = -omega_y sign(dv_x/dz): positive for rotation with the vorticity's sense, so
//     rods that rotate "against" the shear, as spheres do, give omega_paper < 0 = -k gdot.
#pragma once
#include <cstddef>

namespace rodflow::analysis {

// True where the slice's theta (and pdf, theta bins, orientation moments) are mirrored.
inline bool mirrors_theta(double dvdz) { return dvdz > 0; }

// -1 where mirrors_theta(dvdz), else +1 (a factor on theta_bar).
inline double theta_mirror_factor(double dvdz) { return mirrors_theta(dvdz) ? -1.0 : 1.0; }

// The theta bin that bin b of an even, symmetric (-90, 90] axis of `bins` bins maps to.
inline std::size_t mirrored_theta_bin(std::size_t b, std::size_t bins, bool mirror) {
  return mirror ? bins - 1 - b : b;
}

// sign(x) in {-1, 0, 1}.
inline double sign_of(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// omega_paper = -omega_y sign(dv_x/dz).
inline double omega_paper(double omega_y, double dvdz) { return -omega_y * sign_of(dvdz); }

}  // namespace rodflow::analysis
