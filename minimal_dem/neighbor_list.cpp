// Cell + Verlet lists with carried contact history (see neighbor_list.h).
#include "minimal_dem/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "rodflow/common/error.h"

namespace rodflow::dem {

void NeighborList::build(const Domain& domain, const std::vector<Vec3>& x_in, const std::vector<double>& radius,
                         const std::vector<int>& group, double skin) {
  const int n = static_cast<int>(x_in.size());
  skin_ = skin;
  domain_ = domain;
  x_build_.resize(n);
  for (int i = 0; i < n; ++i) x_build_[i] = domain.wrap(x_in[i]);
  const std::vector<Vec3>& x = x_build_;
  double rmax = 0;
  for (double r : radius) rmax = std::max(rmax, r);
  const double reach = 2 * rmax + skin;
  // Grid: periodic axes span the box; open axes span the spheres.
  Vec3 lo = domain.lo, hi = domain.hi;
  std::array<int, 3> nc{1, 1, 1};
  std::array<double, 3> cell{};
  for (int a = 0; a < 3; ++a) {
    if (!domain.periodic[a]) {
      lo[a] = 1e300;
      hi[a] = -1e300;
      for (const auto& p : x) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
      if (n == 0) lo[a] = hi[a] = 0;
      hi[a] += 1e-9 * (1 + std::abs(hi[a]));
    }
    const double len = hi[a] - lo[a];
    nc[a] = std::max(1, static_cast<int>(std::floor(len / reach)));
    if (domain.periodic[a] && nc[a] < 3)
      throw DataError("neighbour list: periodic axis " + std::to_string(a) + " of length " + std::to_string(len) +
                      " is shorter than 3 cells of " + std::to_string(reach) + " d");
    // Cap the grid of open axes (a few grains far from the rest must not make a huge grid).
    if (!domain.periodic[a]) nc[a] = std::min(nc[a], std::max(1, 4 * n));
    cell[a] = len / nc[a];
  }
  const long total = static_cast<long>(nc[0]) * nc[1] * nc[2];
  if (total > 50'000'000) throw DataError("neighbour list: the grains span too large a region (" + std::to_string(total) + " cells)");
  auto coord = [&](const Vec3& p, int a) {
    int c = static_cast<int>((p[a] - lo[a]) / cell[a]);
    return std::clamp(c, 0, nc[a] - 1);
  };
  // Counting sort of the spheres into cells (serial, in index order: deterministic).
  cell_of_.resize(n);
  cell_start_.assign(total + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int c = (coord(x[i], 2) * nc[1] + coord(x[i], 1)) * nc[0] + coord(x[i], 0);
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  cell_items_.resize(n);
  counts_.assign(total, 0);
  for (int i = 0; i < n; ++i) cell_items_[cell_start_[cell_of_[i]] + counts_[cell_of_[i]]++] = i;

  // Two passes over rows: count, then fill. Each row only writes its own range.
  old_row_start_.swap(row_start_);
  old_pairs_.swap(pairs_);
  row_start_.assign(n + 1, 0);
  auto visit = [&](int i, auto&& emit) {
    const int cx = coord(x[i], 0), cy = coord(x[i], 1), cz = coord(x[i], 2);
    for (int dz = -1; dz <= 1; ++dz) {
      int z = cz + dz;
      if (domain.periodic[2]) z = (z + nc[2]) % nc[2];
      else if (z < 0 || z >= nc[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        int y = cy + dy;
        if (domain.periodic[1]) y = (y + nc[1]) % nc[1];
        else if (y < 0 || y >= nc[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          int xx = cx + dx;
          if (domain.periodic[0]) xx = (xx + nc[0]) % nc[0];
          else if (xx < 0 || xx >= nc[0]) continue;
          const int c = (z * nc[1] + y) * nc[0] + xx;
          for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            const int j = cell_items_[k];
            if (j <= i) continue;
            if (group[i] == group[j] || (group[i] < 0 && group[j] < 0)) continue;
            const Vec3 d = domain.min_image(x[i] - x[j]);
            const double cut = radius[i] + radius[j] + skin;
            if (dot(d, d) < cut * cut) emit(j);
          }
        }
      }
    }
  };
#pragma omp parallel for schedule(dynamic, 256) if (n > 512)
  for (int i = 0; i < n; ++i) {
    int c = 0;
    visit(i, [&](int) { ++c; });
    row_start_[i + 1] = c;
  }
  std::partial_sum(row_start_.begin(), row_start_.end(), row_start_.begin());
  pairs_.assign(row_start_[n], ListedPair{});
  const bool carry = static_cast<int>(old_row_start_.size()) == n + 1;
#pragma omp parallel for schedule(dynamic, 256) if (n > 512)
  for (int i = 0; i < n; ++i) {
    int k = row_start_[i];
    visit(i, [&](int j) { pairs_[k++].j = j; });
    std::sort(pairs_.begin() + row_start_[i], pairs_.begin() + row_start_[i + 1],
              [](const ListedPair& a, const ListedPair& b) { return a.j < b.j; });
    if (!carry) continue;
    // Carry history: both rows sorted by j, merge.
    int o = old_row_start_[i];
    const int oe = old_row_start_[i + 1];
    for (int p = row_start_[i]; p < row_start_[i + 1]; ++p) {
      while (o < oe && old_pairs_[o].j < pairs_[p].j) ++o;
      if (o < oe && old_pairs_[o].j == pairs_[p].j) pairs_[p].history = old_pairs_[o].history;
    }
  }
  transpose();
  compute_shifts();
  ++builds_;
}

void NeighborList::compute_shifts() {
  for (int code = 0; code < 27; ++code) {
    const int k[3] = {code % 3 - 1, code / 3 % 3 - 1, code / 9 - 1};
    for (int a = 0; a < 3; ++a) shifts_[code][a] = -k[a] * domain_.length(a);
  }
  const int n = static_cast<int>(row_start_.size()) - 1;
  for (int i = 0; i < n; ++i)
    for (int p = row_start_[i]; p < row_start_[i + 1]; ++p) {
      const Vec3 d = x_build_[i] - x_build_[pairs_[p].j];
      int code = 0;
      for (int a = 2; a >= 0; --a) {
        const int k = domain_.periodic[a] ? static_cast<int>(std::nearbyint(d[a] / domain_.length(a))) : 0;
        code = 3 * code + (std::clamp(k, -1, 1) + 1);
      }
      pairs_[p].shift_code = static_cast<std::uint8_t>(code);
    }
}

void NeighborList::transpose() {
  const int n = static_cast<int>(row_start_.size()) - 1;
  tr_start_.assign(n + 1, 0);
  for (const ListedPair& p : pairs_) ++tr_start_[p.j + 1];
  std::partial_sum(tr_start_.begin(), tr_start_.end(), tr_start_.begin());
  tr_pair_.resize(pairs_.size());
  counts_.assign(n, 0);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const int j = pairs_[p].j, k = tr_start_[j] + counts_[j]++;
    tr_pair_[k] = static_cast<int>(p);
    pairs_[p].tr_slot = k;
  }
}

bool NeighborList::needs_rebuild(const Domain& domain, const std::vector<Vec3>& x) const {
  if (x.size() != x_build_.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const int n = static_cast<int>(x.size());
  int moved = 0;
#pragma omp parallel for reduction(| : moved) if (n > 512)
  for (int i = 0; i < n; ++i) {
    const Vec3 d = domain.min_image(x[i] - x_build_[i]);
    if (dot(d, d) > limit2) moved = 1;
  }
  return moved != 0;
}

NeighborList::State NeighborList::state() const {
  State s{row_start_, {}, {}, x_build_, skin_, static_cast<std::int64_t>(builds_)};
  s.col.reserve(pairs_.size());
  s.history.reserve(pairs_.size());
  for (const ListedPair& p : pairs_) {
    s.col.push_back(p.j);
    s.history.push_back(p.history);
  }
  return s;
}

void NeighborList::restore(const State& s) {
  row_start_ = s.row_start;
  pairs_.assign(s.col.size(), ListedPair{});
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    pairs_[p].j = s.col[p];
    pairs_[p].history = s.history[p];
  }
  x_build_ = s.x_at_build;
  skin_ = s.skin;
  builds_ = static_cast<std::size_t>(s.builds);
  transpose();
  compute_shifts();
}

}  // namespace rodflow::dem
