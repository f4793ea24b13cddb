// The local-strain criterion (analysis/strain_criterion.h; paper Sec. II): gamma_k = gdot_k
// (t_window - t_shear), kinematics from gamma >= 5, orientation from gamma >= 10; the automatic
// thresholds (a given threshold is kept; the paper's is used when the largest strain reaches it,
// else half the largest strain) and the notice for the slices a threshold leaves out (every slice
// with data below it, with an option value that admits it; nothing when none is left out).
#include "rodflow/analysis/strain_criterion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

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

TEST(StrainCriterion, ThresholdsGivenPaperOrLoweredToTheRun) {
  const auto given = resolve_strain_threshold(3.0, kPaperStrainKinematic, 100.0);
  EXPECT_EQ(given.value, 3.0);
  EXPECT_EQ(given.source, StrainThresholdSource::kOption);
  const auto paper = resolve_strain_threshold(std::nullopt, kPaperStrainKinematic, 5.0);  // reached exactly
  EXPECT_EQ(paper.value, kPaperStrainKinematic);
  EXPECT_EQ(paper.source, StrainThresholdSource::kPaper);
  const auto lowered = resolve_strain_threshold(std::nullopt, kPaperStrainKinematic, 0.8);
  EXPECT_EQ(lowered.value, kAutoStrainFraction * 0.8);
  EXPECT_EQ(lowered.source, StrainThresholdSource::kRunLength);
  const auto none = resolve_strain_threshold(std::nullopt, kPaperStrainKinematic, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(none.value, 0.0);  // no slice with data: nothing to admit or refuse
}

TEST(StrainCriterion, NoticeNamesEachSliceLeftOutAndTheValueThatAdmitsIt) {
  const std::vector<double> z{1, 3, 5, 7}, strain{0.84, 0.3149, 0.05, 0.0};
  const std::vector<int> data{1, 1, 1, 0};  // the top slice has no data: never listed
  const StrainThreshold t = resolve_strain_threshold(std::nullopt, kPaperStrainKinematic, 0.84);
  const std::string n = excluded_slices_notice("kinematic", "--strain-kinematic", t, kPaperStrainKinematic, 0.84, z,
                                               strain, data);
  EXPECT_EQ(n.rfind("kinematic strain threshold 0.42 (auto: no slice reached the paper's 5; half the largest local "
                    "strain 0.84): admits 1 of 3 slices with data; below it: ",
                    0),
            0u)
      << n;
  EXPECT_NE(n.find("z = 3 d at strain 0.315 (--strain-kinematic 0.314 admits it)"), std::string::npos) << n;  // rounded down
  EXPECT_NE(n.find("z = 5 d at 0.05 (--strain-kinematic 0.05)"), std::string::npos) << n;
  EXPECT_EQ(n.find("z = 7"), std::string::npos) << n;
  // Every slice with data admitted: no notice.
  EXPECT_EQ(excluded_slices_notice("kinematic", "--strain-kinematic", {0.0, StrainThresholdSource::kOption},
                                   kPaperStrainKinematic, 0.84, z, strain, data),
            "");
}

}  // namespace
}  // namespace rodflow::analysis
