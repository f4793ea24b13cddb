// The options of the per-case analysis (case_analysis.h) and the setup it infers from a
// trajectory, with the enums they use and their one pair of string conversions each (the words
// stored in the analysis file and accepted on the command line; docs/analysis-file.md).
//
// Paper references: slices of thickness 2d (Sec. II), the bulk filter next to sidewalls, the
// local-strain thresholds 5 (kinematics) and 10 (orientation) (Sec. II, App. B;
// strain_criterion.h: by default the paper's when a slice reaches them, else lowered to the run),
// the averaging window after a global strain of 10; the drift test's threshold |z| <= 2 between
// the window's halves (drift_test.h).
#pragma once
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rodflow/analysis/orientation.h"
#include "rodflow/analysis/zones.h"

namespace rodflow::analysis {

// How dv_x/dz is estimated per slice (derivatives.h): the in-slice least-squares slope, central
// differences of the slice means, or the derivative of a smoothing spline through them.
enum class DerivativeMethod { kInSlice, kCentral, kSpline };
std::string to_string(DerivativeMethod m);  // inslice | central | spline
bool from_string(std::string_view word, DerivativeMethod* out);

struct AnalysisOptions {
  double slice = 2.0;                  // slice thickness, d
  double bulk = 1.5;                   // d from each sidewall; ignored without sidewalls
  std::optional<double> shear_start;   // unset: the scene's "shear_start", else from the wall motion (case_setup.h)
  std::optional<double> window_start;  // unset: automatic (auto_window_strain)
  double auto_window_strain = 10.0;
  // Local-strain thresholds (strain_criterion.h). Unset: automatic, the paper's 5 and 10 when a
  // slice reaches them, else half the largest local strain of the run (resolve_strain_threshold).
  std::optional<double> strain_kinematic;
  std::optional<double> strain_orientation;
  OrderParameter order = OrderParameter::kPlanar;
  DerivativeMethod derivative = DerivativeMethod::kInSlice;
  std::size_t theta_bins = 36;         // over (-90, 90]
  double transverse_bin = 1.0;         // d
  double min_bodies = 1.0;             // mean bodies per window frame for a slice to be used
  std::size_t min_blocks = 8;
  double drift_threshold = 2.0;        // |z| above which a slice drifts (drift_test.h)
  ZoneOptions zones;
  // Which realisation this is (a campaign's replicas; docs/analysis-file.md, /parameters): the
  // case it realises ("": not given, readers take the case name) and its replica number
  // (1-based; 0: not a replica). Recorded only; the analysis does not depend on them.
  std::string group;
  int replica = 0;

  // False (with the offending field named in *why) for a value the analysis cannot use.
  bool IsValid(std::string* why) const;
};

// Where the shear start came from: the option, the scene, the first frame at which a wall moves
// along x after frames at rest (case_setup.h), or the first frame (no walls, or a wall that
// already moves in the first frame).
enum class ShearStartSource { kOption, kScene, kWallMotion, kFirstFrame };
std::string to_string(ShearStartSource s);  // option | scene | wall motion | first frame
bool from_string(std::string_view word, ShearStartSource* out);

// How the window start was chosen: given, at the global strain auto_window_strain, or at the
// midpoint of the driven run (when that strain is reached later or never).
enum class WindowSource { kOption, kAutoStrain, kAutoMidpoint };
std::string to_string(WindowSource s);  // option | auto (global strain) | auto (midpoint)
// Accepts to_string's words and the sentences of window_source_description.
bool from_string(std::string_view word, WindowSource* out);
// The sentence stored in the analysis file: to_string's words with the strain threshold.
std::string window_source_description(WindowSource s, double auto_window_strain);

// Where the drive velocity V came from.
enum class DriveVelocitySource { kDrivingWall, kSceneVTilde, kUnknown };
std::string to_string(DriveVelocitySource s);  // driving wall | scene v_tilde | unknown
bool from_string(std::string_view word, DriveVelocitySource* out);

// How a local-strain threshold was chosen: given (an option), automatic at the paper's value (a
// slice reached it), or automatic and lowered to the run (no slice reached the paper's value).
enum class StrainThresholdSource { kOption, kPaper, kRunLength };
std::string to_string(StrainThresholdSource s);  // option | auto (paper) | auto (run length)
bool from_string(std::string_view word, StrainThresholdSource* out);

// What the analysis inferred from the trajectory (and how): fixed at construction, except the
// shear start from the wall motion (the first moving frame), the window and the drive (the first
// window frames) and the strain thresholds (reduce).
struct CaseSetup {
  double shear_start = 0.0;
  ShearStartSource shear_start_source = ShearStartSource::kFirstFrame;
  double window_start = 0.0;
  WindowSource window_source = WindowSource::kOption;
  double t_end = 0.0;
  bool sidewalls = false;
  double ly = 0.0, lx = 0.0;
  int bottom_wall = -1, top_wall = -1, drive_wall = -1;
  bool bottom_drive = true;
  double drive_velocity = std::numeric_limits<double>::quiet_NaN();  // V, signed
  DriveVelocitySource drive_velocity_source = DriveVelocitySource::kUnknown;
  // The local-strain thresholds used, how each was chosen, and the largest local strain of a slice
  // with data at the window start (NaN: no slice with data).
  double strain_kinematic = 0.0, strain_orientation = 0.0;
  StrainThresholdSource strain_kinematic_source = StrainThresholdSource::kOption;
  StrainThresholdSource strain_orientation_source = StrainThresholdSource::kOption;
  double max_strain = std::numeric_limits<double>::quiet_NaN();
  double aspect_ratio = 1.0;
  std::string kind;
  std::size_t blocks_capped = 0;  // basic profile values whose block length hit the cap
  std::vector<std::string> notices;
};

}  // namespace rodflow::analysis
