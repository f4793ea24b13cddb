// The global collapse fit of the paper's Eq. 2 (collapse_fit.h) on synthetic cases with a known
// exponent b: recovery inside the interval, interval coverage over seeds, the interval over
// realisations (jackknife-t, bootstrap-t, the covariance fallback for one realisation), spheres
// left out of b, the drift test's slices, and the options (fixed b, robust losses, relative and
// log residuals, the three S definitions). The coverage on campaign-shaped data with replicas is
// tests/fit/test_collapse_coverage.cpp.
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
  EXPECT_EQ(s.ci_method, CiMethod::kJackknifeT);
  EXPECT_EQ(s.n_realisations, 8);
  EXPECT_EQ(s.n_groups, 8);  // no group recorded: each case is its own
  EXPECT_EQ(s.ci_dof, 7);
  // One data set: the truth within 3 standard errors. (Whether the 95% interval holds the truth
  // is a 1-in-20 coin per data set; its rate is what IntervalCoverageOverSeeds tests.)
  EXPECT_LT(std::abs(s.b - spec.b), 3 * s.b_err);
  EXPECT_GT(s.b_err, 0);
  // One method: the interval is b ± t se, and the printed ± its half-width / 1.96.
  constexpr double kRoundOff = 1e-12;  // a few operations on O(1) doubles
  EXPECT_NEAR(s.ci95[1] - s.b, s.t_quantile * s.b_se, kRoundOff);
  EXPECT_NEAR(s.b - s.ci95[0], s.t_quantile * s.b_se, kRoundOff);
  EXPECT_NEAR(s.b_err * stats::kNormalQuantile95TwoSided, s.ci95[1] - s.b, kRoundOff);
  // The jackknife se agrees with the covariance error within a factor 3 (8 realisations
  // estimate a spread to ~25%; the data have no scatter beyond the stated errors).
  EXPECT_GT(s.b_se, s.b_err_covariance / 3);
  EXPECT_LT(s.b_se, s.b_err_covariance * 3);
  for (const auto& c : s.cases) EXPECT_TRUE(std::isfinite(c.b_without)) << c.name;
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
  // 50 synthetic data sets without scatter between cases: the 95% intervals (jackknife-t over the
  // 8 cases) should contain the true b about 47.5 times, and so should b ± 1.96 x the covariance
  // error (the stated errors are the whole noise here). Accept 42-50 (84%; the binomial sd at 0.95
  // is 1.5 of 50): an interval from errors off by a factor 2 (covers ~68%) or of zero width fails;
  // the rms pull bounds (covariance error) catch an error scale off by more than a third.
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
    covered_covariance += std::abs(s.b - spec.b) <= 1.959963984540054 * s.b_err_covariance;
    pull2 += (s.b - spec.b) * (s.b - spec.b) / (s.b_err_covariance * s.b_err_covariance);
  }
  std::printf("coverage over %d seeds: jackknife-t %d, covariance %d; rms pull %.3f\n", seeds, covered_bootstrap,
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
  EXPECT_EQ(fitted.ci_method, CiMethod::kJackknifeT);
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
  // Spheres carry no information on b: not in the points, dof or resampling units.
  EXPECT_EQ(s.n_points, 8 * 12 - 1);
  EXPECT_EQ(s.n_sphere_points, 12);
  EXPECT_EQ(s.dof, 8 * 12 - 2);
  EXPECT_EQ(s.n_realisations, 8);
  EXPECT_EQ(s.n_excluded, 1);
  EXPECT_LT(s.cases.back().residual_rms, 1e-9);  // S = 0 spheres sit exactly on -gdot/2
  EXPECT_TRUE(std::isnan(s.cases.back().b_without));
  EXPECT_LT(std::abs(s.b - spec.b), 3 * s.b_err);
  // Their k against 1/2: exactly 1/2 here (omega = -gdot/2 without noise), one realisation.
  ASSERT_EQ(s.spheres.realisations.size(), 1u);
  EXPECT_EQ(s.spheres.method, "slope");
  EXPECT_NEAR(s.spheres.k, 0.5, 1e-12);  // exact data: round-off of a 12-point fit
  // Adding or removing spheres does not move b.
  cases.pop_back();
  EXPECT_NEAR(CollapseFit(quick_options(0)).compute(cases).b, s.b, 1e-9);  // reweighting tolerance
}

TEST(CollapseFit, DriftingSlicesAreLeftOutUnlessKept) {
  SyntheticSpec spec;
  auto cases = make_synthetic_cases(spec, 14);
  cases[2].steady_ok.assign(cases[2].size(), 1);
  cases[2].S_drift_z.assign(cases[2].size(), 0.5);
  cases[2].k_drift_z.assign(cases[2].size(), CaseProfile::kUnknown);
  cases[2].steady_ok[0] = cases[2].steady_ok[3] = 0;
  cases[2].S_drift_z[0] = cases[2].S_drift_z[3] = 3.0;  // flagged
  cases[2].omega_paper[0] = 0;  // a drifting slice with nonsense in it
  cases[2].steady_ok[5] = 0;    // not tested (both z missing): kept, counted in a note
  cases[2].S_drift_z[5] = CaseProfile::kUnknown;
  const CollapseFitSummary s = CollapseFit(quick_options(0)).compute(cases);
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.n_points, 8 * 12 - 2);
  EXPECT_EQ(s.n_excluded, 2);
  EXPECT_EQ(s.n_drifting, 2);
  EXPECT_NE(s.FullReport().find("--keep-drifting"), std::string::npos);
  EXPECT_NE(s.FullReport().find("1 slice(s) used could not be drift-tested"), std::string::npos) << s.FullReport();
  CollapseFitOptions keep = quick_options(0);
  keep.keep_drifting = true;
  const CollapseFitSummary k = CollapseFit(keep).compute(cases);
  EXPECT_EQ(k.n_points, 8 * 12);
  EXPECT_EQ(k.n_drifting, 0);
  EXPECT_GT(k.chi2_dof, s.chi2_dof);  // the nonsense slice is in
}

TEST(CollapseFit, RealisationsOfAGroupAreUnitsAndBootstrapTAgrees) {
  SyntheticSpec spec;
  spec.n_cases = 6;
  auto cases = make_synthetic_cases(spec, 31);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    cases[i].group = "g" + std::to_string(i / 2);
    cases[i].replica = static_cast<int>(i % 2) + 1;
  }
  CollapseFitOptions jack = quick_options(0);
  const CollapseFitSummary j = CollapseFit(jack).compute(cases);
  ASSERT_TRUE(j.ok);
  EXPECT_EQ(j.n_realisations, 6);
  EXPECT_EQ(j.n_groups, 3);
  EXPECT_NE(j.BriefReport().find("jackknife-t over 6 realisations"), std::string::npos) << j.BriefReport();
  EXPECT_NE(j.BriefReport().find("in 6 realisations of 3 cases"), std::string::npos) << j.BriefReport();
  CollapseFitOptions boot = quick_options(400);
  boot.interval = CiMethod::kBootstrapT;
  const CollapseFitSummary b = CollapseFit(boot).compute(cases);
  ASSERT_TRUE(b.ok);
  EXPECT_EQ(b.ci_method, CiMethod::kBootstrapT);
  EXPECT_EQ(b.b, j.b);
  // Two estimates of one spread from 6 units: within a factor 2.
  EXPECT_GT(b.b_se, j.b_se / 2);
  EXPECT_LT(b.b_se, j.b_se * 2);
  EXPECT_NEAR(b.ci95[1] - b.b, b.t_quantile * b.b_se, 1e-12);  // round-off
}

TEST(CollapseFit, SingleRealisationFallsBackToTheCovarianceAndSaysSo) {
  // One realisation cannot estimate the scatter between runs: the interval is the covariance's
  // (was: a bootstrap over its slices, which took them as independent without saying so).
  SyntheticSpec spec;
  spec.n_cases = 1;
  spec.S_lo = 0.8;
  spec.slices = 30;
  spec.errors = false;
  const auto cases = make_synthetic_cases(spec, 12);
  const CollapseFitSummary s = CollapseFit(quick_options(100)).compute(cases);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_FALSE(s.weighted);
  EXPECT_EQ(s.ci_method, CiMethod::kCovariance);
  EXPECT_EQ(s.b_err, s.b_err_covariance_scaled);
  bool said = false;
  for (const auto& n : s.notes) said = said || n.find("one realisation") != std::string::npos;
  EXPECT_TRUE(said);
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
  EXPECT_NE(r.find("jackknife-t"), std::string::npos);
  EXPECT_NE(r.find("diagnostic: Ceres covariance"), std::string::npos);
  EXPECT_NE(r.find("functional forms"), std::string::npos);
}

TEST(FitTypes, StringsRoundTrip) {
  // OrderParameter is analysis's enum (tests/analysis/test_orientation.cpp).
  for (CiMethod m : {CiMethod::kJackknifeT, CiMethod::kBootstrapT, CiMethod::kCovariance, CiMethod::kFixed}) {
    CiMethod q = CiMethod::kFixed;
    ASSERT_TRUE(from_string(to_string(m), &q));
    EXPECT_EQ(m, q);
  }
  for (CollapseForm f : kAllCollapseForms) {
    CollapseForm q = CollapseForm::kLinear;
    ASSERT_TRUE(from_string(to_string(f), &q));
    EXPECT_EQ(f, q);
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
  s.ci_method = CiMethod::kJackknifeT;
  s.chi2_dof = 1.3;
  s.n_realisations = 12;
  s.n_groups = 4;
  s.n_points = 143;
  EXPECT_EQ(s.BriefReport(),
            "b = 2.61 ± 0.05 (95% CI 2.50–2.72, jackknife-t over 12 realisations), chi2/dof 1.3, 143 points in 12 "
            "realisations of 4 cases");
  EXPECT_EQ(format_value_error(2.6123, 0.023), "2.612 ± 0.023");
}

}  // namespace
}  // namespace rodflow::fit
