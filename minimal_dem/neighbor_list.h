// Cell lists + Verlet lists of sphere pairs with a skin (Allen & Tildesley, Computer Simulation
// of Liquids, 2nd ed., Sec. 5.3), and the tangential contact history stored per pair in a flat
// array that is carried over when the list is rebuilt (keyed by the pair of sphere indices).
//
// The list is a half list (i < j) in CSR form, each row sorted by j, plus its transpose (for
// every sphere, the pairs in which it is the j), so that forces can be computed per pair and
// summed per sphere in a fixed order: results do not depend on the thread count.
// Pairs of spheres with the same group (spheres of one clump) and pairs of two wall spheres
// (negative groups) are never listed: contacts inside one clump do not exist.
//
// Periodic images are resolved once per build: each pair keeps the image shift (a multiple of
// the box lengths) that makes x_i - x_j + shift the minimum-image separation of the build
// positions. Between builds the caller keeps every sphere at the image nearest to its build
// position (Domain::nearest_image, no re-wrapping), so that the shift stays valid while no
// sphere has moved more than skin/2 and the per-pair cost has no rounding to the box.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "minimal_dem/vec3.h"

namespace rodflow::dem {

// The simulation box: periodic axes wrap into [lo, hi); other axes are open.
struct Domain {
  Vec3 lo, hi;
  std::array<bool, 3> periodic{false, false, false};
  double length(int a) const { return hi[a] - lo[a]; }
  // Minimum image of a separation.
  Vec3 min_image(Vec3 d) const {
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) d[a] -= length(a) * std::nearbyint(d[a] / length(a));
    return d;
  }
  // The periodic image of x nearest to ref (x unchanged when it is within half a box of ref).
  Vec3 nearest_image(Vec3 x, Vec3 ref) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a]) continue;
      const double d = x[a] - ref[a], len = length(a);
      if (std::abs(d) > 0.5 * len) x[a] -= len * std::nearbyint(d / len);
    }
    return x;
  }
  // Wraps x into the box on periodic axes; adds the crossings to image when given.
  Vec3 wrap(Vec3 x, std::array<int, 3>* image = nullptr) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a] || (x[a] >= lo[a] && x[a] < hi[a])) continue;  // inside: k = 0
      const double k = std::floor((x[a] - lo[a]) / length(a));
      if (k != 0) {
        x[a] -= k * length(a);
        if (x[a] >= hi[a]) x[a] = lo[a];  // round-off at the upper edge
        if (image) (*image)[a] += static_cast<int>(k);
      }
    }
    return x;
  }
};

class NeighborList {
 public:
  // Builds the list for spheres at x (wrapped here on periodic axes; x_at_build() keeps the
  // wrapped positions) with radii and groups; carries the history of pairs present before.
  // Throws DataError when a periodic axis is shorter than 3 cells.
  void build(const Domain& domain, const std::vector<Vec3>& x, const std::vector<double>& radius,
             const std::vector<int>& group, double skin);
  // True when some sphere moved more than skin/2 since the last build (minimum image).
  bool needs_rebuild(const Domain& domain, const std::vector<Vec3>& x) const;

  std::size_t pairs() const { return col_.size(); }
  std::size_t builds() const { return builds_; }
  const std::vector<int>& row_start() const { return row_start_; }  // n + 1
  const std::vector<int>& col() const { return col_; }              // j of each pair
  const std::vector<int>& tr_start() const { return tr_start_; }    // n + 1
  const std::vector<int>& tr_pair() const { return tr_pair_; }      // pairs where the sphere is j
  // Per pair p, its position in the transposed order (tr_pair()[tr_slot()[p]] == p): the j side
  // of a pair is written there, so that each sphere's j sides are read contiguously.
  const std::vector<int>& tr_slot() const { return tr_slot_; }
  // Per pair, the image shift to add to x_i - x_j: shifts()[shift_code()[p]]; kNoShift (the
  // zero shift) for pairs that do not cross a periodic boundary.
  static constexpr std::uint8_t kNoShift = 13;
  const std::vector<std::uint8_t>& shift_code() const { return shift_code_; }
  const std::array<Vec3, 27>& shifts() const { return shifts_; }
  const std::vector<Vec3>& x_at_build() const { return x_build_; }
  std::vector<Vec3>& history() { return history_; }
  const std::vector<Vec3>& history() const { return history_; }

  // Raw state for checkpoints: the pairs and their history (positions at build are restored
  // by a rebuild-free restore of the same arrays; the transpose and the pair shifts are derived
  // from them, with the domain of the last build).
  struct State {
    std::vector<int> row_start, col;
    std::vector<Vec3> history, x_at_build;
    double skin = 0;
    std::int64_t builds = 0;  // builds since the start of the run
  };
  State state() const { return {row_start_, col_, history_, x_build_, skin_, static_cast<std::int64_t>(builds_)}; }
  void restore(const State& s);

 private:
  void transpose();
  void compute_shifts();
  Domain domain_;  // of the last build (fixed by the setup)
  double skin_ = 0.3;
  std::size_t builds_ = 0;
  std::vector<int> row_start_, col_, tr_start_, tr_pair_, tr_slot_;
  std::vector<Vec3> history_;
  std::vector<Vec3> x_build_;
  std::vector<std::uint8_t> shift_code_;
  std::array<Vec3, 27> shifts_{};
  // scratch (kept to avoid allocation)
  std::vector<int> cell_of_, cell_start_, cell_items_, counts_;
  std::vector<int> old_row_start_, old_col_;
  std::vector<Vec3> old_history_;
};

}  // namespace rodflow::dem
