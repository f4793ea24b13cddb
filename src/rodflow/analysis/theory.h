// Theory curves the analysis writes beside the measurements (paper Sec. III, Fig. 3b).
//
// Jeffery orbits of a prolate spheroid of aspect ratio R in simple shear u_x = G z (Jeffery,
// Proc. R. Soc. A 102 (1922) 161, doi:10.1098/rspa.1922.0078; Bretherton, J. Fluid Mech. 14
// (1962) 284, doi:10.1017/S002211206200124X), in the paper's sense (bottom-driven, G < 0, theta
// as in orientation.h, gdot = |G|):
//   d theta / dt = (gdot/2)(1 - beta cos 2theta),  beta = (R^2 - 1)/(R^2 + 1)
//   omega/gdot   = -(cos^2 theta + R^2 sin^2 theta)/(R^2 + 1) = -(1/2)(1 - beta cos 2theta)
//   orbit average -R/(R^2 + 1); period gdot T = 2 pi (R + 1/R); on the orbit
//   tan theta(t) = tan(gdot t R/(R^2 + 1)) / R and the time density is
//   P(theta) = R / (pi (cos^2 theta + R^2 sin^2 theta)), so <cos 2theta> = (R - 1)/(R + 1).
// Noisy Jeffery in 2D (Talbot, Antoine, Claudin, Somfai, Borzsonyi, Phys. Rev. E 110 (2024),
// arXiv:2403.06795): d theta = (gdot/2)(1 - beta cos 2theta) dt + sqrt(2 D_r) dW; averaging the
// drift over any stationary distribution gives the exact identity
//   <omega>/gdot = -(1/2)(1 - beta S2D cos 2 theta_bar),  S2D = |<exp 2i theta>|.
// Angles are in degrees where the name says _deg, otherwise radians.
#pragma once

namespace rodflow::analysis {

double jeffery_beta(double aspect_ratio);
// omega_paper / gdot at theta (degrees).
double jeffery_rate(double aspect_ratio, double theta_deg);
double jeffery_orbit_average(double aspect_ratio);
// Period times gdot.
double jeffery_period(double aspect_ratio);
// theta (degrees, folded into (-90, 90]) at strain gdot t on the orbit through theta = 0 at t = 0.
double jeffery_orbit_theta_deg(double aspect_ratio, double strain);
// Time density on the orbit, per radian.
double jeffery_time_density(double aspect_ratio, double theta_rad);
// Talbot et al. (2024) mean rate <omega>/gdot from S2D and theta_bar (degrees).
double talbot_mean_rate(double aspect_ratio, double s2d, double theta_bar_deg);

}  // namespace rodflow::analysis
