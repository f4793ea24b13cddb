#include "rodflow/io/clump_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "rodflow/common/error.h"

namespace rodflow::io {
namespace {

using Vec3 = std::array<double, 3>;

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

double min_image(double dx, double length) { return dx - length * std::nearbyint(dx / length); }

double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

// Atom id -> row of one frame, by sorting (used once per layout, not in the per-frame loop).
class SortedIndex {
 public:
  explicit SortedIndex(const DumpFrame& f) {
    pairs_.reserve(f.atoms());
    for (std::size_t r = 0; r < f.atoms(); ++r) pairs_.push_back({f.id[r], r});
    std::sort(pairs_.begin(), pairs_.end());
    for (std::size_t i = 1; i < pairs_.size(); ++i)
      if (pairs_[i].first == pairs_[i - 1].first)
        throw DataError(f.where(pairs_[i].second) + ": atom id " + std::to_string(pairs_[i].first) + " appears twice");
  }
  std::size_t row(std::int64_t id) const {
    auto it = std::lower_bound(pairs_.begin(), pairs_.end(), std::pair<std::int64_t, std::size_t>{id, 0});
    return it->second;  // callers only ask for ids of this frame
  }

 private:
  std::vector<std::pair<std::int64_t, std::size_t>> pairs_;
};

// Positions of a clump's spheres relative to each other, by minimum image on periodic axes
// with wrapped coordinates (a clump is shorter than half the box).
Vec3 near_image(const DumpFrame& f, std::size_t row, const Vec3& ref) {
  Vec3 p{f.x[3 * row], f.x[3 * row + 1], f.x[3 * row + 2]};
  for (int a = 0; a < 3; ++a)
    if (f.periodic(a) && !f.unwrapped[a]) p[a] = ref[a] + min_image(p[a] - ref[a], f.length(a));
  return p;
}

struct GrainAtom {
  std::int64_t key;  // mol, or the id itself
  std::int64_t id;
  std::size_t row;
};

void group_by_mol(const DumpFrame& f, std::vector<GrainAtom>& grains, int expected, ClumpLayout& layout) {
  std::sort(grains.begin(), grains.end(), [](const GrainAtom& a, const GrainAtom& b) {
    return a.key != b.key ? a.key < b.key : a.id < b.id;
  });
  // The expected count: the option / scene when given, else the most common count.
  std::map<std::size_t, std::size_t> histogram;
  for (std::size_t i = 0, j = 0; i < grains.size(); i = j) {
    for (j = i; j < grains.size() && grains[j].key == grains[i].key;) ++j;
    ++histogram[j - i];
  }
  std::size_t n = expected > 0 ? static_cast<std::size_t>(expected) : 0;
  if (n == 0) {
    std::size_t best = 0;
    for (auto [count, clumps] : histogram)
      if (clumps > best) best = clumps, n = count;
  }
  for (std::size_t i = 0, j = 0; i < grains.size(); i = j) {
    for (j = i; j < grains.size() && grains[j].key == grains[i].key;) ++j;
    if (j - i != n)
      throw DataError(f.where(grains[i].row) + ": clump mol " + std::to_string(grains[i].key) + " has " +
                      std::to_string(j - i) + " spheres, expected " + std::to_string(n) +
                      (expected > 0 ? " (from --spheres-per-clump or the scene)" : " (as most clumps)"));
    layout.body_id.push_back(grains[i].key);
    for (std::size_t k = i; k < j; ++k) layout.sphere_ids.push_back(grains[k].id);
  }
  layout.spheres_per_body = static_cast<int>(n);
  layout.membership = "mol column";
}

void group_by_consecutive_ids(const DumpFrame& f, std::vector<GrainAtom>& grains, int n, ClumpLayout& layout) {
  std::sort(grains.begin(), grains.end(), [](const GrainAtom& a, const GrainAtom& b) { return a.id < b.id; });
  if (grains.size() % static_cast<std::size_t>(n) != 0)
    throw DataError(f.file + ":" + std::to_string(f.atoms_line) + ": clump with the wrong sphere count: " +
                    std::to_string(grains.size()) + " grain atoms are not a multiple of " + std::to_string(n) +
                    " spheres per clump");
  for (std::size_t i = 0; i < grains.size(); i += n) {
    for (std::size_t k = i + 1; k < i + n; ++k)
      if (grains[k].id != grains[k - 1].id + 1)
        throw DataError(f.where(grains[k].row) + ": clump " + std::to_string(i / n + 1) + " would hold atoms " +
                        std::to_string(grains[k - 1].id) + " and " + std::to_string(grains[k].id) +
                        ", which are not consecutive ids (membership by " + std::to_string(n) +
                        " consecutive ids per clump)");
    layout.body_id.push_back(static_cast<std::int64_t>(i / n + 1));
    for (std::size_t k = i; k < i + n; ++k) layout.sphere_ids.push_back(grains[k].id);
  }
  layout.spheres_per_body = n;
  layout.membership = n == 1 ? "one sphere per body" : std::to_string(n) + " consecutive atom ids per clump";
}

double mean_z(const DumpFrame& f, const SortedIndex& index, const std::vector<std::int64_t>& ids) {
  double z = 0.0;
  for (auto id : ids) z += f.x[3 * index.row(id) + 2];
  return ids.empty() ? 0.0 : z / static_cast<double>(ids.size());
}

}  // namespace

bool ClumpOptions::IsValid(std::string* why) const {
  auto no = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (grain_types.empty()) return no("--grain-types: at least one grain type is needed");
  for (int t : wall_types)
    if (contains(grain_types, t)) return no("type " + std::to_string(t) + " is both a grain and a wall type");
  if (spheres_per_clump < 0) return no("--spheres-per-clump must be >= 0");
  if (!(rigidity_tolerance > 0.0)) return no("rigidity tolerance must be positive");
  return true;
}

ClumpLayout make_layout(const DumpFrame& f, const ClumpOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw UsageError(why);
  ClumpLayout layout;
  std::vector<GrainAtom> grains;
  std::map<int, std::vector<std::int64_t>> walls;
  for (std::size_t r = 0; r < f.atoms(); ++r) {
    const bool wall_mol = f.has_mol && f.mol[r] == -1;
    if (contains(options.grain_types, f.type[r]) && !wall_mol) {
      grains.push_back({f.has_mol ? f.mol[r] : f.id[r], f.id[r], r});
    } else if (options.wall_types.empty() || contains(options.wall_types, f.type[r])) {
      walls[f.type[r]].push_back(f.id[r]);
    } else {
      ++layout.ignored_atoms;
    }
  }
  if (grains.empty())
    throw DataError(f.file + ":" + std::to_string(f.atoms_line) + ": no grain atoms (types " +
                    [&] {
                      std::string s;
                      for (int t : options.grain_types) s += (s.empty() ? "" : ",") + std::to_string(t);
                      return s;
                    }() +
                    ") in the first frame");
  const SortedIndex index(f);
  if (f.has_mol)
    group_by_mol(f, grains, options.spheres_per_clump, layout);
  else
    group_by_consecutive_ids(f, grains, std::max(1, options.spheres_per_clump), layout);
  for (auto& [type, ids] : walls) {
    std::sort(ids.begin(), ids.end());
    layout.walls.push_back({type, "type" + std::to_string(type), ids});
  }
  if (layout.walls.size() == 2) {
    const bool first_low = mean_z(f, index, layout.walls[0].atom_ids) <= mean_z(f, index, layout.walls[1].atom_ids);
    layout.walls[first_low ? 0 : 1].name = "bottom";
    layout.walls[first_low ? 1 : 0].name = "top";
  }
  layout.atoms = layout.sphere_ids.size();
  for (const auto& w : layout.walls) layout.atoms += w.atom_ids.size();
  return layout;
}

double mean_sphere_spacing(const ClumpLayout& layout, const DumpFrame& f) {
  const int n = layout.spheres_per_body;
  if (n < 2) return 0.0;
  const SortedIndex index(f);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t b = 0; b < layout.bodies(); ++b) {
    const std::int64_t* ids = &layout.sphere_ids[b * n];
    const std::size_t r0 = index.row(ids[0]);
    Vec3 prev{f.x[3 * r0], f.x[3 * r0 + 1], f.x[3 * r0 + 2]};
    for (int k = 1; k < n; ++k) {
      const Vec3 p = near_image(f, index.row(ids[k]), prev);
      sum += norm({p[0] - prev[0], p[1] - prev[1], p[2] - prev[2]});
      ++count;
      prev = p;
    }
  }
  return sum / static_cast<double>(count);
}

std::vector<schema::WallInfo> describe_walls(const ClumpLayout& layout, const DumpFrame& f) {
  const SortedIndex index(f);
  std::vector<schema::WallInfo> out;
  for (const auto& w : layout.walls) {
    // Lattice spacing: median nearest-neighbour distance (minimum image) of up to 256 spheres.
    std::vector<double> nearest;
    const std::size_t probe = std::min<std::size_t>(w.atom_ids.size(), 256);
    for (std::size_t i = 0; i < probe && w.atom_ids.size() > 1; ++i) {
      const std::size_t ri = index.row(w.atom_ids[i]);
      const Vec3 pi{f.x[3 * ri], f.x[3 * ri + 1], f.x[3 * ri + 2]};
      double best = INFINITY;
      for (std::size_t j = 0; j < w.atom_ids.size(); ++j) {
        if (j == i) continue;
        const Vec3 pj = near_image(f, index.row(w.atom_ids[j]), pi);
        best = std::min(best, norm({pj[0] - pi[0], pj[1] - pi[1], pj[2] - pi[2]}));
      }
      nearest.push_back(best);
    }
    std::sort(nearest.begin(), nearest.end());
    const double spacing = nearest.empty() ? 0.0 : nearest[nearest.size() / 2];
    double diameter = 1.0;
    if (f.has_radius) {
      diameter = 0.0;
      for (auto id : w.atom_ids) diameter += 2.0 * f.radius[index.row(id)];
      diameter /= static_cast<double>(w.atom_ids.size());
    }
    schema::WallInfo info;
    info.name = w.name;
    info.kind = "bumpy";
    info.geometry = {spacing, diameter, static_cast<double>(w.atom_ids.size()), mean_z(f, index, w.atom_ids)};
    info.description = "LIGGGHTS wall spheres of type " + std::to_string(w.type) +
                       ": position and velocity = mean over its spheres (x unwrapped with ix when the dump has it), "
                       "force = sum of the fx fy fz column over its spheres (zero when absent)";
    out.push_back(std::move(info));
  }
  return out;
}

ClumpBuilder::ClumpBuilder(ClumpLayout layout, geometry::ClumpTemplate clump, ClumpOptions options)
    : layout_(std::move(layout)), template_(std::move(clump)), options_(std::move(options)) {
  if (template_.spheres != layout_.spheres_per_body)
    throw DataError("clump template has " + std::to_string(template_.spheres) + " spheres but the dump's clumps have " +
                    std::to_string(layout_.spheres_per_body));
  if (template_.spheres > 1) spacing_ = template_.offsets[1] - template_.offsets[0];
  std::int64_t lo = layout_.sphere_ids.front(), hi = lo;
  auto span = [&](const std::vector<std::int64_t>& ids) {
    for (auto id : ids) lo = std::min(lo, id), hi = std::max(hi, id);
  };
  span(layout_.sphere_ids);
  for (const auto& w : layout_.walls) span(w.atom_ids);
  const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1;
  if (range > 16 * static_cast<std::uint64_t>(layout_.atoms) + (1u << 20))
    throw DataError("atom ids span " + std::to_string(range) + " values for " + std::to_string(layout_.atoms) +
                    " atoms: too sparse for the importer's id index");
  min_id_ = lo;
  id_range_ = static_cast<std::size_t>(range);
  unwrapped_.assign(3 * layout_.bodies(), 0.0);
}

void ClumpBuilder::index_rows(const DumpFrame& f, std::vector<std::int32_t>& row_of) const {
  const std::size_t expected = layout_.atoms + layout_.ignored_atoms;
  if (f.atoms() != expected)
    throw DataError(f.file + ":" + std::to_string(f.line) + ": the frame of timestep " + std::to_string(f.step) + " has " +
                    std::to_string(f.atoms()) + " atoms, the first frame had " + std::to_string(expected) +
                    ": rodflow needs the same bodies in every frame");
  row_of.assign(id_range_, -1);
  const std::uint64_t range = row_of.size();
  for (std::size_t r = 0; r < f.atoms(); ++r) {
    const std::uint64_t k = static_cast<std::uint64_t>(f.id[r] - min_id_);
    if (k >= range) continue;  // an ignored atom
    if (row_of[k] >= 0)
      throw DataError(f.where(r) + ": atom id " + std::to_string(f.id[r]) + " appears twice in the frame");
    row_of[k] = static_cast<std::int32_t>(r);
  }
}

std::array<double, 3> ClumpBuilder::sphere_position(const DumpFrame& f, std::size_t row) const {
  Vec3 p{f.x[3 * row], f.x[3 * row + 1], f.x[3 * row + 2]};
  for (int a = 0; a < 3; ++a)
    if (f.has_image[a] && !f.unwrapped[a] && f.periodic(a)) p[a] += f.image[3 * row + a] * f.length(a);
  return p;
}

void ClumpBuilder::compute_body(const DumpFrame& f, std::size_t b, schema::Frame& out, FrameWork& work, double& ke,
                               double& re) const {
  const std::vector<std::int32_t>& row_of = work.row_of;
  const std::array<bool, 3>& track = work.track;
  const int n = layout_.spheres_per_body;
  const std::int64_t* ids = &layout_.sphere_ids[b * n];
  auto row = [&](int k) {
    const std::int32_t r = row_of[static_cast<std::size_t>(ids[k] - min_id_)];
    if (r < 0)
      throw DataError(f.file + ":" + std::to_string(f.line) + ": atom " + std::to_string(ids[k]) + " of clump " +
                      std::to_string(layout_.body_id[b]) + " is missing from the frame of timestep " +
                      std::to_string(f.step));
    return static_cast<std::size_t>(r);
  };
  const std::size_t r0 = row(0);
  const Vec3 first = sphere_position(f, r0);
  Vec3 sum = first, prev = first, vel{}, w{};
  if (f.has_velocity) vel = {f.v[3 * r0], f.v[3 * r0 + 1], f.v[3 * r0 + 2]};
  if (f.has_omega) w = {f.omega[3 * r0], f.omega[3 * r0 + 1], f.omega[3 * r0 + 2]};
  for (int k = 1; k < n; ++k) {
    const std::size_t r = row(k);
    Vec3 p = sphere_position(f, r);
    for (int a = 0; a < 3; ++a)
      if (track[a]) p[a] = first[a] + min_image(p[a] - first[a], f.length(a));
    const double gap = norm({p[0] - prev[0], p[1] - prev[1], p[2] - prev[2]});
    const double deviation = std::abs(gap - spacing_);
    work.worst_rigidity = std::max(work.worst_rigidity, deviation);
    if (deviation > options_.rigidity_tolerance)
      throw DataError(f.where(r) + ": clump " + std::to_string(layout_.body_id[b]) + " is not rigid: atoms " +
                      std::to_string(ids[k - 1]) + " and " + std::to_string(ids[k]) + " are " + fmt(gap) +
                      " apart, the template spacing is " + fmt(spacing_) + " (deviation " + fmt(deviation) +
                      " > tolerance " + fmt(options_.rigidity_tolerance) + "): wrong clump membership?");
    for (int a = 0; a < 3; ++a) {
      sum[a] += p[a];
      if (f.has_velocity) vel[a] += f.v[3 * r + a];
      if (f.has_omega) work.worst_omega = std::max(work.worst_omega, std::abs(f.omega[3 * r + a] - w[a]));
    }
    prev = p;
  }
  Vec3 u{1.0, 0.0, 0.0};
  if (n > 1) {
    const Vec3 d{prev[0] - first[0], prev[1] - first[1], prev[2] - first[2]};
    const double len = norm(d);
    u = {d[0] / len, d[1] / len, d[2] / len};
  }
  const auto q = quaternion_from_axis(u);
  const bool has_image = !out.image.empty();
  for (int a = 0; a < 3; ++a) {
    double c = sum[a] / n;
    if (f.periodic(a) && !track[a]) {  // a tracked centre (no image flags) is wrapped by finish
      const double image = std::floor((c - f.lo[a]) / f.length(a));
      c -= image * f.length(a);
      if (has_image) out.image[3 * b + a] = static_cast<std::int32_t>(image);
    }
    out.position[3 * b + a] = c;
    out.velocity[3 * b + a] = vel[a] / n;
    out.angular_velocity[3 * b + a] = w[a];
  }
  for (int k = 0; k < 4; ++k) out.orientation[4 * b + k] = q[k];
  const double v2 = (vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]) / (n * n);
  const double wu = w[0] * u[0] + w[1] * u[1] + w[2] * u[2];
  const double w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  ke += 0.5 * template_.mass * v2;
  // I_space = I_axial u u^T + I_transverse (1 - u u^T) for an axisymmetric body.
  re += 0.5 * (template_.inertia[0] * wu * wu + template_.inertia[1] * (w2 - wu * wu));
}

void ClumpBuilder::compute_walls(const DumpFrame& f, const std::vector<std::int32_t>& row_of,
                                 schema::Frame& out) const {
  for (std::size_t g = 0; g < layout_.walls.size(); ++g) {
    const auto& ids = layout_.walls[g].atom_ids;
    schema::WallState s;
    for (auto id : ids) {
      const std::int32_t r = row_of[static_cast<std::size_t>(id - min_id_)];
      if (r < 0)
        throw DataError(f.file + ":" + std::to_string(f.line) + ": wall atom " + std::to_string(id) +
                        " is missing from the frame of timestep " + std::to_string(f.step));
      const Vec3 p = sphere_position(f, static_cast<std::size_t>(r));
      for (int a = 0; a < 3; ++a) {
        s.position[a] += p[a];
        if (f.has_velocity) s.velocity[a] += f.v[3 * r + a];
        if (f.has_force) s.force[a] += f.f[3 * r + a];
      }
    }
    const double n = static_cast<double>(ids.size());
    for (int a = 0; a < 3; ++a) s.position[a] /= n, s.velocity[a] /= n;
    out.walls[g] = s;
  }
}

void ClumpBuilder::compute_bodies(const DumpFrame& f, schema::Frame& out, FrameWork& work) const {
  index_rows(f, work.row_of);
  work.worst_rigidity = work.worst_omega = 0.0;
  work.mass_column.reset();
  for (int a = 0; a < 3; ++a) {
    work.track[a] = f.periodic(a) && !f.unwrapped[a] && !f.has_image[a];
    work.lo[a] = f.lo[a];
    work.length[a] = f.length(a);
  }
  // The body arrays were last read by another thread (the one taking the frames in order, on
  // another core): one fill claims their cache lines at a time, far more cheaply than the body
  // loop's scattered stores do one by one (compute_bodies 29 -> 20 ms of CPU over the 500 frames
  // of the 97 MB dump on 2 cores). Every value is then written by compute_body.
  for (std::vector<double>* a : {&out.position, &out.velocity, &out.angular_velocity, &out.orientation})
    std::fill(a->begin(), a->end(), 0.0);
  std::fill(out.image.begin(), out.image.end(), 0);
  double ke = 0.0, re = 0.0;
  for (std::size_t b = 0; b < layout_.bodies(); ++b) compute_body(f, b, out, work, ke, re);
  if (f.has_mass) {  // every row was found by compute_body
    double m = 0.0;
    const std::size_t n = static_cast<std::size_t>(layout_.spheres_per_body);
    for (std::size_t b = 0; b < layout_.bodies(); ++b)
      m += f.mass[static_cast<std::size_t>(work.row_of[static_cast<std::size_t>(layout_.sphere_ids[b * n] - min_id_)])];
    work.mass_column = m / static_cast<double>(layout_.bodies());
  }
  compute_walls(f, work.row_of, out);
  for (int a = 0; a < 3; ++a) out.box_edges[a] = f.length(a);
  if (out.observables.size() >= 2) out.observables[0] = ke, out.observables[1] = re;
}

void ClumpBuilder::finish(schema::Frame& out, const FrameWork& work) {
  const bool has_image = !out.image.empty();
  for (int a = 0; a < 3; ++a) {
    if (!work.track[a]) continue;  // no image flags: follow the centre between frames by minimum image
    const double length = work.length[a];
    for (std::size_t b = 0; b < layout_.bodies(); ++b) {
      double c = out.position[3 * b + a];
      if (!first_frame_) c = unwrapped_[3 * b + a] + min_image(c - unwrapped_[3 * b + a], length);
      unwrapped_[3 * b + a] = c;
      const double image = std::floor((c - work.lo[a]) / length);
      c -= image * length;
      if (has_image) out.image[3 * b + a] = static_cast<std::int32_t>(image);
      out.position[3 * b + a] = c;
    }
  }
  worst_rigidity_ = std::max(worst_rigidity_, work.worst_rigidity);
  worst_omega_ = std::max(worst_omega_, work.worst_omega);
  if (first_frame_ && work.mass_column) mass_column_ = work.mass_column;
  first_frame_ = false;
}

void ClumpBuilder::compute(const DumpFrame& f, schema::Frame& out) {
  compute_bodies(f, out, work_);
  finish(out, work_);
}

}  // namespace rodflow::io
