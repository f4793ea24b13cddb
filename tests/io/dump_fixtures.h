// Test fixtures for the dump importer: a small synthetic scene of R = 2 clumps (3 spheres at
// -0.5, 0, +0.5 along a random axis) and two bumpy walls, written as LAMMPS `dump custom` text
// with the layout options the importer must cope with (column order, mol or not, scaled or
// unwrapped coordinates, shuffled rows, an unknown ITEM block). The truth (centres, axes,
// velocities, omegas) is kept so that tests compare the import with it.
#pragma once
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace rodflow::test {

using V3 = std::array<double, 3>;

struct SyntheticClump {
  V3 centre, axis, velocity, omega;
};

struct SyntheticScene {
  V3 lo{0, 0, -1}, hi{10, 6, 12};
  bool periodic_y = false;
  std::vector<SyntheticClump> clumps;
  std::vector<V3> bottom, top;  // wall sphere centres

  // The spheres of clump k, template order (ids 3k+1+walls .. ), unwrapped.
  std::array<V3, 3> spheres(std::size_t k) const {
    std::array<V3, 3> s;
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a) s[i][a] = clumps[k].centre[a] + (i - 1) * 0.5 * clumps[k].axis[a];
    return s;
  }
};

inline SyntheticScene make_scene(unsigned seed, std::size_t n, bool periodic_y = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0), u11(-1.0, 1.0);
  SyntheticScene s;
  s.periodic_y = periodic_y;
  for (std::size_t k = 0; k < n; ++k) {
    SyntheticClump c;
    // Centres anywhere in x (so that some clumps cross the periodic x boundary), y inside.
    c.centre = {10.0 * u01(rng), periodic_y ? 6.0 * u01(rng) : 1.5 + 3.0 * u01(rng), 1.5 + 8.0 * u01(rng)};
    V3 a{u11(rng), u11(rng), u11(rng)};
    const double len = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (double& x : a) x /= len;
    c.axis = a;
    c.velocity = {u11(rng), u11(rng), u11(rng)};
    c.omega = {u11(rng), u11(rng), u11(rng)};
    s.clumps.push_back(c);
  }
  for (int i = 0; i < 4; ++i) {
    s.bottom.push_back({1.0 + 2.5 * i, 3.0, 0.0});
    s.top.push_back({1.0 + 2.5 * i, 3.0, 10.5});
  }
  return s;
}

struct DumpStyle {
  bool mol = true;
  bool shuffle = false;     // rows in random order
  bool scaled = false;      // xs ys zs (wrapped), with ix iy iz
  bool unwrapped = false;   // xu yu zu (or xsu.. with scaled)
  bool image_y = true;      // write iy (only matters with periodic y)
  bool unknown_item = false;  // an extra ITEM block before NUMBER OF ATOMS
  bool reorder_columns = false;
};

inline double wrap(double x, double lo, double hi, int& image) {
  const double L = hi - lo;
  image = static_cast<int>(std::floor((x - lo) / L));
  return x - image * L;
}

// One frame of the scene as dump text.
inline std::string dump_frame(const SyntheticScene& s, long step, const DumpStyle& st, unsigned seed = 1) {
  struct Row {
    long id;
    int type;
    long mol;
    V3 x, v, w;
    std::array<int, 3> image{};
  };
  std::vector<Row> rows;
  long id = 1;
  for (const auto& p : s.bottom) rows.push_back({id++, 2, -1, p, {0, 0, 0}, {0, 0, 0}});
  for (std::size_t k = 0; k < s.clumps.size(); ++k) {
    const auto sp = s.spheres(k);
    const auto& c = s.clumps[k];
    for (int i = 0; i < 3; ++i) {
      V3 r{sp[i][0] - c.centre[0], sp[i][1] - c.centre[1], sp[i][2] - c.centre[2]};
      V3 v{c.velocity[0] + c.omega[1] * r[2] - c.omega[2] * r[1], c.velocity[1] + c.omega[2] * r[0] - c.omega[0] * r[2],
           c.velocity[2] + c.omega[0] * r[1] - c.omega[1] * r[0]};
      rows.push_back({id++, 1, static_cast<long>(k + 1), sp[i], v, c.omega});
    }
  }
  for (const auto& p : s.top) rows.push_back({id++, 3, -1, p, {0.5, 0, 0}, {0, 0, 0}});
  for (auto& r : rows) {
    r.x[0] = wrap(r.x[0], s.lo[0], s.hi[0], r.image[0]);
    if (s.periodic_y) r.x[1] = wrap(r.x[1], s.lo[1], s.hi[1], r.image[1]);
  }
  if (st.shuffle) std::shuffle(rows.begin(), rows.end(), std::mt19937(seed));
  const char* pos_names[2][2][3] = {{{"x", "y", "z"}, {"xu", "yu", "zu"}}, {{"xs", "ys", "zs"}, {"xsu", "ysu", "zsu"}}};
  auto names = pos_names[st.scaled][st.unwrapped];
  std::vector<std::string> cols = {"id", "type"};
  if (st.mol) cols.push_back("mol");
  cols.insert(cols.end(), {names[0], names[1], names[2], "ix"});
  if (st.image_y) cols.push_back("iy");
  cols.insert(cols.end(), {"vx", "vy", "vz", "omegax", "omegay", "omegaz", "radius", "mass"});
  if (st.reorder_columns) std::reverse(cols.begin(), cols.end());
  std::string out;
  char buf[256];
  out += "ITEM: TIMESTEP\n" + std::to_string(step) + "\n";
  if (st.unknown_item) out += "ITEM: UNITS\nlj\nITEM: SOMETHING ELSE\n1 2 3\n4 5 6\n";
  out += "ITEM: NUMBER OF ATOMS\n" + std::to_string(rows.size()) + "\n";
  out += std::string("ITEM: BOX BOUNDS pp ") + (s.periodic_y ? "pp" : "ff") + " ff\n";
  for (int a = 0; a < 3; ++a) {
    std::snprintf(buf, sizeof buf, "%.10g %.10g\n", s.lo[a], s.hi[a]);
    out += buf;
  }
  out += "ITEM: ATOMS";
  for (const auto& c : cols) out += " " + c;
  out += "\n";
  for (const auto& r : rows) {
    V3 x = r.x;
    if (st.unwrapped)
      for (int a = 0; a < 3; ++a) x[a] += r.image[a] * (s.hi[a] - s.lo[a]);
    if (st.scaled)
      for (int a = 0; a < 3; ++a) x[a] = (x[a] - s.lo[a]) / (s.hi[a] - s.lo[a]);
    std::string line;
    for (const auto& c : cols) {
      double value = 0;
      bool integer = true;
      if (c == "id") value = r.id;
      else if (c == "type") value = r.type;
      else if (c == "mol") value = r.mol;
      else if (c == "ix") value = r.image[0];
      else if (c == "iy") value = r.image[1];
      else {
        integer = false;
        if (c == names[0]) value = x[0];
        else if (c == names[1]) value = x[1];
        else if (c == names[2]) value = x[2];
        else if (c == "vx") value = r.v[0];
        else if (c == "vy") value = r.v[1];
        else if (c == "vz") value = r.v[2];
        else if (c == "omegax") value = r.w[0];
        else if (c == "omegay") value = r.w[1];
        else if (c == "omegaz") value = r.w[2];
        else if (c == "radius") value = 0.5;
        else if (c == "mass") value = r.type == 1 ? 2.37624 : 1.0;
      }
      if (integer)
        std::snprintf(buf, sizeof buf, "%ld ", static_cast<long>(value));
      else
        std::snprintf(buf, sizeof buf, "%.12g ", value);
      line += buf;
    }
    out += line + "\n";
  }
  return out;
}

// Moves the scene on by dt (centres only; axes and velocities unchanged).
inline void advance(SyntheticScene& s, double dt) {
  for (auto& c : s.clumps)
    for (int a = 0; a < 3; ++a) c.centre[a] += dt * c.velocity[a];
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

inline void write_gz(const std::filesystem::path& p, const std::string& text) {
  gzFile f = gzopen(p.c_str(), "wb1");
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The shipped LIGGGHTS dumps.
inline std::filesystem::path shipped(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(RODFLOW_TEST_DATA) / "liggghts";
  if (name == "cs") return dir / "cs_clump_R2" / "dump.cs_clump.txt.gz";
  if (name == "ss") return dir / "ss_clump_R2" / "dump.ss_clump.txt.gz";
  if (name == "val_a") return dir / "val_a_sphere_wall" / "dump.val_a.txt.gz";
  return dir / "val_b_clump_wall" / "dump.val_b.txt.gz";
}

}  // namespace rodflow::test
