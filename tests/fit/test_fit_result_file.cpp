// The fit result codec (fit/fit_result_file.h): the S a case is compared with (global value, or
// the mean of the collapse fit's slices with its standard error), and the JSON written for a fit
// on synthetic cases read back by the report's reader (report/fit_result.h) with the same values.
#include "rodflow/fit/fit_result_file.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fit/synthetic_cases.h"
#include "rodflow/report/fit_result.h"
#include "test_util.h"

namespace rodflow::fit {
namespace {

constexpr double kRoundOff = 1e-14;  // a mean and a standard error of three numbers

std::vector<CollapsePoint> points_with_S(int case_index, std::vector<double> S) {
  std::vector<CollapsePoint> out;
  for (double s : S) {
    CollapsePoint p;
    p.case_index = case_index;
    p.S = s;
    out.push_back(p);
  }
  return out;
}

TEST(FitResultFile, CaseOrderFromTheGlobalValue) {
  CaseProfile c;
  c.global_S = 0.4;
  c.global_S_err = 0.01;
  const auto e = case_order_estimate(c, points_with_S(0, {0.1, 0.2}), 0);
  EXPECT_EQ(e.S, 0.4);
  EXPECT_EQ(e.S_err, 0.01);
  EXPECT_EQ(e.source, "global");
}

TEST(FitResultFile, CaseOrderFromTheSliceMean) {
  CaseProfile c;  // no global S
  auto points = points_with_S(1, {0.2, 0.4, 0.6});
  const auto other = points_with_S(0, {5.0});
  points.insert(points.end(), other.begin(), other.end());
  const auto e = case_order_estimate(c, points, 1);
  EXPECT_EQ(e.source, "slice_mean");
  EXPECT_NEAR(e.S, 0.4, kRoundOff);
  // Standard error of the mean: sd (population) / sqrt(n - 1) = sqrt(0.08/3 / 2).
  EXPECT_NEAR(e.S_err, std::sqrt(0.08 / 3.0 / 2.0), kRoundOff);

  const auto one = case_order_estimate(c, points_with_S(0, {0.3}), 0);
  EXPECT_EQ(one.S, 0.3);
  EXPECT_TRUE(std::isnan(one.S_err));

  const auto none = case_order_estimate(c, points, 7);
  EXPECT_EQ(none.source, "none");
  EXPECT_TRUE(std::isnan(none.S));
}

TEST(FitResultFile, WrittenJsonReadsBack) {
  test::SyntheticSpec spec;
  CollapseFitOptions options;
  options.bootstrap_samples = 0;
  const FitRun run = run_collapse_fits(test::make_synthetic_cases(spec, 5), options);
  const FitRequest request{"planar", "none", "absolute", 1.0, 0.0, 0, 1};
  FitProvenance provenance{"0.test", "rodflow fit a b", "2026-12-17T00:00:00Z", std::nullopt, {}};
  rodflow::test::TempDir dir;
  write_fit_result(dir / "fit.json", fit_result_json(run, request, provenance));
  const report::FitResult back = report::read_fit_result(dir / "fit.json");
  const CollapseFitSummary& best = run.by_definition.front();
  EXPECT_EQ(back.b, best.b);
  EXPECT_EQ(back.b_err, best.b_err);
  EXPECT_EQ(back.summary, best.BriefReport());
  EXPECT_EQ(back.order_parameter, "planar");
  ASSERT_EQ(back.by_definition.size(), run.by_definition.size());
  ASSERT_EQ(back.cases.size(), run.cases.size());
  for (std::size_t i = 0; i < run.cases.size(); ++i) EXPECT_EQ(back.cases[i].name, run.cases[i].name);
  EXPECT_EQ(back.relations.size(), run.relations.size());
  EXPECT_EQ(back.command_line, "rodflow fit a b");
  EXPECT_EQ(back.ci_method, "jackknife-t");
  EXPECT_EQ(back.n_realisations, best.n_realisations);
  EXPECT_EQ(back.b_err_covariance, best.b_err_covariance);
  ASSERT_EQ(back.forms.size(), 3u);
  EXPECT_EQ(back.forms[0].alpha, "1 - S^b");
  EXPECT_EQ(back.forms[0].value, best.forms.forms[0].q);
  EXPECT_EQ(back.preferred_form, to_string(*best.forms.preferred));
}

TEST(FitResultFile, RealisationsAndSpheresReadBack) {
  test::SyntheticSpec spec;
  spec.n_cases = 4;
  auto cases = test::make_synthetic_cases(spec, 9);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    cases[i].group = i < 2 ? "A" : "B";
    cases[i].replica = static_cast<int>(i % 2) + 1;
  }
  CaseProfile sphere = cases[0];
  sphere.name = "R1.r1";
  sphere.group = "R1";
  sphere.aspect_ratio = 1.0;
  for (std::size_t i = 0; i < sphere.size(); ++i) sphere.omega_paper[i] = -0.49 * sphere.gdot[i];
  cases.push_back(sphere);
  const FitRun run = run_collapse_fits(cases, CollapseFitOptions{});
  const FitRequest request{"planar", "none", "absolute", 1.0, 0.0, 0, 1};
  FitProvenance provenance{"0.test", "rodflow fit", "2026-12-17T00:00:00Z", std::nullopt, {}};
  rodflow::test::TempDir dir;
  write_fit_result(dir / "fit.json", fit_result_json(run, request, provenance));
  const report::FitResult back = report::read_fit_result(dir / "fit.json");
  ASSERT_EQ(back.cases.size(), 5u);
  EXPECT_EQ(back.cases[1].group, "A");
  EXPECT_EQ(back.cases[1].replica, 2);
  EXPECT_EQ(back.cases[4].group, "R1");
  EXPECT_EQ(back.n_realisations, 4);  // the sphere is not a unit of b
  EXPECT_TRUE(back.spheres.available);
  EXPECT_NEAR(back.spheres.k, 0.49, 1e-12);  // exact data: round-off of a 12-point line fit
  EXPECT_EQ(back.spheres.n_realisations, 1);
  EXPECT_NE(back.summary.find("4 realisations of 2 cases"), std::string::npos) << back.summary;
}

}  // namespace
}  // namespace rodflow::fit
