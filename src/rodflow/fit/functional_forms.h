// Which hampering law the data prefer (issue: "test the functional form"): the paper's Eq. 2,
// alpha = 1 - S^b, against alpha = (1 - S)^p and alpha = 1 - c S (collapse_model.h), each with
// one parameter, fitted on the same slices as b (spheres left out: every form gives alpha = 1 at
// S = 0) with the same residual definition, loss and effective-variance weights. Each form is
// scored by Akaike's criterion, AIC = chi2 + 2 k (k = 1 parameter) for a weighted fit, where chi2
// is -2 ln L up to a constant shared by the forms; n ln(chi2/n) + 2 k for an unweighted one. The
// Akaike weight of form i is exp(-dAIC_i / 2) / sum_j exp(-dAIC_j / 2), dAIC_i = AIC_i - min AIC:
// the relative likelihood that the form is the best of the three. The form with the least AIC is
// the one the data prefer. chi2 here holds the slice errors as stated: a realisation scatter
// they leave out inflates every chi2 alike and flattens the weights' contrast only through it.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "rodflow/fit/collapse_model.h"

namespace rodflow::fit {

struct FormFit {
  CollapseForm form = CollapseForm::kPower;
  bool ok = false;
  std::string message;  // Ceres's, or why not ok
  double q = std::numeric_limits<double>::quiet_NaN();      // b, p or c
  double q_err = std::numeric_limits<double>::quiet_NaN();  // Ceres covariance (x chi2/dof unweighted)
  double chi2 = std::numeric_limits<double>::quiet_NaN();
  int n_points = 0, dof = 0;
  double chi2_dof = std::numeric_limits<double>::quiet_NaN();
  double aic = std::numeric_limits<double>::quiet_NaN();
  double aic_weight = std::numeric_limits<double>::quiet_NaN();
};

struct FormComparison {
  std::vector<FormFit> forms;             // power, complement, linear
  std::optional<CollapseForm> preferred;  // least AIC among the forms that converged
  // AIC of the runner-up minus the least (NaN with fewer than two converged forms). Below 2 the
  // data support the runner-up about as well (Burnham & Anderson, Model Selection and Multimodel
  // Inference, 2002, Sec. 2.6): the preference is not decisive.
  double delta_aic_next = std::numeric_limits<double>::quiet_NaN();
  bool decisive() const { return preferred && delta_aic_next >= 2; }
};

// The three forms on points[use[k]] with base's residual, loss, bounds and solver (base.form is
// ignored); weighted as the collapse fit decided.
FormComparison compare_forms(const std::vector<CollapsePoint>& points, const std::vector<int>& use,
                             const ModelSettings& base, bool weighted);

// The parameter's name in the form's formula: b, p or c.
const char* form_parameter(CollapseForm form);
// "1 - S^b", "(1 - S)^p", "1 - c S".
const char* form_formula(CollapseForm form);

}  // namespace rodflow::fit
