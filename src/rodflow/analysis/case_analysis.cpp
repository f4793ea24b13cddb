#include "rodflow/analysis/case_analysis.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "rodflow/analysis/derivatives.h"
#include "rodflow/analysis/solid_fraction.h"
#include "rodflow/analysis/theory.h"
#include "rodflow/common/error.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Record layout: [frames, drive wall v_x sum, per slice: kFields + 2 per theta bin].
enum Field : std::size_t {
  kN = 0, kZ, kZZ, kV, kVV, kZV, kW, kWW, kPhi, kC2, kS2, kUU, kFields = kUU + 6
};
constexpr std::size_t kHead = 2;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

int find_wall(const schema::TrajectoryHeader& h, const std::string& word) {
  for (std::size_t i = 0; i < h.walls.size(); ++i)
    if (lower(h.walls[i].name).find(word) != std::string::npos) return static_cast<int>(i);
  return -1;
}

OrientationMoments moments_at(std::span<const double> s) {
  OrientationMoments m;
  m.n = s[kN];
  m.c2 = s[kC2];
  m.s2 = s[kS2];
  for (int i = 0; i < 6; ++i) m.uu[i] = s[kUU + i];
  return m;
}

double sign_of(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

}  // namespace

std::string to_string(DerivativeMethod m) {
  switch (m) {
    case DerivativeMethod::kInSlice: return "inslice";
    case DerivativeMethod::kCentral: return "central";
    case DerivativeMethod::kSpline: return "spline";
  }
  return "inslice";
}

DerivativeMethod derivative_method_from_string(const std::string& s) {
  if (s == "inslice") return DerivativeMethod::kInSlice;
  if (s == "central") return DerivativeMethod::kCentral;
  if (s == "spline") return DerivativeMethod::kSpline;
  throw UsageError("unknown derivative '" + s + "' (expected inslice, central or spline)");
}

bool AnalysisOptions::IsValid(std::string* why) const {
  auto bad = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(slice > 0.0) || !std::isfinite(slice)) return bad("--slice must be a positive thickness");
  if (!(bulk >= 0.0) || !std::isfinite(bulk)) return bad("--bulk must be >= 0");
  if (!(strain_kinematic >= 0.0)) return bad("--strain-kinematic must be >= 0");
  if (!(strain_orientation >= 0.0)) return bad("--strain-orientation must be >= 0");
  if (!(auto_window_strain >= 0.0)) return bad("the automatic window strain must be >= 0");
  if (theta_bins < 2 || theta_bins % 2 != 0) return bad("theta bins must be an even number >= 2 (mirror symmetry)");
  if (!(transverse_bin > 0.0)) return bad("the transverse bin must be positive");
  if (!(min_bodies >= 0.0)) return bad("min_bodies must be >= 0");
  if (min_blocks < 2) return bad("at least 2 blocks are needed for an error");
  if (!std::isnan(shear_start) && !std::isfinite(shear_start)) return bad("--shear-start must be finite");
  if (!std::isnan(window_start) && !std::isfinite(window_start)) return bad("--window-start must be finite");
  return true;
}

CaseAnalysis::CaseAnalysis(const schema::TrajectoryHeader& header, std::span<const double> times, AnalysisOptions o)
    : header_(&header), options_(std::move(o)) {
  std::string why;
  if (!options_.IsValid(&why)) throw UsageError(why);
  header.validate();
  if (times.empty()) throw DataError("trajectory has no frames: nothing to analyse");
  if (header.bodies() == 0) throw DataError("trajectory has no bodies: nothing to analyse");
  CaseSetup& s = setup_;
  const auto& sc = header.scene;
  s.kind = sc.string("kind", "custom");
  s.t_end = times.back();
  // Shear start.
  if (!std::isnan(options_.shear_start)) {
    s.shear_start = options_.shear_start;
    s.shear_start_source = "option";
  } else if (sc.numbers.count("shear_start")) {
    s.shear_start = sc.numbers.at("shear_start");
    s.shear_start_source = "scene";
  } else {
    s.shear_start = times.front();
    s.shear_start_source = "first frame";
    s.notices.push_back("no shear start in the trajectory's scene: taking the first frame's time " +
                        std::to_string(times.front()) + " (use --shear-start)");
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
  // Window start: the option, or resolved at the first driven frame (resolve_window).
  if (!std::isnan(options_.window_start)) {
    s.window_start = options_.window_start;
    s.window_source = "option";
    window_resolved_ = true;
  } else {
    s.window_start = kNaN;
  }
  if (window_resolved_ && s.window_start > s.t_end) throw UsageError("the window starts after the last frame (t = " + std::to_string(s.t_end) + ")");
  theta_axis_ = UniformAxis(-90.0, 180.0 / static_cast<double>(options_.theta_bins), options_.theta_bins);
  bodies_ = header.bodies();
}

void CaseAnalysis::reset() {
  slices_ready_ = false;
  if (std::isnan(options_.window_start)) window_resolved_ = false;
  series_.reset();
  transverse_.clear();
  transient_ = Transient{};
  drive_vx_sum_ = 0.0;
  drive_vx_frames_ = 0;
}

double CaseAnalysis::reference_z(const schema::Frame& f) const {
  if (setup_.bottom_wall >= 0) return f.walls[static_cast<std::size_t>(setup_.bottom_wall)].position[2];
  return header_->origin[2];
}

void CaseAnalysis::resolve_window(const schema::Frame& f) {
  CaseSetup& s = setup_;
  const double z0 = reference_z(f);
  double height = kNaN;
  if (s.top_wall >= 0) {
    height = f.walls[static_cast<std::size_t>(s.top_wall)].position[2] - z0;
  } else {
    double zmax = -1e300;
    for (std::size_t i = 0; i < f.bodies(); ++i) zmax = std::max(zmax, f.position[3 * i + 2]);
    height = zmax - z0 + 0.5;
  }
  double V = kNaN;
  if (s.drive_wall >= 0) V = f.walls[static_cast<std::size_t>(s.drive_wall)].velocity[0];
  if (!(std::abs(V) > 0.0)) V = header_->scene.number("v_tilde", kNaN);
  const double t_mid = s.shear_start + 0.5 * (s.t_end - s.shear_start);
  const double t_strain = std::abs(V) > 0.0 && height > 0.0 ? s.shear_start + options_.auto_window_strain * height / std::abs(V) : kNaN;
  if (std::isfinite(t_strain) && t_strain <= t_mid) {
    s.window_start = t_strain;
    s.window_source = "auto (global strain " + std::to_string(options_.auto_window_strain) + ")";
  } else {
    s.window_start = t_mid;
    s.window_source = "auto (midpoint of the driven run: the global strain " +
                      std::to_string(options_.auto_window_strain) + " is reached later or never)";
  }
  window_resolved_ = true;
}

void CaseAnalysis::start_slices(const schema::Frame& f) {
  const double z0 = reference_z(f);
  double height;
  if (setup_.top_wall >= 0) {
    height = f.walls[static_cast<std::size_t>(setup_.top_wall)].position[2] - z0;
  } else {
    double zmax = -1e300;
    for (std::size_t i = 0; i < f.bodies(); ++i) zmax = std::max(zmax, f.position[3 * i + 2]);
    height = zmax - z0 + 1.0;
  }
  const std::size_t n = static_cast<std::size_t>(std::max(1.0, std::ceil(height / options_.slice - 1e-9)));
  slices_ = UniformAxis(0.0, options_.slice, n);
  slice_width_ = kFields + 2 * options_.theta_bins;
  series_ = BlockSeries(kHead + n * slice_width_);
  if (!std::isfinite(setup_.ly)) setup_.ly = f.box_edges[1];
  if (!std::isfinite(setup_.lx)) setup_.lx = f.box_edges[0];
  const std::size_t ny = static_cast<std::size_t>(std::max(1.0, std::ceil(setup_.ly / options_.transverse_bin - 1e-9)));
  y_axis_ = UniformAxis(header_->origin[1], setup_.ly / static_cast<double>(ny), ny);
  transverse_.assign(n * ny * 3, 0.0);
  // The drive: when the scene did not say, the wall moving fastest along x.
  if (lower(header_->scene.string("drive", "")).empty() && setup_.bottom_wall >= 0 && setup_.top_wall >= 0) {
    const double vb = std::abs(f.walls[static_cast<std::size_t>(setup_.bottom_wall)].velocity[0]);
    const double vt = std::abs(f.walls[static_cast<std::size_t>(setup_.top_wall)].velocity[0]);
    setup_.bottom_drive = vb >= vt;
    setup_.drive_wall = setup_.bottom_drive ? setup_.bottom_wall : setup_.top_wall;
  }
  slices_ready_ = true;
}

void CaseAnalysis::accumulate(const schema::Frame& f) {
  const auto& h = *header_;
  if (f.bodies() != h.bodies()) throw DataError("frame at t = " + std::to_string(f.time) + " has a different body count");
  const bool driven = f.time >= setup_.shear_start - 1e-12 * std::max(1.0, std::abs(setup_.shear_start));
  if (driven && !window_resolved_) resolve_window(f);
  const bool in_window =
      window_resolved_ && f.time >= setup_.window_start - 1e-12 * std::max(1.0, std::abs(setup_.window_start));
  if (!in_window && !driven) return;
  if (in_window && !slices_ready_) start_slices(f);
  const double z0 = reference_z(f);
  const double ly = std::isfinite(setup_.ly) ? setup_.ly : f.box_edges[1];
  const double lx = std::isfinite(setup_.lx) ? setup_.lx : f.box_edges[0];
  const double y0 = h.origin[1];
  const bool filter = setup_.sidewalls && options_.bulk > 0.0;
  const double ylo = y0 + options_.bulk, yhi = y0 + ly - options_.bulk;
  std::span<double> rec;
  double phi_scale = 0.0;
  if (in_window) {
    rec = series_.begin_frame();
    rec[0] += 1.0;
    if (setup_.drive_wall >= 0) {
      const double vx = f.walls[static_cast<std::size_t>(setup_.drive_wall)].velocity[0];
      rec[1] += vx;
      drive_vx_sum_ += vx;
      ++drive_vx_frames_;
    }
    phi_scale = 1.0 / (lx * ly * slices_.width());
  }
  OrientationMoments all;
  double zmax = -1e300;
  const std::size_t ny = in_window ? y_axis_.bins() : 0;
  for (std::size_t i = 0; i < f.bodies(); ++i) {
    const double z = f.position[3 * i + 2] - z0;
    zmax = std::max(zmax, z);
    const double y = f.position[3 * i + 1];
    const bool bulk_ok = !filter || (y >= ylo && y <= yhi);
    const std::span<const double, 4> q(f.orientation.data() + 4 * i, 4);
    const std::array<double, 3> u = long_axis(q);
    if (bulk_ok) all.add(u);
    if (!in_window) continue;
    const geometry::ClumpTemplate& t = h.templates[static_cast<std::size_t>(h.species[i])];
    const double vx = f.velocity[3 * i], wy = f.angular_velocity[3 * i + 1];
    const long k = slices_.bin(z);
    // Solid fraction: the exact volume of the body in each slab it crosses.
    const auto [zlo, zhi] = clump_z_extent(t, z, u[2]);
    const long k0 = std::max(0L, slices_.bin(std::max(zlo, 0.0)));
    const long klast = static_cast<long>(slices_.bins()) - 1;
    long k1 = slices_.bin(zhi);
    if (k1 < 0) k1 = zhi >= slices_.hi() ? klast : -1;
    if (k1 >= 0 && zhi > 0.0 && zlo < slices_.hi()) {
      if (k0 == k1 && zlo >= slices_.edge(static_cast<std::size_t>(k0)) && zhi < slices_.edge(static_cast<std::size_t>(k0) + 1)) {
        rec[kHead + static_cast<std::size_t>(k0) * slice_width_ + kPhi] += t.volume * phi_scale;
      } else {
        double below = clump_volume_below(t, z, u[2], slices_.edge(static_cast<std::size_t>(k0)));
        for (long kk = k0; kk <= k1; ++kk) {
          const double next = clump_volume_below(t, z, u[2], slices_.edge(static_cast<std::size_t>(kk) + 1));
          rec[kHead + static_cast<std::size_t>(kk) * slice_width_ + kPhi] += (next - below) * phi_scale;
          below = next;
        }
      }
    }
    if (k < 0) continue;
    const std::size_t ks = static_cast<std::size_t>(k);
    // Transverse profiles: every body, binned in y (wrapped into the box when periodic).
    double yy = y;
    if (h.boundary[1] == schema::Boundary::kPeriodic) yy = y0 + std::fmod(std::fmod(y - y0, ly) + ly, ly);
    const long yb = y_axis_.bin(yy);
    if (yb >= 0) {
      double* tr = &transverse_[(ks * ny + static_cast<std::size_t>(yb)) * 3];
      tr[0] += 1.0;
      tr[1] += vx;
      tr[2] += wy;
    }
    if (!bulk_ok) continue;
    double* s = &rec[kHead + ks * slice_width_];
    s[kN] += 1.0;
    s[kZ] += z;
    s[kZZ] += z * z;
    s[kV] += vx;
    s[kVV] += vx * vx;
    s[kZV] += z * vx;
    s[kW] += wy;
    s[kWW] += wy * wy;
    OrientationMoments m;
    m.add(u);
    s[kC2] += m.c2;
    s[kS2] += m.s2;
    for (int j = 0; j < 6; ++j) s[kUU + j] += m.uu[j];
    const double th = theta_deg(u);
    const long tb = th >= theta_axis_.hi() ? static_cast<long>(theta_axis_.bins()) - 1 : theta_axis_.bin(th);
    if (tb >= 0) {
      s[kFields + 2 * static_cast<std::size_t>(tb)] += 1.0;
      s[kFields + 2 * static_cast<std::size_t>(tb) + 1] += wy;
    }
  }
  if (driven) {
    transient_.time.push_back(f.time);
    double height = zmax + 0.5;
    if (setup_.top_wall >= 0) height = f.walls[static_cast<std::size_t>(setup_.top_wall)].position[2] - z0;
    transient_.height.push_back(height);
    transient_.S_planar.push_back(all.S_planar());
    transient_.S_director3d.push_back(all.S_director3d());
    transient_.S_qtensor.push_back(all.S_qtensor());
    transient_.S.push_back(all.S(options_.order));
  }
}

CaseResult CaseAnalysis::reduce() const {
  if (!slices_ready_ || series_.frames() == 0)
    throw DataError("no frame in the averaging window (window start " + std::to_string(setup_.window_start) + ")");
  CaseResult R;
  R.options = options_;
  R.setup = setup_;
  CaseSetup& S = R.setup;
  const std::size_t n = slices_.bins(), W = slice_width_, nb = options_.theta_bins;
  const std::vector<double> total = series_.total();
  const double frames = total[0];
  auto slice = [&](std::span<const double> sums, std::size_t k) { return sums.subspan(kHead + k * W, W); };
  // Drive velocity: measured on the driving wall, else the scene's v_tilde.
  if (drive_vx_frames_ > 0 && std::abs(drive_vx_sum_) > 0.0) {
    S.drive_velocity = drive_vx_sum_ / static_cast<double>(drive_vx_frames_);
    S.drive_velocity_source = "driving wall";
  } else if (header_->scene.numbers.count("v_tilde")) {
    S.drive_velocity = header_->scene.numbers.at("v_tilde");
    S.drive_velocity_source = "scene v_tilde";
  } else {
    S.drive_velocity_source = "unknown";
    S.notices.push_back("no driving wall velocity: slip velocity and global strain are undefined");
  }
  Profiles& P = R.profiles;
  P.z = slices_.centres();
  std::vector<int> usable(n, 0);
  P.n.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    P.n[k] = slice(total, k)[kN] / frames;
    usable[k] = P.n[k] >= std::max(options_.min_bodies, 1e-300) && slice(total, k)[kN] >= 2.0;
  }
  // Pooled theta_bar per slice (unmirrored), the reference of the block estimates' unwrapping.
  std::vector<double> tb_pooled(n);
  for (std::size_t k = 0; k < n; ++k) tb_pooled[k] = moments_at(slice(total, k)).theta_bar_deg();
  // Basic per-slice estimates: v, slope, omega, phi, S x3, theta_bar, z_mean.
  constexpr std::size_t kQ = 9;
  const Estimator basic = [&](std::span<const double> sums) {
    std::vector<double> out(n * kQ, kNaN);
    const double fr = sums[0];
    for (std::size_t k = 0; k < n; ++k) {
      const auto s = slice(sums, k);
      double* o = &out[k * kQ];
      o[3] = fr > 0 ? s[kPhi] / fr : kNaN;
      if (!usable[k] || s[kN] <= 0) continue;
      o[0] = s[kV] / s[kN];
      o[1] = least_squares_slope(s[kN], s[kZ], s[kV], s[kZZ], s[kZV]);
      o[2] = s[kW] / s[kN];
      const OrientationMoments m = moments_at(s);
      o[4] = m.S_planar();
      o[5] = m.S_director3d();
      o[6] = m.S_qtensor();
      o[7] = tb_pooled[k] + fold_axial_deg(m.theta_bar_deg() - tb_pooled[k]);
      o[8] = s[kZ] / s[kN];
    }
    return out;
  };
  const auto B = block_estimate(series_, basic, options_.min_blocks);
  {
    std::size_t capped = 0, finite = 0, longest = 1;
    for (const auto& b : B) {
      if (!std::isfinite(b.value)) continue;
      ++finite;
      capped += b.capped ? 1 : 0;
      longest = std::max(longest, b.block_length);
    }
    S.blocks_capped = capped;
    if (capped > 0)
      S.notices.push_back(std::to_string(capped) + " of " + std::to_string(finite) +
                          " profile values have a correlation time longer than the window allows (" +
                          std::to_string(series_.frames()) + " frames, at least " + std::to_string(options_.min_blocks) +
                          " blocks): their blocks are shorter than 6 tau_int and the errors may be underestimated");
  }
  auto val = [&](std::size_t k, std::size_t q) { return B[k * kQ + q].value; };
  auto err = [&](std::size_t k, std::size_t q) { return B[k * kQ + q].error; };
  for (std::size_t k = 0; k < n; ++k) {
    P.z_mean.push_back(val(k, 8));
    P.v.push_back(val(k, 0));
    P.v_err.push_back(err(k, 0));
    P.dvdz_inslice.push_back(val(k, 1));
    P.dvdz_inslice_err.push_back(err(k, 1));
    P.omega_y.push_back(val(k, 2));
    P.omega_err.push_back(err(k, 2));
    P.phi.push_back(val(k, 3));
    P.phi_err.push_back(err(k, 3));
    P.S_planar.push_back(val(k, 4));
    P.S_planar_err.push_back(err(k, 4));
    P.S_director3d.push_back(val(k, 5));
    P.S_director3d_err.push_back(err(k, 5));
    P.S_qtensor.push_back(val(k, 6));
    P.S_qtensor_err.push_back(err(k, 6));
    P.theta_bar.push_back(val(k, 7));
    P.theta_bar_err.push_back(err(k, 7));
  }
  // Central differences of the slice means over the slices' mean heights.
  const Estimator central = [&](std::span<const double> sums) {
    std::vector<double> zm(n, kNaN), vm(n, kNaN);
    for (std::size_t k = 0; k < n; ++k) {
      const auto s = slice(sums, k);
      if (usable[k] && s[kN] > 0) {
        zm[k] = s[kZ] / s[kN];
        vm[k] = s[kV] / s[kN];
      }
    }
    return central_differences(zm, vm);
  };
  const auto C = block_estimate(series_, central, options_.min_blocks);
  for (const auto& c : C) {
    P.dvdz_central.push_back(c.value);
    P.dvdz_central_err.push_back(c.error);
  }
  // Smoothing spline with lambda fixed by the pooled fit (weights 1/v_err^2).
  P.dvdz_spline.assign(n, kNaN);
  P.dvdz_spline_err.assign(n, kNaN);
  {
    std::vector<double> w(n, kNaN);
    std::vector<double> good_err;
    for (std::size_t k = 0; k < n; ++k)
      if (usable[k] && P.v_err[k] > 0.0 && std::isfinite(P.v_err[k])) good_err.push_back(P.v_err[k]);
    std::sort(good_err.begin(), good_err.end());
    const double fallback = good_err.empty() ? 1.0 : good_err[good_err.size() / 2];
    std::size_t points = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!usable[k] || !std::isfinite(P.v[k])) continue;
      const double e = P.v_err[k] > 0.0 && std::isfinite(P.v_err[k]) ? P.v_err[k] : fallback;
      w[k] = 1.0 / (e * e);
      ++points;
    }
    if (points >= 3) {
      const SmoothingSpline pooled(P.z_mean, P.v, w);
      const double lambda = pooled.lambda();
      const Estimator spline = [&](std::span<const double> sums) {
        std::vector<double> zm(n, kNaN), vm(n, kNaN), out(n, kNaN);
        for (std::size_t k = 0; k < n; ++k) {
          const auto s = slice(sums, k);
          if (usable[k] && s[kN] > 0) {
            zm[k] = s[kZ] / s[kN];
            vm[k] = s[kV] / s[kN];
          }
        }
        // x must increase: slice mean heights do, slices being disjoint.
        std::size_t pts = 0;
        for (std::size_t k = 0; k < n; ++k) pts += std::isfinite(vm[k]) && std::isfinite(w[k]);
        if (pts < 3) return out;
        const SmoothingSpline sp(zm, vm, w, lambda);
        for (std::size_t k = 0; k < n; ++k)
          if (std::isfinite(vm[k]) && std::isfinite(w[k])) out[k] = sp.derivative(zm[k]);
        return out;
      };
      const auto Sp = block_estimate(series_, spline, options_.min_blocks);
      for (std::size_t k = 0; k < n; ++k) {
        P.dvdz_spline[k] = Sp[k].value;
        P.dvdz_spline_err[k] = Sp[k].error;
      }
    } else {
      S.notices.push_back("fewer than 3 usable slices: no spline derivative");
    }
  }
  const auto& chosen = options_.derivative == DerivativeMethod::kInSlice ? P.dvdz_inslice
                       : options_.derivative == DerivativeMethod::kCentral ? P.dvdz_central
                                                                           : P.dvdz_spline;
  const auto& chosen_err = options_.derivative == DerivativeMethod::kInSlice ? P.dvdz_inslice_err
                           : options_.derivative == DerivativeMethod::kCentral ? P.dvdz_central_err
                                                                               : P.dvdz_spline_err;
  P.dvdz = chosen;
  P.dvdz_err = chosen_err;
  const double dt_strain = std::max(0.0, S.window_start - S.shear_start);
  std::vector<double> mirror(n, 1.0);  // -1 where dv_x/dz > 0
  for (std::size_t k = 0; k < n; ++k) {
    const double g = P.dvdz[k];
    P.gdot.push_back(std::abs(g));
    P.gdot_err.push_back(P.dvdz_err[k]);
    P.omega_paper.push_back(-P.omega_y[k] * sign_of(g));
    P.strain.push_back(std::abs(g) * dt_strain);
    const bool data = usable[k] && std::isfinite(g);
    P.kinematic_ok.push_back(data && P.strain[k] >= options_.strain_kinematic);
    P.orientation_ok.push_back(data && P.strain[k] >= options_.strain_orientation);
    if (g > 0) mirror[k] = -1.0;
    P.theta_bar[k] *= mirror[k];
    const double* sv[] = {&P.S_planar[k], &P.S_director3d[k], &P.S_qtensor[k]};
    const double* se[] = {&P.S_planar_err[k], &P.S_director3d_err[k], &P.S_qtensor_err[k]};
    const int oi = static_cast<int>(options_.order);
    P.talbot_rate.push_back(talbot_mean_rate(S.aspect_ratio, (4.0 * P.S_planar[k] - 1.0) / 3.0, P.theta_bar[k]));
    P.S.push_back(*sv[oi]);
    P.S_err.push_back(*se[oi]);
  }
  // Global orientation: the orientation_ok slices, mirrored, under one director.
  GlobalResult& G = R.global;
  auto pooled_moments = [&](std::span<const double> sums) {
    OrientationMoments m;
    for (std::size_t k = 0; k < n; ++k) {
      if (!P.orientation_ok[k]) continue;
      const OrientationMoments mk = moments_at(slice(sums, k));
      m.merge(mirror[k] < 0 ? mk.mirrored() : mk);
    }
    return m;
  };
  const double tb_global = pooled_moments(total).theta_bar_deg();
  const Estimator glob = [&](std::span<const double> sums) {
    const OrientationMoments m = pooled_moments(sums);
    return std::vector<double>{m.S_planar(), m.S_director3d(), m.S_qtensor(),
                               tb_global + fold_axial_deg(m.theta_bar_deg() - tb_global), m.s2d()};
  };
  const auto Gb = block_estimate(series_, glob, options_.min_blocks);
  G.S_planar = Gb[0].value;
  G.S_planar_err = Gb[0].error;
  G.S_director3d = Gb[1].value;
  G.S_director3d_err = Gb[1].error;
  G.S_qtensor = Gb[2].value;
  G.S_qtensor_err = Gb[2].error;
  G.theta_bar = Gb[3].value;
  G.theta_bar_err = Gb[3].error;
  G.s2d = Gb[4].value;
  G.S = Gb[static_cast<std::size_t>(options_.order)].value;
  G.S_err = Gb[static_cast<std::size_t>(options_.order)].error;
  G.aspect_ratio = S.aspect_ratio;
  G.jeffery_orbit_average = jeffery_orbit_average(S.aspect_ratio);
  G.talbot_rate = talbot_mean_rate(S.aspect_ratio, G.s2d, G.theta_bar);
  G.window_frames = static_cast<std::size_t>(frames);
  G.bodies = bodies_;
  for (std::size_t k = 0; k < n; ++k) {
    G.kinematic_slices += P.kinematic_ok[k] ? 1 : 0;
    G.orientation_slices += P.orientation_ok[k] ? 1 : 0;
  }
  if (G.orientation_slices == 0)
    S.notices.push_back("no slice reached the orientation strain threshold: global S, pdf(theta) and omega_theta are empty");
  // pdf(theta) and omega_theta over the orientation_ok slices.
  OrientationResult& O = R.orientation;
  O.theta_edges = theta_axis_.edges();
  O.theta_centres = theta_axis_.centres();
  const double bin_w = theta_axis_.width();
  const Estimator hist = [&](std::span<const double> sums) {
    std::vector<double> cnt(nb, 0.0), wsum(nb, 0.0), out(2 * nb, kNaN);
    double tot = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!P.orientation_ok[k] || !(P.gdot[k] > 0.0)) continue;
      const auto s = slice(sums, k);
      for (std::size_t b = 0; b < nb; ++b) {
        const std::size_t mb = mirror[k] < 0 ? nb - 1 - b : b;
        const double c = s[kFields + 2 * b];
        cnt[mb] += c;
        // omega_paper / gdot = -omega_y sign(G) / |G| = -omega_y / G
        wsum[mb] += -s[kFields + 2 * b + 1] / P.dvdz[k];
        tot += c;
      }
    }
    for (std::size_t b = 0; b < nb; ++b) {
      out[b] = tot > 0 ? cnt[b] / (tot * bin_w) : kNaN;
      out[nb + b] = cnt[b] > 0 ? wsum[b] / cnt[b] : kNaN;
    }
    return out;
  };
  const auto H = block_estimate(series_, hist, options_.min_blocks);
  for (std::size_t b = 0; b < nb; ++b) {
    O.pdf.push_back(H[b].value);
    O.pdf_err.push_back(H[b].error);
    O.omega_theta.push_back(H[nb + b].value);
    O.omega_theta_err.push_back(H[nb + b].error);
    O.jeffery.push_back(jeffery_rate(S.aspect_ratio, O.theta_centres[b]));
    double c = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (P.orientation_ok[k] && P.gdot[k] > 0.0) c += slice(total, k)[kFields + 2 * (mirror[k] < 0 ? nb - 1 - b : b)];
    O.counts.push_back(c);
  }
  // k: omega_paper = -k gdot over the kinematic_ok slices.
  {
    double swg = 0, sgg = 0, sww = 0, m = 0;
    bool weighted = true;
    for (std::size_t k = 0; k < n; ++k)
      if (P.kinematic_ok[k] && !(P.omega_err[k] > 0.0 && std::isfinite(P.omega_err[k]))) weighted = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (!P.kinematic_ok[k] || !std::isfinite(P.omega_paper[k])) continue;
      const double w = weighted ? 1.0 / (P.omega_err[k] * P.omega_err[k]) : 1.0;
      swg += w * P.omega_paper[k] * P.gdot[k];
      sgg += w * P.gdot[k] * P.gdot[k];
      sww += w * P.omega_paper[k] * P.omega_paper[k];
      m += 1;
    }
    if (m >= 1 && sgg > 0) {
      G.k = -swg / sgg;
      const double chi2 = std::max(0.0, sww - swg * swg / sgg);
      G.k_chi2_dof = m > 1 ? chi2 / (m - 1) : kNaN;
      const double base = weighted ? std::sqrt(1.0 / sgg) : (m > 1 ? std::sqrt(chi2 / (m - 1) / sgg) : kNaN);
      G.k_err = weighted && m > 1 ? base * std::max(1.0, std::sqrt(G.k_chi2_dof)) : base;
    } else {
      G.k = G.k_err = G.k_chi2_dof = kNaN;
      S.notices.push_back("no kinematic_ok slice: k is undefined");
    }
  }
  // Zones.
  R.zones = find_zones(P.z, slices_.width(), P.v, P.v_err, usable, S.drive_velocity, S.bottom_drive, options_.zones);
  P.zone = R.zones.zone;
  P.dvdz_creep = R.zones.dvdz_creep;
  P.v_rescaled = R.zones.v_rescaled;
  // Transverse profiles per zone.
  const std::size_t ny = y_axis_.bins();
  for (int zone : {0, 1}) {
    TransverseProfile T;
    T.zone = zone == 0 ? "shear" : "creep";
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) any = any || P.zone[k] == zone;
    if (!any) continue;
    T.y = y_axis_.centres();
    double tn = 0, tv = 0, tw = 0;
    for (std::size_t b = 0; b < ny; ++b) {
      double cn = 0, cv = 0, cw = 0;
      for (std::size_t k = 0; k < n; ++k) {
        if (P.zone[k] != zone) continue;
        const double* tr = &transverse_[(k * ny + b) * 3];
        cn += tr[0];
        cv += tr[1];
        cw += tr[2];
      }
      T.n.push_back(cn / frames);
      T.v.push_back(cn > 0 ? cv / cn : kNaN);
      T.omega_y.push_back(cn > 0 ? cw / cn : kNaN);
      tn += cn;
      tv += cv;
      tw += cw;
    }
    const double vm = tn > 0 ? tv / tn : kNaN, wm = tn > 0 ? tw / tn : kNaN;
    for (std::size_t b = 0; b < ny; ++b) {
      T.v_rescaled.push_back(T.v[b] / vm);
      T.omega_rescaled.push_back(T.omega_y[b] / wm);
    }
    R.transverse.push_back(std::move(T));
  }
  // Transient: global strain and the minimum local strain.
  R.transient = transient_;
  double gmin = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k)
    if (usable[k] && std::isfinite(P.gdot[k])) gmin = std::min(gmin, P.gdot[k]);
  if (!std::isfinite(gmin)) gmin = kNaN;
  for (std::size_t i = 0; i < R.transient.time.size(); ++i) {
    const double dt = R.transient.time[i] - S.shear_start;
    R.transient.gamma_g.push_back(std::abs(S.drive_velocity) * dt / R.transient.height[i]);
    R.transient.gamma_min.push_back(gmin * dt);
  }
  return R;
}

CaseResult analyze_trajectory(const schema::TrajectoryReader& reader, const AnalysisOptions& options) {
  CaseAnalysis a(reader.header(), reader.times(), options);
  reader.for_each(0, reader.frames(), [&](const schema::Frame& f) { a.accumulate(f); });
  return a.reduce();
}

}  // namespace rodflow::analysis
