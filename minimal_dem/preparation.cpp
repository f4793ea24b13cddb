// Preset scenes: walls, insertion, and the stage schedule (see preparation.h).
#include "minimal_dem/preparation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "minimal_dem/setup.h"
#include "rodflow/common/error.h"
#include "rodflow/geometry/clump_template.h"

namespace rodflow::dem {
namespace {

constexpr double kPi = geometry::kPi;
constexpr double kTopGap = 1.2;   // top wall placed this far above the highest grain sphere centre
constexpr double kParkGap = 4.0;  // the parked top wall above the insertion lattice

Vec3 slope_gravity(double psi_deg) {
  const double psi = psi_deg * kPi / 180.0;
  return {std::sin(psi), 0, -std::cos(psi)};
}

// Interleaves the bits of three lattice indices (21 bits each): the Z-order (Morton) key.
std::uint64_t morton_key(std::int64_t x, std::int64_t y, std::int64_t z) {
  auto spread = [](std::uint64_t v) {
    std::uint64_t r = 0;
    for (int bit = 0; bit < 21; ++bit) r |= ((v >> bit) & 1u) << (3 * bit);
    return r;
  };
  return spread(static_cast<std::uint64_t>(x)) | spread(static_cast<std::uint64_t>(y)) << 1 |
         spread(static_cast<std::uint64_t>(z)) << 2;
}

}  // namespace

Setup preset_setup(const scene::Scene& s) {
  if (s.kind == scene::Kind::kCustom) return custom_setup(s);
  Setup setup;
  apply_common(s, setup);
  const double lx = s.lx, ly = s.ly;
  setup.domain.lo = {0, 0, -1};
  setup.domain.hi = {lx, ly, 1};  // z is open: only the x, y extents matter
  setup.domain.periodic = {true, s.periodic_y(), false};
  setup.templates.push_back(geometry::make_clump_template(s.aspect_ratio, s.spheres_per_clump));
  const auto& t = setup.templates[0];
  if (s.kind == scene::Kind::kSsh) setup.gravity = s.gravity ? Vec3{0, 0, -1} : Vec3{};  // settle flat first
  // Without gravity (a pressure-loaded top wall) the grains deposit under gravity; g is switched
  // off when the drive starts (as the LIGGGHTS deck does).
  if (s.pressure_loaded() && !s.gravity) setup.gravity = {0, 0, -1};

  // Bottom bumpy wall, sphere centres at z = 0.
  BumpyWallSpec bottom;
  bottom.name = "bottom";
  bottom.spheres = bump_lattice(lx, ly, 0.0, s.periodic_y());
  bottom.mu = s.mu_p;
  setup.bumpy.push_back(bottom);
  if (s.has_sidewalls()) {
    setup.planes.push_back({"side_lo", {0, 0, 0}, {0, 1, 0}, s.mu_w});
    setup.planes.push_back({"side_hi", {0, ly, 0}, {0, -1, 0}, s.mu_w});
  }

  // Insertion lattice: cells of (extent + gap); aligned clumps (ssh) only need the length in x.
  const double pmax = 1.0 + s.polydispersity;
  const double length = (t.aspect_ratio * t.diameter) * pmax, width = t.diameter * pmax, gap = 0.05;
  const bool aligned = s.initial_alignment == scene::Alignment::kAligned;
  const double cx = length + gap, cyz = aligned ? width + gap : length + gap;
  const double y_lo = s.has_sidewalls() ? 0.0 : 0.0, y_span = ly;
  const int nx = std::max(1, static_cast<int>(std::floor(lx / cx)));
  const int ny = std::max(1, static_cast<int>(std::floor((y_span - (s.has_sidewalls() ? gap : 0)) / cyz)));
  const double sx = lx / nx, sy = (y_span - (s.has_sidewalls() ? gap : 0)) / ny;
  const std::int64_t per_layer = static_cast<std::int64_t>(nx) * ny;
  std::mt19937_64 rng(static_cast<std::uint64_t>(s.seed));
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  const double z0 = 0.5 + 0.5 * cyz + 0.2;  // above the bumps (their tops are at z = 0.5)
  std::vector<std::uint64_t> lattice_key;
  for (std::int64_t i = 0; i < s.n_particles; ++i) {
    const std::int64_t layer = i / per_layer, k = i % per_layer;
    const int ix = static_cast<int>(k % nx), iy = static_cast<int>(k / nx);
    BodySpec b;
    b.species = 0;
    b.scale = s.polydispersity > 0 ? 1.0 + s.polydispersity * (2 * u(rng) - 1) : 1.0;
    // jitter inside the cell by what the cell leaves free
    const double fx = 0.5 * (sx - length), fy = 0.5 * (sy - (aligned ? width : length)), fz = 0.5 * gap;
    b.position = {(ix + 0.5) * sx + fx * (2 * u(rng) - 1), y_lo + 0.5 * (y_span - ny * sy) + (iy + 0.5) * sy + fy * (2 * u(rng) - 1),
                  z0 + layer * cyz + fz * (2 * u(rng) - 1)};
    if (aligned) {
      b.axis = {1, 0, 0};
    } else {
      Vec3 a{g(rng), g(rng), g(rng)};
      b.axis = (1.0 / norm(a)) * a;
    }
    b.velocity = {0, 0, -0.5};
    setup.bodies.push_back(b);
    lattice_key.push_back(morton_key(ix, iy, layer));
  }
  // Bodies in Z order of their lattice cells rather than layer by layer: neighbours in the
  // deposit are near each other in memory (a long cell's layer holds hundreds of bodies), which
  // keeps the pair loop's reads local for large beds. The positions do not change.
  std::vector<std::size_t> order(setup.bodies.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lattice_key[a] < lattice_key[b]; });
  std::vector<BodySpec> sorted;
  sorted.reserve(order.size());
  for (std::size_t k : order) sorted.push_back(setup.bodies[k]);
  setup.bodies.swap(sorted);
  const double z_top_lattice = z0 + (s.n_particles > 0 ? (s.n_particles - 1) / per_layer : 0) * cyz + 0.5 * cyz;
  if (s.has_top_wall()) {
    BumpyWallSpec top;
    top.name = "top";
    top.spheres = bump_lattice(lx, ly, z_top_lattice + kParkGap, s.periodic_y());
    top.mu = s.mu_p;
    top.mass = s.m_tilde * s.n_particles * t.mass;  // M_w = m_tilde M_g (monodisperse M_g)
    if (s.polydispersity > 0) {
      double mg = 0;
      for (const auto& b : setup.bodies) mg += t.mass * b.scale * b.scale * b.scale;
      top.mass = s.m_tilde * mg;
    }
    if (s.pressure_loaded()) top.load = scene::top_wall_load_force(s);  // P Lx Ly in place of M_w g
    setup.bumpy.push_back(top);
  }
  return setup;
}

Run::Run(const scene::Scene& s) : scene_(s) {
  if (!(s.dt > 0)) throw UsageError("minimal_dem: the scene is not resolved ([run] dt = 0)");
  system_ = std::make_unique<System>(preset_setup(s));
  const double dt = s.dt;
  auto steps = [&](double t) { return static_cast<std::int64_t>(std::llround(t / dt)); };
  const std::int64_t settle = steps(s.settle_time);
  if (s.kind == scene::Kind::kCustom) {
    total_steps_ = steps(s.settle_time + s.run_time);
    shear_start_ = s.settle_time;
    stage_ = "run";
    for (std::size_t p = 0; p < system_->planes(); ++p) walls_.push_back({system_->plane_name(p), false, p});
    return;
  }
  stage_ = "settle";
  walls_.push_back({"bottom", true, 0});
  if (s.has_top_wall()) {
    top_ = 1;
    walls_.push_back({"top", true, 1});
  }
  if (s.has_sidewalls()) {
    walls_.push_back({"side_lo", false, 0});
    walls_.push_back({"side_hi", false, 1});
  }
  if (s.kind == scene::Kind::kSsh) {
    const std::int64_t prep = steps(s.prep_time);
    changes_.push_back({settle, "prep", 1});
    changes_.push_back({settle + prep, "drive", 2});
    total_steps_ = settle + prep + steps(s.run_time);
    shear_start_ = (settle + prep) * dt;
  } else {
    changes_.push_back({settle, "drive", 0});
    total_steps_ = settle + steps(s.run_time);
    shear_start_ = settle * dt;
  }
  while (next_ < changes_.size() && changes_[next_].step == 0) apply(changes_[next_++]);
}

const std::string& Run::stage() const { return stage_; }

void Run::apply(const Change& c) {
  System& sys = *system_;
  if (settle_ke_ < 0 && c.what != 2) settle_ke_ = sys.kinetic_energy() + sys.rotational_energy();
  stage_ = c.stage;
  const double V = scene_.v_tilde;
  switch (c.what) {
    case 0: {
      if (top_ >= 0) {
        // Highest grain sphere centre.
        double zmax = -1e300;
        const auto& setup = sys.setup();
        for (std::size_t b = 0; b < sys.bodies(); ++b) {
          const auto& t = setup.templates[sys.species(b)];
          const double az = std::abs(body_x(sys.orientation()[b]).z);
          zmax = std::max(zmax, sys.position()[b].z + t.offsets.back() * setup.bodies[b].scale * az);
        }
        const double z_now = sys.bumpy_report(top_).position.z;
        sys.shift_wall(top_, {0, 0, zmax + kTopGap - z_now});
        const Vec3 v_top = scene_.kind == scene::Kind::kSs ? Vec3{V, 0, 0} : Vec3{};
        sys.set_wall_motion(top_, WallMotion::kFreeZ, v_top);
      }
      if (scene_.kind == scene::Kind::kCs) sys.set_wall_motion(0, WallMotion::kPrescribed, {V, 0, 0});
      if (scene_.pressure_loaded() && !scene_.gravity) sys.set_gravity({});  // deposited under gravity
      break;
    }
    case 1:
      if (scene_.gravity) sys.set_gravity(slope_gravity(scene_.psi_prep_deg));
      break;
    case 2:
      if (scene_.gravity) sys.set_gravity(slope_gravity(scene_.psi_deg));
      break;
  }
}

void Run::advance(std::int64_t n) {
  System& sys = *system_;
  const std::int64_t end = sys.steps_done() + n;
  while (sys.steps_done() < end) {
    // Up to the next stage change, in one call (the engine's runs of steps share a parallel region).
    std::int64_t to = end;
    if (next_ < changes_.size() && changes_[next_].step > sys.steps_done()) to = std::min(to, changes_[next_].step);
    sys.run(to - sys.steps_done());
    while (next_ < changes_.size() && changes_[next_].step == sys.steps_done()) apply(changes_[next_++]);
  }
}

double Run::top_height() const {
  if (top_ >= 0) return system_->bumpy_report(top_).position.z;
  double z = 0;
  for (const Vec3& x : system_->position()) z = std::max(z, x.z);
  return z;
}

Run::State Run::state() const {
  State s;
  s.next_change = static_cast<std::int64_t>(next_);
  s.stage = stage_;
  s.settle_ke = settle_ke_;
  s.system = system_->state();
  return s;
}

void Run::restore(const State& s) {
  const std::int64_t step = s.system.step;
  const auto n = static_cast<std::int64_t>(changes_.size());
  const bool ok = s.next_change >= 0 && s.next_change <= n && step >= 0 && step <= total_steps_ &&
                  (s.next_change == 0 || changes_[s.next_change - 1].step <= step) &&
                  (s.next_change == n || changes_[s.next_change].step > step) &&
                  (s.next_change == 0 ? s.stage == stage_ : s.stage == changes_[s.next_change - 1].stage);
  if (!ok)
    throw DataError("minimal_dem: the run state to restore (step " + std::to_string(step) + ", stage '" + s.stage +
                    "') does not fit the schedule of this scene");
  system_->restore(s.system);
  next_ = static_cast<std::size_t>(s.next_change);
  stage_ = s.stage;
  settle_ke_ = s.settle_ke;
}

}  // namespace rodflow::dem
