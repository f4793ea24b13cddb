// The setup of one case inferred from its trajectory (case_setup.h).
#include "rodflow/analysis/case_setup.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "rodflow/common/error.h"

namespace rodflow::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

int find_wall(const schema::TrajectoryHeader& h, const std::string& word) {
  for (std::size_t i = 0; i < h.walls.size(); ++i)
    if (lower(h.walls[i].name).find(word) != std::string::npos) return static_cast<int>(i);
  return -1;
}

}  // namespace

CaseSetup infer_case_setup(const schema::TrajectoryHeader& header, std::span<const double> times,
                           const AnalysisOptions& options) {
  if (times.empty()) throw DataError("trajectory has no frames: nothing to analyse");
  if (header.bodies() == 0) throw DataError("trajectory has no bodies: nothing to analyse");
  CaseSetup s;
  const auto& sc = header.scene;
  s.kind = sc.string("kind", "custom");
  s.t_end = times.back();
  // Shear start.
  if (options.shear_start) {
    s.shear_start = *options.shear_start;
    s.shear_start_source = ShearStartSource::kOption;
  } else if (sc.numbers.count("shear_start")) {
    s.shear_start = sc.numbers.at("shear_start");
    s.shear_start_source = ShearStartSource::kScene;
  } else {
    s.shear_start = kNaN;  // WallMotionStart, frame by frame
    s.shear_start_source = ShearStartSource::kWallMotion;
  }
  // Walls and the drive.
  s.bottom_wall = find_wall(header, "bottom");
  s.top_wall = find_wall(header, "top");
  const std::string drive = lower(sc.string("drive", ""));
  if (drive == "bottom" || drive == "top") {
    s.bottom_drive = drive == "bottom";
    s.drive_wall = s.bottom_drive ? s.bottom_wall : s.top_wall;
  } else {
    s.drive_wall = s.bottom_wall >= 0 ? s.bottom_wall : s.top_wall;
    s.bottom_drive = s.drive_wall < 0 || s.drive_wall == s.bottom_wall;
    if (s.bottom_wall >= 0 && s.top_wall >= 0)
      s.notices.push_back("no 'drive' in the scene: the driving wall is chosen from the wall velocities");
  }
  // Sidewalls and widths.
  s.sidewalls = sc.number("sidewalls", header.boundary[1] == schema::Boundary::kNone ? 1.0 : 0.0) == 1.0;
  s.ly = sc.number("ly", kNaN);
  s.lx = sc.number("lx", kNaN);
  // Aspect ratio: the scene's, else the template of most bodies.
  if (sc.numbers.count("aspect_ratio")) {
    s.aspect_ratio = sc.numbers.at("aspect_ratio");
  } else {
    std::vector<std::size_t> count(header.templates.size(), 0);
    for (auto sp : header.species) ++count[static_cast<std::size_t>(sp)];
    const auto it = std::max_element(count.begin(), count.end());
    s.aspect_ratio = header.templates[static_cast<std::size_t>(it - count.begin())].aspect_ratio;
  }
  // Window start: the option, or resolved at the first driven frame (resolve_auto_window).
  if (options.window_start) {
    s.window_start = *options.window_start;
    s.window_source = WindowSource::kOption;
    if (s.window_start > s.t_end)
      throw UsageError("the window starts after the last frame (t = " + std::to_string(s.t_end) + ")");
  } else {
    s.window_start = kNaN;
  }
  return s;
}

bool WallMotionStart::observe(const schema::TrajectoryHeader& header, const schema::Frame& f, CaseSetup* setup) {
  CaseSetup& s = *setup;
  const bool first = first_;
  first_ = false;
  // The wall moving fastest along x (only the scene's drive, when it names one).
  const bool named = s.drive_wall >= 0 && !lower(header.scene.string("drive", "")).empty();
  int moving = -1;
  double speed = kRestSpeed;
  for (std::size_t w = 0; w < f.walls.size(); ++w) {
    if (named && static_cast<int>(w) != s.drive_wall) continue;
    const double v = std::abs(f.walls[w].velocity[0]);
    if (v > speed) moving = static_cast<int>(w), speed = v;
  }
  if (f.walls.empty()) {
    s.shear_start = f.time;
    s.shear_start_source = ShearStartSource::kFirstFrame;
    s.notices.push_back("no shear start in the trajectory's scene and no walls: taking the first frame's time " +
                        number(f.time) + " (use --shear-start or --scene)");
    return true;
  }
  if (moving < 0) {  // every wall at rest: not sheared yet
    t_rest_ = f.time;
    x_rest_.resize(f.walls.size());
    for (std::size_t w = 0; w < f.walls.size(); ++w) x_rest_[w] = f.walls[w].position[0];
    return false;
  }
  const auto& wall = f.walls[static_cast<std::size_t>(moving)];
  const std::string name = header.walls[static_cast<std::size_t>(moving)].name;
  if (first) {
    s.shear_start = f.time;
    s.shear_start_source = ShearStartSource::kFirstFrame;
    s.notices.push_back("no shear start in the trajectory's scene, and the " + name + " wall already moves (v_x = " +
                        number(wall.velocity[0]) + ") in the first frame: taking its time " + number(f.time) +
                        "; the shear may have started earlier (use --shear-start or --scene)");
    return true;
  }
  // Displacement since the last frame at rest, at the velocity now: back to the start.
  const double back = (wall.position[0] - x_rest_[static_cast<std::size_t>(moving)]) / wall.velocity[0];
  s.shear_start = std::clamp(f.time - (std::isfinite(back) ? back : 0.0), t_rest_, f.time);
  s.shear_start_source = ShearStartSource::kWallMotion;
  s.notices.push_back("shear start " + number(s.shear_start) + " from the wall motion: the " + name +
                      " wall is at rest at t = " + number(t_rest_) + " and moves at v_x = " +
                      number(wall.velocity[0]) + " at t = " + number(f.time) + " (use --shear-start to override)");
  return true;
}

double bottom_reference_z(const CaseSetup& setup, const schema::TrajectoryHeader& header, const schema::Frame& f) {
  if (setup.bottom_wall >= 0) return f.walls[static_cast<std::size_t>(setup.bottom_wall)].position[2];
  return header.origin[2];
}

double cell_height(const CaseSetup& setup, const schema::Frame& f, double z0, double margin) {
  if (setup.top_wall >= 0) return f.walls[static_cast<std::size_t>(setup.top_wall)].position[2] - z0;
  double zmax = -1e300;
  for (std::size_t i = 0; i < f.bodies(); ++i) zmax = std::max(zmax, f.position[3 * i + 2]);
  return zmax - z0 + margin;
}

void resolve_auto_window(const schema::TrajectoryHeader& header, const schema::Frame& f, double auto_window_strain,
                         CaseSetup* setup) {
  CaseSetup& s = *setup;
  const double height = cell_height(s, f, bottom_reference_z(s, header, f), 0.5);
  double V = kNaN;
  if (s.drive_wall >= 0) V = f.walls[static_cast<std::size_t>(s.drive_wall)].velocity[0];
  if (!(std::abs(V) > 0.0)) V = header.scene.number("v_tilde", kNaN);
  const double t_mid = s.shear_start + 0.5 * (s.t_end - s.shear_start);
  const double t_strain = std::abs(V) > 0.0 && height > 0.0 ? s.shear_start + auto_window_strain * height / std::abs(V) : kNaN;
  if (std::isfinite(t_strain) && t_strain <= t_mid) {
    s.window_start = t_strain;
    s.window_source = WindowSource::kAutoStrain;
  } else {
    s.window_start = t_mid;
    s.window_source = WindowSource::kAutoMidpoint;
  }
}

void complete_setup_from_frame(const schema::TrajectoryHeader& header, const schema::Frame& f, CaseSetup* setup) {
  CaseSetup& s = *setup;
  if (!std::isfinite(s.ly)) s.ly = f.box_edges[1];
  if (!std::isfinite(s.lx)) s.lx = f.box_edges[0];
  // The drive: when the scene did not say, the wall moving fastest along x.
  if (lower(header.scene.string("drive", "")).empty() && s.bottom_wall >= 0 && s.top_wall >= 0) {
    const double vb = std::abs(f.walls[static_cast<std::size_t>(s.bottom_wall)].velocity[0]);
    const double vt = std::abs(f.walls[static_cast<std::size_t>(s.top_wall)].velocity[0]);
    s.bottom_drive = vb >= vt;
    s.drive_wall = s.bottom_drive ? s.bottom_wall : s.top_wall;
  }
}

void resolve_drive_velocity(const schema::TrajectoryHeader& header, double drive_vx_sum, std::size_t drive_vx_frames,
                            CaseSetup* setup) {
  CaseSetup& s = *setup;
  if (drive_vx_frames > 0 && std::abs(drive_vx_sum) > 0.0) {
    s.drive_velocity = drive_vx_sum / static_cast<double>(drive_vx_frames);
    s.drive_velocity_source = DriveVelocitySource::kDrivingWall;
  } else if (header.scene.numbers.count("v_tilde")) {
    s.drive_velocity = header.scene.numbers.at("v_tilde");
    s.drive_velocity_source = DriveVelocitySource::kSceneVTilde;
  } else {
    s.drive_velocity_source = DriveVelocitySource::kUnknown;
    s.notices.push_back("no driving wall velocity: slip velocity and global strain are undefined");
  }
}

}  // namespace rodflow::analysis
