// The report's statements built from the fit result alone (report/fit_result.h): the fit line
// with the statistical and systematic parts combined in quadrature and the paper's values beside
// it, and the functional-form table and sentence. Reading the file back is tested in
// tests/fit/test_fit_result_file.cpp (written by the fit, read by the report).
#include "rodflow/report/fit_result.h"

#include <gtest/gtest.h>

namespace rodflow::report {
namespace {

FitResult fit_with(double b, double err) {
  FitResult f;
  f.b = b;
  f.b_err = err;
  f.ci_method = "jackknife-t";
  f.summary = "b = ...";
  return f;
}

TEST(ReportFitLine, StatisticalAndSystematicCombined) {
  const FitResult main = fit_with(2.31, 0.28);
  FitResult central = fit_with(2.41, 0.30), spline = fit_with(2.35, 0.29);
  // syst = (2.41 - 2.31)/2 = 0.05; combined sqrt(0.28^2 + 0.05^2) = 0.2844; 95% 2.31 -+ 0.5575;
  // paper 2.6 lies (2.6 - 2.31)/0.2844 = 1.02 combined errors above, 2.9 2.07.
  EXPECT_EQ(fit_line_with_systematics(main, "inslice",
                                      {{"central", central}, {"spline", spline}, {"inslice", main}}),
            "b = 2.31 ± 0.28 (stat., jackknife-t) ± 0.05 (syst., half the spread over 3 shear-rate derivatives) = "
            "2.31 ± 0.28 combined (95% 1.75–2.87); paper: 2.6 (CS, SS, SSH with gravity: +1.0 errors away), 2.9 (SS "
            "without gravity: +2.1)");
}

TEST(ReportFitLine, WithoutDerivativeFitsSaysSoAndFixedBIsTheSummary) {
  const std::string line = fit_line_with_systematics(fit_with(2.6, 0.1), "inslice", {});
  EXPECT_NE(line.find("syst. (shear-rate derivative) not evaluated"), std::string::npos) << line;
  EXPECT_NE(line.find("(95% 2.4–2.8)"), std::string::npos) << line;
  FitResult fixed = fit_with(2.6, 0);
  fixed.fixed_b = true;
  EXPECT_EQ(fit_line_with_systematics(fixed, "inslice", {}), "b = ...");
}

TEST(FunctionalFormsTable, TableAndSentence) {
  FitResult f = fit_with(2.6, 0.1);
  EXPECT_TRUE(functional_forms_table(f).rows.empty());
  EXPECT_EQ(functional_forms_sentence(f), "");
  auto row = [](std::string form, std::string alpha, std::string parameter, bool ok, double value, double error,
                double aic, double weight) {
    FormRow r;
    r.form = std::move(form);
    r.alpha = std::move(alpha);
    r.parameter = std::move(parameter);
    r.ok = ok;
    r.value = value;
    r.error = error;
    r.chi2 = aic - 2;
    r.aic = aic;
    r.aic_weight = weight;
    r.dof = 39;
    return r;
  };
  f.forms = {row("power", "1 - S^b", "b", true, 2.6, 0.1, 42.0, 0.88),
             row("complement", "(1 - S)^p", "p", true, 0.9, 0.05, 46.0, 0.12),
             row("linear", "1 - c S", "c", false, 0, 0, 0, 0)};
  f.preferred_form = "power";
  f.delta_aic_next = 4;
  const DataTable data = functional_forms_table(f);
  const Table t = data.display();
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0][1], "b = 2.60 ± 0.10");
  EXPECT_EQ(t.rows[0][6], "yes");
  EXPECT_EQ(t.rows[2][1], "did not converge");
  // The CSV: the parameter's name, value and error apart; nothing for the form that did not converge.
  const std::string csv = to_csv(data);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "alpha,parameter,value,value_err,chi2,dof,aic,akaike_weight,converged,preferred");
  EXPECT_NE(csv.find("\n1 - S^b,b,2.6,0.1,40,39,42,0.88,1,1\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n1 - c S,c,,,,39,,0,0,0\n"), std::string::npos) << csv;
  EXPECT_EQ(functional_forms_sentence(f), "The data prefer alpha = 1 - S^b (Akaike weight 0.88); alpha = (1 - S)^p: dAIC 4.");
  f.delta_aic_next = 1.5;
  EXPECT_EQ(functional_forms_sentence(f).rfind("The data do not single out one form (dAIC < 2); least AIC: alpha = 1 - S^b", 0),
            0u);
}

}  // namespace
}  // namespace rodflow::report
