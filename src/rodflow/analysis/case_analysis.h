// The per-case analysis of one trajectory (DESIGN.md §5, §8; paper Sec. II-III, App. A-B): slice
// profiles with block-averaged errors, the local-strain criterion, orientation statistics,
// pdf(theta), omega_theta(theta), Jeffery and Talbot curves, zones, the transient and transverse
// profiles. Frames are streamed through accumulate(); reduce() forms every estimate.
//
//   - Slices: slice k = [k h, (k+1) h) in z measured from the bottom wall's sphere centres (the
//     trajectory wall named "bottom", per frame; without one, the box's lower edge); z = centre.
//   - Bulk filter 1.5 <= y - y0 <= Ly - 1.5 (y0 the box's lower y, Ly the scene's "ly" or the box
//     width) only when the scene has sidewalls (scene "sidewalls" = 1, or y not periodic).
//     The filter applies to the profiles and orientation; the solid fraction phi counts every
//     body's exact volume inside the slab (solid_fraction.h) over the whole Lx x Ly cross-section,
//     and the transverse profiles bin every body in y.
//   - Window: frames with t >= window_start (option; "auto": the time the global strain
//     gamma_g = V (t - t_shear)/L_z reaches auto_window_strain, V and L_z from the first driven
//     frame, but no later than the midpoint of [t_shear, t_end], so that at least half of the
//     driven run is averaged).
//   - Local strain (paper Sec. II, App. B): strain_k = gdot_k (window_start - shear_start);
//     kinematic_ok when >= strain_kinematic, orientation_ok when >= strain_orientation (0 accepts
//     every slice with data); a slice also needs >= min_bodies bodies per window frame.
//   - Profiles: v = <v_x>, omega_y, omega_paper = -omega_y sign(dv_x/dz) (DESIGN.md §3), dv_x/dz by
//     `derivative` (derivatives.h; all three are stored), gdot = |dv_x/dz|, S (three definitions,
//     orientation.h) and theta_bar pooled over the slice's bodies in the window, theta mirrored
//     (theta -> -theta) where dv_x/dz > 0; errors by block averaging (block_average.h).
//   - Global S, theta_bar: every body of the orientation_ok slices under one director.
//   - pdf(theta) over the orientation_ok slices (mirrored per slice); omega_theta(theta) = bin
//     average of omega_paper / gdot(z_p), z_p the body's slice; Jeffery's omega/gdot at the bin
//     centres (theory.h).
//   - k: omega_paper = -k gdot through the origin, weighted by 1/omega_err^2, over the
//     kinematic_ok slices; k_err scaled by sqrt(chi2/dof) when that exceeds 1.
//   - Transient (Fig. 5a inset, App. B Fig. 10c): S of all bulk bodies per frame after shear
//     start against gamma_g = V (t - t_shear)/L_z (L_z: top wall minus bottom reference, or the
//     highest body), and gamma_min = min_k(gdot_k) (t - t_shear).
//   - Zones and transverse profiles: zones.h; v(y), omega_y(y) per zone, and rescaled by their
//     y-average.
#pragma once
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "rodflow/analysis/block_average.h"
#include "rodflow/analysis/orientation.h"
#include "rodflow/analysis/uniform_axis.h"
#include "rodflow/analysis/zones.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::schema {
class TrajectoryReader;
}

namespace rodflow::analysis {

enum class DerivativeMethod { kInSlice, kCentral, kSpline };
std::string to_string(DerivativeMethod m);
DerivativeMethod derivative_method_from_string(const std::string& s);  // UsageError when unknown

struct AnalysisOptions {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double slice = 2.0;               // d
  double bulk = 1.5;                // d; ignored without sidewalls
  double shear_start = kUnset;      // unset: scene "shear_start", else the first frame's time
  double window_start = kUnset;     // unset: auto
  double auto_window_strain = 10.0;
  double strain_kinematic = 5.0;
  double strain_orientation = 10.0;
  OrderDefinition order = OrderDefinition::kPlanar;
  DerivativeMethod derivative = DerivativeMethod::kInSlice;
  std::size_t theta_bins = 36;      // over (-90, 90]
  double transverse_bin = 1.0;      // d
  double min_bodies = 1.0;          // mean bodies per window frame for a slice to be used
  std::size_t min_blocks = 8;
  ZoneOptions zones;

  bool IsValid(std::string* why) const;
};

// What the analysis inferred from the trajectory (and how), fixed at construction.
struct CaseSetup {
  double shear_start = 0.0;
  std::string shear_start_source;  // "option", "scene", "first frame"
  double window_start = 0.0;
  std::string window_source;       // "option", "auto (strain)", "auto (midpoint)"
  double t_end = 0.0;
  bool sidewalls = false;
  double ly = 0.0, lx = 0.0;
  int bottom_wall = -1, top_wall = -1, drive_wall = -1;
  bool bottom_drive = true;
  double drive_velocity = std::numeric_limits<double>::quiet_NaN();  // V, signed
  std::string drive_velocity_source;
  double aspect_ratio = 1.0;
  std::string kind;
  std::size_t blocks_capped = 0;  // basic profile values whose block length hit the cap
  std::vector<std::string> notices;
};

struct Profiles {
  std::vector<double> z, z_mean, n, v, v_err, dvdz, dvdz_err, gdot, gdot_err, omega_y, omega_paper, omega_err;
  std::vector<double> S, S_err, S_planar, S_planar_err, S_director3d, S_director3d_err, S_qtensor, S_qtensor_err;
  std::vector<double> theta_bar, theta_bar_err, phi, phi_err, strain;
  std::vector<double> dvdz_inslice, dvdz_inslice_err, dvdz_central, dvdz_central_err, dvdz_spline, dvdz_spline_err;
  std::vector<double> dvdz_creep, v_rescaled;
  // Talbot et al. (2024) <omega>/gdot from the slice's S2D = (4 S_planar - 1)/3 and theta_bar.
  std::vector<double> talbot_rate;
  std::vector<int> kinematic_ok, orientation_ok, zone;
};

struct OrientationResult {
  std::vector<double> theta_edges, theta_centres, pdf, pdf_err, omega_theta, omega_theta_err, jeffery, counts;
};

struct GlobalResult {
  double S = 0, S_err = 0, S_planar = 0, S_planar_err = 0, S_director3d = 0, S_director3d_err = 0;
  double S_qtensor = 0, S_qtensor_err = 0, theta_bar = 0, theta_bar_err = 0, s2d = 0;
  double k = 0, k_err = 0, k_chi2_dof = 0;
  double aspect_ratio = 1, jeffery_orbit_average = 0, talbot_rate = 0;
  std::size_t kinematic_slices = 0, orientation_slices = 0, window_frames = 0, bodies = 0;
};

struct Transient {
  std::vector<double> time, gamma_g, gamma_min, S, S_planar, S_director3d, S_qtensor, height;
};

struct TransverseProfile {
  std::string zone;  // "shear" | "creep"
  std::vector<double> y, n, v, omega_y, v_rescaled, omega_rescaled;
};

struct CaseResult {
  AnalysisOptions options;
  CaseSetup setup;
  Profiles profiles;
  OrientationResult orientation;
  GlobalResult global;
  Transient transient;
  ZoneResult zones;
  std::vector<TransverseProfile> transverse;
};

class CaseAnalysis {
 public:
  // times: every frame time of the trajectory (for the window and the defaults). Throws
  // UsageError for invalid options, DataError for an unusable trajectory.
  CaseAnalysis(const schema::TrajectoryHeader& header, std::span<const double> times, AnalysisOptions options);

  // Frames in time order.
  void accumulate(const schema::Frame& frame);
  CaseResult reduce() const;
  void reset();

  const CaseSetup& setup() const { return setup_; }
  const AnalysisOptions& options() const { return options_; }
  std::size_t window_frames() const { return series_.frames(); }

 private:
  void start_slices(const schema::Frame& frame);
  void resolve_window(const schema::Frame& frame);
  double reference_z(const schema::Frame& frame) const;

  const schema::TrajectoryHeader* header_;
  AnalysisOptions options_;
  CaseSetup setup_;
  UniformAxis slices_;
  UniformAxis theta_axis_;
  UniformAxis y_axis_;
  bool slices_ready_ = false;
  bool window_resolved_ = false;
  std::size_t slice_width_ = 0;
  BlockSeries series_;
  std::vector<double> transverse_;  // [slice][ybin][n, sum v, sum omega]
  Transient transient_;
  double drive_vx_sum_ = 0.0;
  std::size_t drive_vx_frames_ = 0;
  std::size_t bodies_ = 0;
};

// Streams every frame of a trajectory through a CaseAnalysis.
CaseResult analyze_trajectory(const schema::TrajectoryReader& reader, const AnalysisOptions& options);

}  // namespace rodflow::analysis
