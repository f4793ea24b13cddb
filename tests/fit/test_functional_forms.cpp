// The functional forms of the hampering factor (fit/functional_forms.h): on synthetic slices
// generated from each of alpha = 1 - S^b, (1 - S)^p and 1 - c S, that form has the least AIC
// and recovers its parameter; the Akaike weights sum to one.
#include "rodflow/fit/functional_forms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "rodflow/fit/collapse_fit.h"

namespace rodflow::fit {
namespace {

constexpr double kWeightSum = 1e-12;  // three exponentials normalised

// 6 realisations x 8 slices spanning S = 0.3 - 0.85 (where the forms differ), noise as stated.
std::vector<CollapsePoint> points_from(CollapseForm form, double q, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<CollapsePoint> points;
  for (int c = 0; c < 6; ++c)
    for (int i = 0; i < 8; ++i) {
      CollapsePoint p;
      p.case_index = c;
      p.slice = i;
      p.gdot = 0.05 + 0.05 * i;
      const double S = 0.3 + 0.11 * c - 0.05 * p.gdot;
      p.omega_err = 0.002;
      p.S_err = 0.005;
      p.omega = -hampering(form, S, q) * p.gdot / 2 + p.omega_err * unit(rng);
      p.S = S + p.S_err * unit(rng);
      points.push_back(p);
    }
  return points;
}

TEST(FunctionalForms, TheGeneratingFormWins) {
  const struct {
    CollapseForm form;
    double q;
  } truths[] = {{CollapseForm::kPower, 2.6}, {CollapseForm::kComplement, 0.8}, {CollapseForm::kLinear, 0.6}};
  for (const auto& t : truths) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const auto points = points_from(t.form, t.q, seed);
      std::vector<int> use(points.size());
      std::iota(use.begin(), use.end(), 0);
      const FormComparison c = compare_forms(points, use, ModelSettings{}, true);
      ASSERT_EQ(c.forms.size(), 3u);
      ASSERT_TRUE(c.preferred.has_value());
      EXPECT_EQ(*c.preferred, t.form) << to_string(t.form) << " seed " << seed;
      double total = 0;
      for (const FormFit& f : c.forms) {
        EXPECT_TRUE(f.ok) << to_string(f.form) << ": " << f.message;
        EXPECT_EQ(f.dof, 47);
        total += f.aic_weight;
        if (f.form == t.form) {
          EXPECT_LT(std::abs(f.q - t.q), 4 * f.q_err) << to_string(f.form);
          EXPECT_GT(f.aic_weight, 0.9) << to_string(f.form);  // the others are far off in chi2
          EXPECT_NEAR(f.aic, f.chi2 + 2, 1e-12);              // weighted: chi2 + 2 k, k = 1
        }
      }
      EXPECT_NEAR(total, 1.0, kWeightSum);
      EXPECT_TRUE(c.decisive()) << to_string(t.form) << " dAIC " << c.delta_aic_next;
    }
  }
}

TEST(FunctionalForms, NamesAndTooFewPoints) {
  EXPECT_STREQ(form_formula(CollapseForm::kComplement), "(1 - S)^p");
  EXPECT_STREQ(form_parameter(CollapseForm::kLinear), "c");
  const auto points = points_from(CollapseForm::kPower, 2.6, 4);
  const FormComparison c = compare_forms(points, {0}, ModelSettings{}, true);
  EXPECT_FALSE(c.preferred.has_value());
  for (const FormFit& f : c.forms) EXPECT_FALSE(f.ok);
}

}  // namespace
}  // namespace rodflow::fit
