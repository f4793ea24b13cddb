// Slice binning (the histogram axis of slices and theta bins): slice k = [2k, 2k+2), edges and
// centres, values on an edge go to the upper bin, outside values are -1, bad axes are rejected.
#include "rodflow/analysis/uniform_axis.h"

#include <cmath>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::analysis {
namespace {

TEST(UniformAxis, Slices) {
  const UniformAxis a(0.0, 2.0, 10);
  EXPECT_EQ(a.bin(0.0), 0);
  EXPECT_EQ(a.bin(1.999999), 0);
  EXPECT_EQ(a.bin(2.0), 1);
  EXPECT_EQ(a.bin(19.9), 9);
  EXPECT_EQ(a.bin(20.0), -1);
  EXPECT_EQ(a.bin(-1e-12), -1);
  EXPECT_EQ(a.bin(std::nan("")), -1);
  EXPECT_DOUBLE_EQ(a.centre(3), 7.0);
  EXPECT_DOUBLE_EQ(a.hi(), 20.0);
  EXPECT_EQ(a.edges().size(), 11u);
  EXPECT_EQ(a.centres().size(), 10u);
}

TEST(UniformAxis, ThetaBinsAreMirrorSymmetric) {
  const UniformAxis t(-90.0, 5.0, 36);
  for (std::size_t b = 0; b < 36; ++b) EXPECT_DOUBLE_EQ(t.centre(b), -t.centre(35 - b));
  EXPECT_EQ(t.bin(-27.0), 12);
  EXPECT_EQ(t.bin(27.0), 23);
}

TEST(UniformAxis, RejectsBadAxes) {
  EXPECT_THROW(UniformAxis(0.0, 0.0, 3), UsageError);
  EXPECT_THROW(UniformAxis(0.0, 1.0, 0), UsageError);
  EXPECT_THROW(UniformAxis(0.0, -1.0, 3), UsageError);
}

}  // namespace
}  // namespace rodflow::analysis
