// The analysis options and setup enums (analysis/analysis_options.h): every word round-trips,
// unknown words are refused without touching the target, the file's window sentences parse back,
// and IsValid names the offending field.
#include "rodflow/analysis/analysis_options.h"

#include <gtest/gtest.h>

#include <limits>

namespace rodflow::analysis {
namespace {

template <class E>
void expect_round_trip(std::initializer_list<E> all) {
  for (E e : all) {
    E parsed = *all.begin() == e ? *(all.end() - 1) : *all.begin();
    ASSERT_TRUE(from_string(to_string(e), &parsed)) << to_string(e);
    EXPECT_EQ(parsed, e);
  }
  E untouched = *all.begin();
  EXPECT_FALSE(from_string("no such word", &untouched));
  EXPECT_EQ(untouched, *all.begin());
}

TEST(AnalysisOptions, EnumWordsRoundTrip) {
  expect_round_trip({DerivativeMethod::kInSlice, DerivativeMethod::kCentral, DerivativeMethod::kSpline});
  expect_round_trip({ShearStartSource::kOption, ShearStartSource::kScene, ShearStartSource::kWallMotion,
                     ShearStartSource::kFirstFrame});
  expect_round_trip({StrainThresholdSource::kOption, StrainThresholdSource::kPaper, StrainThresholdSource::kRunLength});
  expect_round_trip({WindowSource::kOption, WindowSource::kAutoStrain, WindowSource::kAutoMidpoint});
  expect_round_trip({DriveVelocitySource::kDrivingWall, DriveVelocitySource::kSceneVTilde, DriveVelocitySource::kUnknown});
  EXPECT_EQ(to_string(ShearStartSource::kFirstFrame), "first frame");
  EXPECT_EQ(to_string(StrainThresholdSource::kRunLength), "auto (run length)");
}

TEST(AnalysisOptions, WindowSentencesParseBack) {
  for (WindowSource s : {WindowSource::kOption, WindowSource::kAutoStrain, WindowSource::kAutoMidpoint}) {
    const std::string text = window_source_description(s, 10.0);
    WindowSource parsed = WindowSource::kOption;
    ASSERT_TRUE(from_string(text, &parsed)) << text;
    EXPECT_EQ(parsed, s) << text;
  }
  EXPECT_EQ(window_source_description(WindowSource::kAutoStrain, 10.0), "auto (global strain 10.000000)");
}

TEST(AnalysisOptions, IsValidNamesTheField) {
  std::string why;
  EXPECT_TRUE(AnalysisOptions{}.IsValid(&why));
  AnalysisOptions o;
  o.slice = -2;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why.rfind("slice ", 0), 0u) << why;
  o = AnalysisOptions{};
  o.theta_bins = 7;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why.rfind("theta_bins ", 0), 0u) << why;
  o = AnalysisOptions{};
  o.window_start = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why.rfind("window_start ", 0), 0u) << why;
  o = AnalysisOptions{};
  o.shear_start = 7.0;  // set and finite
  EXPECT_TRUE(o.IsValid(&why));
  o = AnalysisOptions{};
  EXPECT_FALSE(o.strain_kinematic.has_value());  // automatic by default
  o.strain_orientation = -1.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why.rfind("strain_orientation ", 0), 0u) << why;
  o = AnalysisOptions{};
  o.replica = 2;  // a replica of nothing
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why.rfind("replica ", 0), 0u) << why;
  o.group = "cs_R2";
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.replica = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why.rfind("replica ", 0), 0u) << why;
  o = AnalysisOptions{};
  o.group = "cs_R2";  // a group without a replica number is allowed (replica 0: not a replica)
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.group = "two\nlines";
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_EQ(why.rfind("group ", 0), 0u) << why;
}

}  // namespace
}  // namespace rodflow::analysis
