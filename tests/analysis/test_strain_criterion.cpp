// The local-strain criterion (analysis/strain_criterion.h; paper Sec. II): gamma_k = gdot_k
// (t_window - t_shear), kinematics from gamma >= 5, orientation from gamma >= 10.
#include "rodflow/analysis/strain_criterion.h"

#include <gtest/gtest.h>

namespace rodflow::analysis {
namespace {

TEST(StrainCriterion, LocalStrainAndThresholds) {
  const double duration = shear_duration(/*window_start=*/120.0, /*shear_start=*/20.0);
  EXPECT_EQ(duration, 100.0);
  EXPECT_EQ(shear_duration(10.0, 20.0), 0.0);  // a window before the shear start: no strain
  const double gamma = local_strain(0.07, duration);  // 7
  EXPECT_TRUE(strain_reached(true, gamma, 5.0));     // kinematics count
  EXPECT_FALSE(strain_reached(true, gamma, 10.0));   // orientation does not yet
  EXPECT_TRUE(strain_reached(true, 10.0, 10.0));     // the threshold itself counts
  EXPECT_FALSE(strain_reached(false, gamma, 0.0));   // a slice without data never counts
  EXPECT_TRUE(strain_reached(true, 0.0, 0.0));       // threshold 0 accepts every slice with data
}

}  // namespace
}  // namespace rodflow::analysis
