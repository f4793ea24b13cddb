// The paper's sign conventions (analysis/mirror.h): theta is mirrored where dv_x/dz > 0 and
// omega_paper = -omega_y sign(dv_x/dz), so both shear senses report alike.
#include "rodflow/analysis/mirror.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rodflow::analysis {
namespace {

TEST(Mirror, ThetaFlipsOnlyForPositiveGradient) {
  EXPECT_TRUE(mirrors_theta(0.1));
  EXPECT_FALSE(mirrors_theta(-0.1));
  EXPECT_FALSE(mirrors_theta(0.0));
  EXPECT_FALSE(mirrors_theta(std::numeric_limits<double>::quiet_NaN()));  // no data: left alone
  EXPECT_EQ(theta_mirror_factor(0.1), -1.0);
  EXPECT_EQ(theta_mirror_factor(-0.1), 1.0);
}

TEST(Mirror, ThetaBinsMapOntoTheirMirrorImage) {
  // 36 bins over (-90, 90]: bin 0 (-90..-85) <-> bin 35 (85..90), bin 12 (-30..-25) <-> 23 (25..30).
  EXPECT_EQ(mirrored_theta_bin(0, 36, true), 35u);
  EXPECT_EQ(mirrored_theta_bin(12, 36, true), 23u);
  EXPECT_EQ(mirrored_theta_bin(12, 36, false), 12u);
  for (std::size_t b = 0; b < 36; ++b) EXPECT_EQ(mirrored_theta_bin(mirrored_theta_bin(b, 36, true), 36, true), b);
}

TEST(Mirror, OmegaPaperIsTheSameForBothShearSenses) {
  // Spheres spin at omega_y = dv_x/dz / 2 in either sense: omega_paper = -gdot/2 both times.
  EXPECT_EQ(omega_paper(-0.025, -0.05), -0.025);
  EXPECT_EQ(omega_paper(0.025, 0.05), -0.025);
  EXPECT_EQ(omega_paper(0.3, 0.0), -0.0);  // no gradient: no sign
  EXPECT_EQ(sign_of(-2.0), -1.0);
  EXPECT_EQ(sign_of(0.0), 0.0);
}

}  // namespace
}  // namespace rodflow::analysis
