// Cell lists + Verlet lists of sphere pairs with a skin (Allen & Tildesley, Computer Simulation
// of Liquids, 2nd ed., Sec. 5.3), and the contact state of each pair (tangential history,
// overlap) stored in the pair's record; the history is carried over when the list is rebuilt
// (keyed by the pair of sphere indices).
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

// One pair of the list: everything the force loop reads and writes per pair, in one record
// (one stream of memory instead of five: past the cache, this core's prefetchers follow about
// seven streams at once; README, minimal_dem performance).
struct ListedPair {
  Vec3 history;                 // tangential spring (contact_law.h), carried over at rebuilds
  double overlap = 0;           // overlap at the last force computation (0: open)
  int j = 0;                    // the other sphere (j > i of the row)
  int tr_slot = 0;              // the pair's position in the transposed order (tr_pair()[tr_slot] is the pair)
  std::uint8_t shift_code = 0;  // NeighborList::shifts()[shift_code]: image shift to add to x_i - x_j
};

class NeighborList {
 public:
  // Builds the list for spheres at x (wrapped here on periodic axes; x_at_build() keeps the
  // wrapped positions) with radii and groups; carries the history of pairs present before
  // (overlaps start at 0).
  // Throws DataError when a periodic axis is shorter than 3 cells.
  void build(const Domain& domain, const std::vector<Vec3>& x, const std::vector<double>& radius,
             const std::vector<int>& group, double skin);
  // True when some sphere moved more than skin/2 since the last build (minimum image).
  bool needs_rebuild(const Domain& domain, const std::vector<Vec3>& x) const;

  std::size_t pair_count() const { return pairs_.size(); }
  std::size_t builds() const { return builds_; }
  const std::vector<int>& row_start() const { return row_start_; }  // n + 1
  // The pairs, row by row (row i: [row_start()[i], row_start()[i + 1]), sorted by j). The force
  // loop writes their history and overlap; j, tr_slot and shift_code belong to the build.
  std::vector<ListedPair>& pairs() { return pairs_; }
  const std::vector<ListedPair>& pairs() const { return pairs_; }
  const std::vector<int>& tr_start() const { return tr_start_; }    // n + 1
  const std::vector<int>& tr_pair() const { return tr_pair_; }      // pairs where the sphere is j
  // kNoShift: the zero shift, for pairs that do not cross a periodic boundary.
  static constexpr std::uint8_t kNoShift = 13;
  const std::array<Vec3, 27>& shifts() const { return shifts_; }
  const std::vector<Vec3>& x_at_build() const { return x_build_; }

  // Raw state for checkpoints: the pairs and their history (positions at build are restored
  // by a rebuild-free restore of the same arrays; the transpose and the pair shifts are derived
  // from them, with the domain of the last build).
  struct State {
    std::vector<int> row_start, col;
    std::vector<Vec3> history, x_at_build;
    double skin = 0;
    std::int64_t builds = 0;  // builds since the start of the run
  };
  State state() const;
  // Overlaps start at 0 (the caller restores them with its own state).
  void restore(const State& s);

 private:
  void transpose();
  void compute_shifts();
  Domain domain_;  // of the last build (fixed by the setup)
  double skin_ = 0.3;
  std::size_t builds_ = 0;
  std::vector<int> row_start_, tr_start_, tr_pair_;
  std::vector<ListedPair> pairs_;
  std::vector<Vec3> x_build_;
  std::array<Vec3, 27> shifts_{};
  // scratch (kept to avoid allocation)
  std::vector<int> cell_of_, cell_start_, cell_items_, counts_;
  std::vector<int> old_row_start_;
  std::vector<ListedPair> old_pairs_;
};

}  // namespace rodflow::dem
