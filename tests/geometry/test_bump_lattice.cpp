// Bumpy-wall lattices against the shipped LIGGGHTS decks (README of the reference data):
// CS, Lx = 21, Ly = 10: 14 per row, 7 rows at y = 1.102886 + j 1.299038; SS, Ly = 10.392305:
// 8 rows at y = 0.649519 + j 1.299038, 112 spheres.
#include "rodflow/geometry/bump_lattice.h"

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::geometry {
namespace {

constexpr double kDeckDigits = 1e-6;  // the decks print 7 digits
constexpr double kRoundOff = 1e-12;   // lattice positions: a few products of O(10) doubles

TEST(BumpLattice, ConfinedShearCell) {
  const auto b = make_bump_lattice(21.0, 10.0, false);
  EXPECT_EQ(b.per_row, 14);
  EXPECT_EQ(b.rows, 7);
  ASSERT_EQ(b.x.size(), 98u);
  EXPECT_NEAR(b.y[0], 1.102886, kDeckDigits);
  EXPECT_NEAR(b.y[14], 2.401924, kDeckDigits);
  EXPECT_NEAR(b.x[14], 0.75, kRoundOff);    // odd rows shifted by half a spacing
  EXPECT_NEAR(b.x[13], 19.5, kRoundOff);
}

TEST(BumpLattice, PeriodicY) {
  const auto b = make_bump_lattice(21.0, 8 * kBumpRowSpacing, true);
  EXPECT_EQ(b.rows, 8);
  EXPECT_EQ(b.x.size(), 112u);
  EXPECT_NEAR(b.y[0], 0.649519, kDeckDigits);
  // The periodic image of the last row continues the lattice: spacing across the boundary.
  EXPECT_NEAR(b.y[0] + 8 * kBumpRowSpacing - b.y.back(), kBumpRowSpacing, kRoundOff);
}

TEST(BumpLattice, RefusesCellsThatBreakThePeriod) {
  EXPECT_THROW(make_bump_lattice(20.0, 10.0, false), UsageError);
  EXPECT_THROW(make_bump_lattice(21.0, 10.0, true), UsageError);
  EXPECT_THROW(make_bump_lattice(21.0, 7 * kBumpRowSpacing, true), UsageError);  // odd rows
}

}  // namespace
}  // namespace rodflow::geometry
