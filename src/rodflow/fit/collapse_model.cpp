// The hampering laws, slice residuals and the reweighted Ceres solve (collapse_model.h).
#include "rodflow/fit/collapse_model.h"

#include <ceres/ceres.h>

#include <cmath>
#include <memory>

#include "rodflow/fit/collapse_fit.h"

namespace rodflow::fit {
namespace {

// alpha(S; q) for any scalar type of q (Ceres jets); S is data.
template <class T>
T alpha_of(CollapseForm form, double S, const T& q) {
  using std::exp;
  switch (form) {
    case CollapseForm::kPower: return S <= 0 ? T(1.0) : T(1.0) - exp(q * std::log(S));
    case CollapseForm::kComplement: return S >= 1 ? T(0.0) : exp(q * std::log(1 - S));
    case CollapseForm::kLinear: return T(1.0) - q * S;
  }
  return T(1.0);
}

struct CollapseResidual {
  double gdot, omega, S, sigma;
  CollapseForm form;
  ResidualKind kind;

  template <class T>
  bool operator()(const T* const q, T* residual) const {
    using std::log;
    const T model = -alpha_of(form, S, q[0]) * (gdot / 2);
    switch (kind) {
      case ResidualKind::kAbsolute: residual[0] = (omega - model) / sigma; break;
      case ResidualKind::kRelative: residual[0] = (omega - model) / (gdot / 2); break;
      case ResidualKind::kLog: residual[0] = (std::log(-omega) - log(-model)) / sigma; break;
    }
    return true;
  }
};

ceres::LossFunction* make_loss(LossKind kind, double scale) {
  switch (kind) {
    case LossKind::kNone: return nullptr;
    case LossKind::kHuber: return new ceres::HuberLoss(scale);
    case LossKind::kCauchy: return new ceres::CauchyLoss(scale);
  }
  return nullptr;
}

}  // namespace

double hampering(CollapseForm form, double S, double q) { return alpha_of(form, S, q); }

double hampering_slope(CollapseForm form, double S, double q) {
  switch (form) {
    case CollapseForm::kPower: return S > 0 ? -q * std::pow(S, q - 1) : 0.0;
    case CollapseForm::kComplement: return S < 1 ? -q * std::pow(1 - S, q - 1) : 0.0;
    case CollapseForm::kLinear: return -q;
  }
  return 0.0;
}

double slice_sigma(const CollapsePoint& p, double q, const ModelSettings& m, bool weighted) {
  if (!weighted || m.residual == ResidualKind::kRelative) return 1.0;
  const double alpha = hampering(m.form, p.S, q);
  const double model = -alpha * p.gdot / 2;
  const double dm_dS = p.S_err > 0 ? -hampering_slope(m.form, p.S, q) * p.gdot / 2 : 0.0;
  const double dm_dgdot = -alpha / 2;
  const double var_model = dm_dS * dm_dS * p.S_err * p.S_err + dm_dgdot * dm_dgdot * p.gdot_err * p.gdot_err;
  if (m.residual == ResidualKind::kLog)
    return std::sqrt(p.omega_err * p.omega_err / (p.omega * p.omega) + var_model / (model * model));
  return std::sqrt(p.omega_err * p.omega_err + var_model);
}

double slice_residual(const CollapsePoint& p, double q, double sigma, const ModelSettings& m) {
  const CollapseResidual f{p.gdot, p.omega, p.S, sigma, m.form, m.residual};
  double r = 0;
  f(&q, &r);
  return r;
}

CollapseSolve solve_collapse(const std::vector<CollapsePoint>& points, const std::vector<int>& use,
                             const ModelSettings& m, bool weighted, double start_q) {
  CollapseSolve out;
  double q = start_q;
  std::vector<double> sigma(use.size());
  for (int it = 0; it < m.max_reweighting_iterations; ++it) {
    for (std::size_t k = 0; k < use.size(); ++k) sigma[k] = slice_sigma(points[use[k]], q, m, weighted);
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    std::unique_ptr<ceres::LossFunction> loss(make_loss(m.loss, m.loss_scale));
    double parameter = q;
    for (std::size_t k = 0; k < use.size(); ++k) {
      const CollapsePoint& p = points[use[k]];
      auto* cost = new ceres::AutoDiffCostFunction<CollapseResidual, 1, 1>(
          new CollapseResidual{p.gdot, p.omega, p.S, sigma[k], m.form, m.residual});
      problem.AddResidualBlock(cost, loss.get(), &parameter);
    }
    problem.SetParameterLowerBound(&parameter, 0, m.min_q);
    problem.SetParameterUpperBound(&parameter, 0, m.max_q);
    out.last = solve_least_squares(problem, &parameter, 1, m.solver);
    out.reweighting_iterations = it + 1;
    const double change = std::abs(parameter - q);
    q = parameter;
    if (!out.last.converged || !std::isfinite(q)) return out;
    // Without errors in the weights sigma does not depend on q: one solve is the answer.
    if (!weighted || m.residual == ResidualKind::kRelative || change <= m.reweighting_tolerance * (1 + std::abs(q))) {
      out.ok = true;
      break;
    }
  }
  out.q = q;
  for (std::size_t k = 0; k < use.size(); ++k) sigma[k] = slice_sigma(points[use[k]], q, m, weighted);
  out.sigma = std::move(sigma);
  const double span = m.max_q - m.min_q;
  if (out.ok && (q <= m.min_q + 1e-9 * span || q >= m.max_q - 1e-9 * span)) out.ok = false;  // stuck at a bound
  return out;
}

}  // namespace rodflow::fit
