// The paper's figures for the cases of a report (issue 5 item 4; issue 15 item 5), as
// report::Figure objects (figure.h renders them with gnuplot), every point taken from the case
// analysis files and the fit result at this run:
//   fig2_velocity      v_x(z) per case with error bars (paper Fig. 2, velocity profiles)
//   fig2_omega         ω(z) per case with error bars, and −γ̇(z)/2, the sphere value, dashed (Fig. 2)
//   fig3_pdf_theta     pdf(θ) over the orientation_ok slices (Fig. 3a)
//   fig3_omega_theta   ω_θ(θ) = <ω/γ̇> per θ bin, with Jeffery's ω/γ̇ = −(R² sin²θ + cos²θ)/(R² + 1)
//                      for each case's R, dashed (Fig. 3b)
//   fig4_collapse      two panels over the slices the fit used: α = −2ω/γ̇ against S with the
//                      paper's α = 1 − S^2.6 and ours, 1 − S^b with the fitted b; and ω/α against
//                      γ̇ (α = 1 − S^b with each slice's S) with the line −γ̇/2 (Fig. 4)
//   fig4_collapse_log  |ω/α| against γ̇ on log-log axes, line γ̇/2 (Fig. 4 inset)
//   fig3a_inset_S_phi  two panels: global S and φ (mean over the slices used) against R (Fig. 3a inset)
//   fig5a_inset_S_strain  S of the bulk against the global strain γ_g (Fig. 5a inset)
// Angles in degrees, z in d, velocities in sqrt(g d), rates in sqrt(g/d); errors are the
// block-averaged ones of the analysis, propagated (ω/α, α) where a figure combines them.
//
// Styles: a case is a group of realisations (/parameters group, else the file's case name); every
// case keeps one colour and one point type in every figure (case_styles), from the Okabe-Ito
// colour-blind-safe palette without its yellow (kPalette), and one legend entry (its first
// realisation). Figures of one series per case show at most kCasesPerFigure cases: more cases
// split them into fig2_velocity, fig2_velocity_2, ... (the collapse keeps every case of the fit
// in one figure, its key in columns).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "rodflow/report/case_table.h"
#include "rodflow/report/figure.h"

namespace rodflow::report {

inline constexpr std::array<const char*, 7> kPalette = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                         "#E69F00", "#56B4E9", "#000000"};
inline constexpr std::array<int, 5> kPointTypes = {7, 5, 9, 11, 13};  // filled circle, square, triangles, diamond
inline constexpr std::size_t kCasesPerFigure = kPalette.size();

struct CaseStyle {
  std::string group, colour;
  int point_type = 7;
  std::size_t index = 0;  // first-seen order of the group among the report's cases
};

// The group of a report case: its analysis file's group, else its name.
std::string case_group(const ReportCase& c);

// One style per group, in first-seen order: group i gets colour i mod 7 and point type i / 7.
std::vector<CaseStyle> case_styles(const std::vector<ReportCase>& cases);

// S and alpha use the fit's S definition (fit.order_parameter) and exponent b.
std::vector<Figure> paper_figures(const std::vector<ReportCase>& cases, const FitResult& fit);

}  // namespace rodflow::report
