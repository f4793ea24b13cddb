// The global collapse fit of the paper's Eq. 2 (collapse_fit.h) on synthetic cases with a known
// exponent b: recovery inside the interval, interval coverage over seeds, and the options
// (fixed b, robust losses, relative and log residuals, the three S definitions).
#include "rodflow/fit/collapse_fit.h"

#include <cmath>

#include "fit/synthetic_cases.h"
#include "rodflow/common/error.h"
#include "rodflow/stats/bootstrap.h"
#include "test_util.h"

namespace rodflow::fit {
namespace {

constexpr double kChi2Dof = 0.45;  // chi2/dof of ~95 dof: 1 +- 0.15 (1 sd); 3 sd

using test::make_synthetic_cases;
using test::SyntheticSpec;

CollapseFitOptions quick_options(int bootstrap = 200) {
  CollapseFitOptions o;
  o.bootstrap_samples = bootstrap;
  o.seed = 11;
  return o;
}

TEST(CollapseFit, RecoversKnownBInsideItsInterval) {
  SyntheticSpec spec;
  const auto cases = make_synthetic_cases(spec, 42);
  const CollapseFitSummary s = CollapseFit(quick_options()).compute(cases);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_TRUE(s.weighted);
  EXPECT_EQ(s.n_cases, 8);
  EXPECT_EQ(s.n_points, 8 * 12);
  EXPECT_EQ(s.ci_method, CiMethod::kBootstrapCases);
  // One data set: the truth within 3 standard errors. (Whether the 95% interval holds the truth
  // is a 1-in-20 coin per data set; its rate is what IntervalCoverageOverSeeds tests.)
  EXPECT_LT(std::abs(s.b - spec.b), 3 * s.b_err);
  EXPECT_GT(s.b_err, 0);
  // The interval brackets the estimate, and its width agrees with the covariance's
  // 2 x 1.96 b_err within a factor 3 (8 resampled cases estimate a spread to ~30%).
  EXPECT_LT(s.ci95[0], s.b);
  EXPECT_GT(s.ci95[1], s.b);
  const double width = s.ci95[1] - s.ci95[0], nominal = 2 * stats::kNormalQuantile95TwoSided * s.b_err;
  EXPECT_GT(width, nominal / 3);
  EXPECT_LT(width, nominal * 3);
  EXPECT_EQ(s.bootstrap_used, 200);
  // Errors equal the noise: chi2/dof of 95 dof is 1 +- 0.15 (1 sd); allow 3 sd.
  EXPECT_NEAR(s.chi2_dof, 1.0, kChi2Dof);
  EXPECT_GT(s.reweighting_iterations, 1);  // sigma depends on b through the S error
  ASSERT_EQ(s.cases.size(), 8u);
  for (const auto& c : s.cases) {
    EXPECT_EQ(c.n_points, 12);
    EXPECT_GT(c.residual_rms, 0.2);  // unit-variance residuals: rms of 12 is ~1
    EXPECT_LT(c.residual_rms, 2.5);
  }
  std::printf("b = %.4f +- %.4f, CI [%.4f, %.4f], bootstrap sd %.4f, chi2/dof %.3f\n", s.b, s.b_err, s.ci95[0],
              s.ci95[1], s.bootstrap_sd, s.chi2_dof);
}

TEST(CollapseFit, IntervalCoverageOverSeeds) {
  // 50 synthetic data sets: the 95% intervals should contain the true b about 47.5 times.
  // The percentile bootstrap over 8 cases undercovers a little (few resampling units: measured
  // over 100 other seeds, 88-89% for 6 and 8 cases, 93% for 16; b +- 1.96 b_err covers 95-96%).
  // Accept 42-50 (84%; the binomial sd at 0.9 is 2.1 of 50) — a broken interval, e.g. one from
  // errors off by a factor 2 (covers ~68% or ~99.99%) or a bootstrap that refits the full data
  // each time (zero width), fails; the rms pull bounds catch an error scale off by more than a third.
  SyntheticSpec spec;
  int covered_bootstrap = 0, covered_covariance = 0;
  double pull2 = 0;
  const int seeds = 50;
  for (int seed = 0; seed < seeds; ++seed) {
    const auto cases = make_synthetic_cases(spec, 500 + seed);
    CollapseFitOptions o = quick_options(100);
    o.seed = 900 + seed;
    const CollapseFitSummary s = CollapseFit(o).compute(cases);
    ASSERT_TRUE(s.ok) << s.message;
    covered_bootstrap += s.ci95[0] <= spec.b && spec.b <= s.ci95[1];
    covered_covariance += std::abs(s.b - spec.b) <= 1.959963984540054 * s.b_err;
    pull2 += (s.b - spec.b) * (s.b - spec.b) / (s.b_err * s.b_err);
  }
  std::printf("coverage over %d seeds: bootstrap %d, covariance %d; rms pull %.3f\n", seeds, covered_bootstrap,
              covered_covariance, std::sqrt(pull2 / seeds));
  EXPECT_GE(covered_bootstrap, 42);
  EXPECT_GE(covered_covariance, 42);
  // rms pull of 50 unit normals: 1 +- 0.1; 0.7-1.35 is ~3 sd.
  EXPECT_GT(std::sqrt(pull2 / seeds), 0.7);
  EXPECT_LT(std::sqrt(pull2 / seeds), 1.35);
}

TEST(CollapseFit, FixedBEvaluatesWithoutFitting) {
  SyntheticSpec spec;
  const auto cases = make_synthetic_cases(spec, 7);
  CollapseFitOptions o = quick_options(0);
  o.fixed_b = 2.6;
  const CollapseFitSummary at_truth = CollapseFit(o).compute(cases);
  ASSERT_TRUE(at_truth.ok);
  EXPECT_TRUE(at_truth.fixed);
  EXPECT_EQ(at_truth.b, 2.6);
  EXPECT_EQ(at_truth.dof, at_truth.n_points);
  EXPECT_NEAR(at_truth.chi2_dof, 1.0, kChi2Dof);
  o.fixed_b = 1.5;  // far from the truth: the collapse is visibly worse
  const CollapseFitSummary wrong = CollapseFit(o).compute(cases);
  EXPECT_GT(wrong.chi2_dof, 5 * at_truth.chi2_dof);
  // The fitted b minimises chi2, so its chi2 is below the fixed-b evaluation at the truth.
  const CollapseFitSummary fitted = CollapseFit(quick_options(0)).compute(cases);
  EXPECT_LE(fitted.chi2, at_truth.chi2 + 1e-9);
  EXPECT_EQ(fitted.ci_method, CiMethod::kCovariance);
}

TEST(CollapseFit, RobustLossResistsOutliers) {
  SyntheticSpec spec;
  auto cases = make_synthetic_cases(spec, 21);
  // Corrupt the high-order case (it carries most of the information on b): 3 slices spin
  // at the sphere rate.
  for (int i = 0; i < 3; ++i) cases[7].omega_paper[static_cast<std::size_t>(i)] = -cases[7].gdot[static_cast<std::size_t>(i)] / 2;
  CollapseFitOptions plain = quick_options(0);
  const double b_plain = CollapseFit(plain).compute(cases).b;
  for (LossKind loss : {LossKind::kHuber, LossKind::kCauchy}) {
    CollapseFitOptions robust = plain;
    robust.loss = loss;
    robust.loss_scale = 2.0;
    const CollapseFitSummary s = CollapseFit(robust).compute(cases);
    ASSERT_TRUE(s.ok) << to_string(loss);
    EXPECT_LT(std::abs(s.b - spec.b), std::abs(b_plain - spec.b)) << to_string(loss);
    EXPECT_EQ(s.loss, loss);
  }
}

TEST(CollapseFit, RelativeAndLogResidualsRecoverB) {
  SyntheticSpec spec;
  spec.omega_noise = 0.001;
  const auto cases = make_synthetic_cases(spec, 5);
  for (ResidualKind kind : {ResidualKind::kRelative, ResidualKind::kLog}) {
    CollapseFitOptions o = quick_options(0);
    o.residual = kind;
    const CollapseFitSummary s = CollapseFit(o).compute(cases);
    ASSERT_TRUE(s.ok) << to_string(kind) << ": " << s.message;
    EXPECT_LT(std::abs(s.b - spec.b), 3 * s.b_err) << to_string(kind) << " b = " << s.b << " +- " << s.b_err;
    EXPECT_EQ(s.weighted, kind == ResidualKind::kLog);
  }
}

TEST(CollapseFit, EachDefinitionGetsItsOwnB) {
  SyntheticSpec spec;
  spec.truth = OrderParameter::kDirector3d;
  const auto cases = make_synthetic_cases(spec, 9);
  CollapseFitOptions o = quick_options(0);
  o.order_parameter = OrderParameter::kDirector3d;
  const auto all = fit_by_definition(cases, o);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].order_parameter, OrderParameter::kDirector3d);  // the chosen one first
  EXPECT_LT(std::abs(all[0].b - spec.b), 3 * all[0].b_err);
  // planar S is shifted up by 0.1: a larger b is needed for the same alpha.
  const auto& planar = all[1].order_parameter == OrderParameter::kPlanar ? all[1] : all[2];
  EXPECT_GT(planar.b, spec.b + 0.3);
}

TEST(CollapseFit, MissingDefinitionIsADataErrorAndUnlabelledSIsUsed) {
  SyntheticSpec spec;
  auto cases = make_synthetic_cases(spec, 3);
  for (auto& c : cases) {
    for (auto& col : c.S_by) col.clear();
    for (auto& col : c.S_by_err) col.clear();
  }
  CollapseFitOptions o = quick_options(0);
  o.order_parameter = OrderParameter::kQtensor;
  EXPECT_THROW(CollapseFit(o).compute(cases), DataError);  // S is declared planar
  for (auto& c : cases) c.s_definition.clear();
  const CollapseFitSummary s = CollapseFit(o).compute(cases);
  ASSERT_TRUE(s.ok);
  EXPECT_FALSE(s.notes.empty());
  EXPECT_EQ(fit_by_definition(cases, o).size(), 1u);  // no per-definition columns: only the chosen
}

TEST(CollapseFit, SpheresTakeZeroOrderAndFlagsFilterSlices) {
  SyntheticSpec spec;
  auto cases = make_synthetic_cases(spec, 4);
  CaseProfile sphere = cases[0];
  sphere.name = "spheres";
  sphere.aspect_ratio = 1.0;
  for (std::size_t i = 0; i < sphere.size(); ++i) sphere.omega_paper[i] = -sphere.gdot[i] / 2;
  cases.push_back(sphere);
  cases[1].orientation_ok.assign(cases[1].size(), 1);
  cases[1].orientation_ok[0] = 0;
  cases[1].S_by[0][0] = 5.0;  // garbage in a slice that is not orientation-ok
  const CollapseFitSummary s = CollapseFit(quick_options(0)).compute(cases);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.n_points, 9 * 12 - 1);
  EXPECT_EQ(s.n_excluded, 1);
  EXPECT_LT(s.cases.back().residual_rms, 1e-9);  // S = 0 spheres sit exactly on -gdot/2
  EXPECT_LT(std::abs(s.b - spec.b), 3 * s.b_err);
}

TEST(CollapseFit, SingleCaseBootstrapsSlicesAndUnweightedScalesErrors) {
  SyntheticSpec spec;
  spec.n_cases = 1;
  spec.S_lo = 0.8;
  spec.slices = 30;
  spec.errors = false;
  const auto cases = make_synthetic_cases(spec, 12);
  const CollapseFitSummary s = CollapseFit(quick_options(100)).compute(cases);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_FALSE(s.weighted);
  EXPECT_EQ(s.ci_method, CiMethod::kBootstrapSlices);
  // Unweighted: b_err from the scatter, comparable to the bootstrap sd (within a factor 2).
  EXPECT_GT(s.b_err, 0.5 * s.bootstrap_sd);
  EXPECT_LT(s.b_err, 2.0 * s.bootstrap_sd);
  EXPECT_LT(std::abs(s.b - spec.b), 4 * s.b_err);
}

TEST(CollapseFit, OptionsValidation) {
  std::string why;
  CollapseFitOptions o;
  EXPECT_TRUE(o.IsValid(&why));
  o.bootstrap_samples = 10;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("bootstrap"), std::string::npos);
  o = {};
  o.fixed_b = -1;
  EXPECT_FALSE(o.IsValid(&why));
  o = {};
  o.initial_b = 500;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_THROW(CollapseFit{o}, UsageError);
}

TEST(CollapseFit, TooFewPointsIsNotOk) {
  SyntheticSpec spec;
  spec.n_cases = 1;
  auto cases = make_synthetic_cases(spec, 1);
  cases[0].kinematic_ok.assign(cases[0].size(), 0);
  const CollapseFitSummary s = CollapseFit(quick_options(0)).compute(cases);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.BriefReport().find("fit failed"), std::string::npos);
}

TEST(CollapseFit, FullReportListsCasesAndNotes) {
  SyntheticSpec spec;
  spec.n_cases = 3;
  const CollapseFitSummary s = CollapseFit(quick_options(50)).compute(make_synthetic_cases(spec, 8));
  ASSERT_TRUE(s.ok);
  const std::string r = s.FullReport();
  EXPECT_NE(r.find(s.BriefReport()), std::string::npos);
  for (const auto& c : s.cases) EXPECT_NE(r.find(c.name), std::string::npos);
  EXPECT_NE(r.find("bootstrap: "), std::string::npos);
}

TEST(FitTypes, StringsRoundTrip) {
  // OrderParameter is analysis's enum (tests/analysis/test_orientation.cpp).
  for (CiMethod m : {CiMethod::kBootstrapCases, CiMethod::kBootstrapSlices, CiMethod::kCovariance, CiMethod::kFixed}) {
    CiMethod q = CiMethod::kFixed;
    ASSERT_TRUE(from_string(to_string(m), &q));
    EXPECT_EQ(m, q);
  }
  LossKind l = LossKind::kNone;
  EXPECT_TRUE(from_string("cauchy", &l));
  EXPECT_EQ(l, LossKind::kCauchy);
  EXPECT_FALSE(from_string("Cauchy", &l));  // words are exact
  ResidualKind r = ResidualKind::kAbsolute;
  EXPECT_TRUE(from_string("log", &r));
  EXPECT_EQ(r, ResidualKind::kLog);
  EXPECT_FALSE(from_string("squared", &r));
  EXPECT_EQ(r, ResidualKind::kLog);  // untouched on failure
}

TEST(CollapseFit, BriefReportFormat) {
  CollapseFitSummary s;
  s.ok = true;
  s.b = 2.6123;
  s.b_err = 0.0512;
  s.ci95 = {2.5012, 2.7188};
  s.chi2_dof = 1.3;
  s.n_cases = 12;
  s.n_points = 143;
  EXPECT_EQ(s.BriefReport(), "b = 2.61 ± 0.05 (95% CI 2.50–2.72), chi2/dof 1.3, 12 cases, 143 points");
  EXPECT_EQ(format_value_error(2.6123, 0.023), "2.612 ± 0.023");
}

}  // namespace
}  // namespace rodflow::fit
