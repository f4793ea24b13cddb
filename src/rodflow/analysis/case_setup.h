// What the per-case analysis infers from a trajectory before and while it reads frames (paper
// Sec. II; conventions in docs/conventions.md):
//   - the shear start: the option, else the scene's "shear_start", else from the wall motion
//     (WallMotionStart): the first frame in which a wall moves along x, faster than kRestSpeed,
//     after frames in which every wall was at rest; the start is placed where the wall's
//     displacement since its last frame at rest, at its velocity, puts it. Without walls, or
//     with a wall that already moves in the first frame, the first frame's time;
//   - the walls named "bottom" and "top", the driving wall (the scene's "drive", else the wall
//     moving fastest along x at the first window frame), sidewalls (scene "sidewalls" = 1, or y
//     not periodic), the aspect ratio (the scene's, else the template of most bodies);
//   - the window start: the option, or at the first driven frame the time the global strain
//     gamma_g = V (t - t_shear)/L_z reaches auto_window_strain, but no later than the midpoint of
//     [t_shear, t_end], so that at least half of the driven run is averaged;
//   - the drive velocity V: measured on the driving wall over the window, else the scene's v_tilde.
#pragma once
#include <span>
#include <vector>

#include "rodflow/analysis/analysis_options.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::analysis {

// Everything known before the first frame (shear_start NaN when it is to come from the wall
// motion). Throws DataError for an empty trajectory.
CaseSetup infer_case_setup(const schema::TrajectoryHeader& header, std::span<const double> times,
                           const AnalysisOptions& options);

// A wall faster than this along x (sqrt(g d)) is moving; LIGGGHTS and minimal_dem write exactly 0
// for a wall at rest, and drives are O(1).
inline constexpr double kRestSpeed = 1e-6;

// The shear start from the wall motion, frame by frame (frames in time order).
class WallMotionStart {
 public:
  // Returns true once the shear start is known; it is then in setup->shear_start, with its
  // source and a notice.
  bool observe(const schema::TrajectoryHeader& header, const schema::Frame& frame, CaseSetup* setup);

 private:
  bool first_ = true;
  double t_rest_ = 0.0;
  std::vector<double> x_rest_;  // every wall's x at the last frame at rest
};

// z of the bottom reference in a frame: the bottom wall's sphere centres, else the box's lower edge.
double bottom_reference_z(const CaseSetup& setup, const schema::TrajectoryHeader& header, const schema::Frame& frame);

// L_z in a frame: the top wall minus z0, else the highest body centre minus z0 plus margin.
double cell_height(const CaseSetup& setup, const schema::Frame& frame, double z0, double margin);

// The automatic window start, from the first driven frame.
void resolve_auto_window(const schema::TrajectoryHeader& header, const schema::Frame& frame, double auto_window_strain,
                         CaseSetup* setup);

// At the first window frame: the box widths when the scene has none, and the driving wall from
// the wall velocities when the scene does not name it.
void complete_setup_from_frame(const schema::TrajectoryHeader& header, const schema::Frame& frame, CaseSetup* setup);

// V over the window: the driving wall's mean v_x (sum over frames), else the scene's v_tilde.
void resolve_drive_velocity(const schema::TrajectoryHeader& header, double drive_vx_sum, std::size_t drive_vx_frames,
                            CaseSetup* setup);

}  // namespace rodflow::analysis
