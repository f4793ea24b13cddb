// The paper's figures for the cases of a report (issue 5 item 4), as report::Figure objects
// (figure.h renders them with gnuplot), every point taken from the case analysis files and the
// fit result at this run:
//   fig2_velocity      v_x(z) per case with error bars (paper Fig. 2, velocity profiles)
//   fig2_omega         omega_paper(z) per case, and -gdot(z)/2, the sphere value (Fig. 2)
//   fig3_pdf_theta     pdf(theta) over the orientation_ok slices (Fig. 3a)
//   fig3_omega_theta   omega_theta(theta) = <omega_paper/gdot> per theta bin, with Jeffery's
//                      omega/gdot = -(R^2 sin^2 + cos^2)/(R^2 + 1) for each case's R (Fig. 3b)
//   fig4_collapse      omega_paper/alpha vs gdot over the slices the fit used, alpha = 1 - S^b
//                      with the slice S and the fitted b (Eq. 2), and the line -gdot/2 (Fig. 4)
//   fig4_collapse_log  the same as |omega_paper/alpha| on log-log axes, line gdot/2 (Fig. 4 inset)
//   fig3a_inset_S_phi  global S and phi (mean over the slices used) vs R (Fig. 3a inset)
//   fig5a_inset_S_strain  S of the bulk vs the global strain gamma_g (Fig. 5a inset)
// Angles in degrees, z in d, rates in sqrt(g/d).
#pragma once
#include <vector>

#include "rodflow/report/case_table.h"
#include "rodflow/report/figure.h"

namespace rodflow::report {

// S and alpha use the fit's S definition (fit.order_parameter) and exponent b.
std::vector<Figure> paper_figures(const std::vector<ReportCase>& cases, const FitResult& fit);

}  // namespace rodflow::report
