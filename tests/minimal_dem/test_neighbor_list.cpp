// Cell + Verlet lists (minimal_dem/neighbor_list.h) against a brute-force search, with
// periodic images, clump exclusions, and the history carried over a rebuild.
#include "minimal_dem/neighbor_list.h"

#include <random>
#include <map>
#include <set>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::dem {
namespace {

constexpr double kRoundOff = 1e-12;  // periodic shifts: sums of box lengths of order 10

TEST(NeighborList, MatchesBruteForceWithPeriodicImagesAndExclusions) {
  Domain dom;
  dom.lo = {0, 0, -3};
  dom.hi = {9, 7, 3};
  dom.periodic = {true, true, false};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 400;
  std::vector<Vec3> x(n);
  std::vector<double> r(n);
  std::vector<int> group(n);
  for (int i = 0; i < n; ++i) {
    x[i] = {9 * u(rng), 7 * u(rng), -3 + 6 * u(rng)};
    r[i] = 0.45 + 0.1 * u(rng);
    group[i] = i < 20 ? -1 - (i % 2) : i / 3;  // 20 wall spheres of two walls, then clumps of 3
  }
  const double skin = 0.3;
  NeighborList list;
  list.build(dom, x, r, group, skin);
  std::set<std::pair<int, int>> want, got;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (group[i] == group[j] || (group[i] < 0 && group[j] < 0)) continue;
      const Vec3 d = dom.min_image(x[i] - x[j]);
      if (norm(d) < r[i] + r[j] + skin) want.insert({i, j});
    }
  for (int i = 0; i < n; ++i)
    for (int p = list.row_start()[i]; p < list.row_start()[i + 1]; ++p) got.insert({i, list.pairs()[p].j});
  EXPECT_EQ(got, want);
  EXPECT_EQ(list.pair_count(), want.size());
  // Transpose: every pair appears once under its j.
  std::size_t tr = 0;
  for (int j = 0; j < n; ++j)
    for (int k = list.tr_start()[j]; k < list.tr_start()[j + 1]; ++k) {
      EXPECT_EQ(list.pairs()[list.tr_pair()[k]].j, j);
      EXPECT_EQ(list.pairs()[list.tr_pair()[k]].tr_slot, k);
      ++tr;
    }
  EXPECT_EQ(tr, list.pair_count());

  // History survives a rebuild for pairs still listed, keyed by (i, j).
  for (std::size_t p = 0; p < list.pair_count(); ++p) list.pairs()[p].history = {double(p), 0, 0};
  std::map<std::pair<int, int>, double> before;
  for (int i = 0; i < n; ++i)
    for (int p = list.row_start()[i]; p < list.row_start()[i + 1]; ++p) before[{i, list.pairs()[p].j}] = list.pairs()[p].history.x;
  for (int i = 0; i < n; i += 7) x[i] = dom.wrap(x[i] + Vec3{0.2, -0.1, 0});  // some move
  EXPECT_TRUE(list.needs_rebuild(dom, x));  // moved 0.224 > skin/2 = 0.15
  list.build(dom, x, r, group, skin);
  int carried = 0;
  for (int i = 0; i < n; ++i)
    for (int p = list.row_start()[i]; p < list.row_start()[i + 1]; ++p) {
      auto it = before.find({i, list.pairs()[p].j});
      if (it != before.end()) {
        EXPECT_EQ(list.pairs()[p].history.x, it->second);
        ++carried;
      } else {
        EXPECT_EQ(list.pairs()[p].history.x, 0.0);
      }
    }
  EXPECT_GT(carried, 100);
}

TEST(NeighborList, RebuildTriggerAndSmallBox) {
  Domain dom;
  dom.lo = {0, 0, 0};
  dom.hi = {10, 10, 10};
  dom.periodic = {true, true, true};
  std::vector<Vec3> x{{1, 1, 1}, {2, 1, 1}};
  std::vector<double> r{0.5, 0.5};
  std::vector<int> g{0, 1};
  NeighborList list;
  list.build(dom, x, r, g, 0.3);
  x[0].x += 0.14;  // < skin/2
  EXPECT_FALSE(list.needs_rebuild(dom, x));
  x[0].x -= 0.3;  // net -0.16 > skin/2
  EXPECT_TRUE(list.needs_rebuild(dom, x));
  x[1] = {9.95, 1, 1};  // across the periodic boundary from the build position 2: min image
  EXPECT_TRUE(list.needs_rebuild(dom, x));
  dom.hi = {3, 10, 10};  // 3 / 1.3 = 2 cells on a periodic axis: refused
  EXPECT_THROW(list.build(dom, x, r, g, 0.3), DataError);
}

TEST(NeighborList, PairShiftsGiveTheMinimumImageOfContinuedPositions) {
  // Spheres placed across the periodic faces of a box periodic in x and y; the list is built
  // from positions given outside the box (it wraps them), then every sphere moves by less than
  // skin/2 and is kept at the image nearest to its build position (Domain::nearest_image, as
  // the engine does). x_i - x_j + shift must equal the minimum image of the separation for
  // every listed pair, exactly where no shift applies and to round-off (1e-12 d, far below the
  // 1e-3 d of any moved distance) where it does; and restore() must give back the same shifts.
  Domain dom;
  dom.lo = {0, 0, -2};
  dom.hi = {8, 6, 2};
  dom.periodic = {true, true, false};
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 300;
  std::vector<Vec3> x(n);
  std::vector<double> r(n, 0.5);
  std::vector<int> group(n);
  for (int i = 0; i < n; ++i) {
    // a third of the spheres within 1 d of a periodic face, some given outside the box
    const double fx = i % 3 == 0 ? (u(rng) < 0.5 ? -0.6 + 1.2 * u(rng) : 7.4 + 1.2 * u(rng)) : 8 * u(rng);
    x[i] = {fx, 6 * u(rng) - (i % 5 == 0 ? 0.4 : 0.0), -2 + 4 * u(rng)};
    group[i] = i / 2;  // pairs of spheres form clumps
  }
  const double skin = 0.3;
  NeighborList list;
  list.build(dom, x, r, group, skin);
  for (int i = 0; i < n; ++i) {
    const Vec3 w = list.x_at_build()[i];
    EXPECT_TRUE(w.x >= 0 && w.x < 8 && w.y >= 0 && w.y < 6) << "build positions are wrapped";
  }
  std::vector<Vec3> moved(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 step{0.14 * (2 * u(rng) - 1), 0.14 * (2 * u(rng) - 1), 0.05 * (2 * u(rng) - 1)};
    const Vec3 shifted = dom.wrap(list.x_at_build()[i] + (1.0 / std::sqrt(3.0)) * step);  // wrapped, as a body would be
    moved[i] = dom.nearest_image(shifted, list.x_at_build()[i]);
  }
  EXPECT_FALSE(list.needs_rebuild(dom, moved));
  int crossing = 0;
  for (int i = 0; i < n; ++i)
    for (int p = list.row_start()[i]; p < list.row_start()[i + 1]; ++p) {
      const int j = list.pairs()[p].j;
      const Vec3 want = dom.min_image(moved[i] - moved[j]);
      Vec3 got = moved[i] - moved[j];
      const std::uint8_t code = list.pairs()[p].shift_code;
      if (code != NeighborList::kNoShift) {
        got += list.shifts()[code];
        ++crossing;
        EXPECT_NEAR(got.x, want.x, kRoundOff);
        EXPECT_NEAR(got.y, want.y, kRoundOff);
      } else {
        EXPECT_EQ(got.x, want.x);
        EXPECT_EQ(got.y, want.y);
      }
      EXPECT_EQ(got.z, want.z);
    }
  EXPECT_GT(crossing, 20);  // the test exercises the periodic faces
  NeighborList restored;
  restored.build(dom, x, r, group, skin);  // same domain; then a restore of the state
  restored.restore(list.state());
  ASSERT_EQ(restored.pair_count(), list.pair_count());
  for (std::size_t p = 0; p < list.pair_count(); ++p) {
    EXPECT_EQ(restored.pairs()[p].j, list.pairs()[p].j);
    EXPECT_EQ(restored.pairs()[p].shift_code, list.pairs()[p].shift_code);
    EXPECT_EQ(restored.pairs()[p].tr_slot, list.pairs()[p].tr_slot);
    EXPECT_EQ(restored.pairs()[p].history.x, list.pairs()[p].history.x);
  }
  EXPECT_EQ(restored.tr_pair(), list.tr_pair());
}

}  // namespace
}  // namespace rodflow::dem
