// Global collapse fit of b (collapse_fit.h; paper Eq. 2): residuals, reweighting loop, covariance; the
// interval from the case bootstrap (stats/bootstrap.h).
#include "rodflow/fit/collapse_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>

#include "rodflow/common/error.h"
#include "rodflow/stats/bootstrap.h"

namespace rodflow::fit {
namespace {

constexpr double kNaN = CaseProfile::kUnknown;

// S^b, with 0^b = 0 (b > 0 always, by the bounds).
template <class T>
T power_of_order(double S, const T& b) {
  using std::exp;
  if (S <= 0) return T(0.0);
  return exp(b * std::log(S));
}

// One slice's residual r(b) (see the header for the three kinds). sigma is fixed per solve.
struct CollapseResidual {
  double gdot, omega, S, sigma;
  ResidualKind kind;

  template <class T>
  bool operator()(const T* const b, T* residual) const {
    using std::log;
    const T model = -(1.0 - power_of_order(S, b[0])) * (gdot / 2);
    switch (kind) {
      case ResidualKind::kAbsolute: residual[0] = (omega - model) / sigma; break;
      case ResidualKind::kRelative: residual[0] = (omega - model) / (gdot / 2); break;
      case ResidualKind::kLog: residual[0] = (std::log(-omega) - log(-model)) / sigma; break;
    }
    return true;
  }
};

// sigma_i at b (header formulas); 1 when the fit is unweighted.
double slice_sigma(const CollapsePoint& p, double b, ResidualKind kind, bool weighted) {
  if (!weighted || kind == ResidualKind::kRelative) return 1.0;
  const double Sb = power_of_order(p.S, b);
  const double model = -(1 - Sb) * p.gdot / 2;
  const double dm_dS = p.S_err > 0 ? b * std::pow(p.S, b - 1) * p.gdot / 2 : 0.0;
  const double dm_dgdot = -(1 - Sb) / 2;
  const double var_model = dm_dS * dm_dS * p.S_err * p.S_err + dm_dgdot * dm_dgdot * p.gdot_err * p.gdot_err;
  if (kind == ResidualKind::kLog)
    return std::sqrt(p.omega_err * p.omega_err / (p.omega * p.omega) + var_model / (model * model));
  return std::sqrt(p.omega_err * p.omega_err + var_model);
}

double residual_at(const CollapsePoint& p, double b, double sigma, ResidualKind kind) {
  const CollapseResidual f{p.gdot, p.omega, p.S, sigma, kind};
  double r = 0;
  f(&b, &r);
  return r;
}

ceres::LossFunction* make_loss(LossKind kind, double scale) {
  switch (kind) {
    case LossKind::kNone: return nullptr;
    case LossKind::kHuber: return new ceres::HuberLoss(scale);
    case LossKind::kCauchy: return new ceres::CauchyLoss(scale);
  }
  return nullptr;
}

struct SolveOutcome {
  bool ok = false;
  double b = kNaN;
  int reweighting_iterations = 0;
  LeastSquaresSummary last;
  std::vector<double> sigma;  // at the final b
};

// Fits b over the points (indices into `points`), reweighting sigma between Ceres solves.
SolveOutcome solve_b(const std::vector<CollapsePoint>& points, const std::vector<int>& use,
                     const CollapseFitOptions& o, bool weighted, double start_b) {
  SolveOutcome out;
  double b = start_b;
  std::vector<double> sigma(use.size());
  for (int it = 0; it < o.max_reweighting_iterations; ++it) {
    for (std::size_t k = 0; k < use.size(); ++k) sigma[k] = slice_sigma(points[use[k]], b, o.residual, weighted);
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    std::unique_ptr<ceres::LossFunction> loss(make_loss(o.loss, o.loss_scale));
    double parameter = b;
    for (std::size_t k = 0; k < use.size(); ++k) {
      const CollapsePoint& p = points[use[k]];
      auto* cost = new ceres::AutoDiffCostFunction<CollapseResidual, 1, 1>(
          new CollapseResidual{p.gdot, p.omega, p.S, sigma[k], o.residual});
      problem.AddResidualBlock(cost, loss.get(), &parameter);
    }
    problem.SetParameterLowerBound(&parameter, 0, o.min_b);
    problem.SetParameterUpperBound(&parameter, 0, o.max_b);
    out.last = solve_least_squares(problem, &parameter, 1, o.solver);
    out.reweighting_iterations = it + 1;
    const double change = std::abs(parameter - b);
    b = parameter;
    if (!out.last.converged || !std::isfinite(b)) return out;
    // Without errors in the weights sigma does not depend on b: one solve is the answer.
    if (!weighted || o.residual == ResidualKind::kRelative || change <= o.reweighting_tolerance * (1 + std::abs(b))) {
      out.ok = true;
      break;
    }
  }
  out.b = b;
  for (std::size_t k = 0; k < use.size(); ++k) sigma[k] = slice_sigma(points[use[k]], b, o.residual, weighted);
  out.sigma = std::move(sigma);
  const double span = o.max_b - o.min_b;
  if (out.ok && (b <= o.min_b + 1e-9 * span || b >= o.max_b - 1e-9 * span)) out.ok = false;  // stuck at a bound
  return out;
}

// The bootstrap's resampling units: the point indices of each case with usable slices, or each
// slice on its own when only one case has any (the summary's ci_method and notes say which).
std::vector<std::vector<int>> resampling_units(const std::vector<CollapsePoint>& points, std::size_t n_cases,
                                               CollapseFitSummary* s) {
  std::vector<std::vector<int>> by_case(n_cases);
  for (std::size_t k = 0; k < points.size(); ++k)
    by_case[static_cast<std::size_t>(points[k].case_index)].push_back(static_cast<int>(k));
  std::vector<std::vector<int>> units;
  for (auto& v : by_case)
    if (!v.empty()) units.push_back(v);
  if (units.size() >= 2) {
    s->ci_method = CiMethod::kBootstrapCases;
    return units;
  }
  units.clear();
  for (std::size_t k = 0; k < points.size(); ++k) units.push_back({static_cast<int>(k)});
  s->ci_method = CiMethod::kBootstrapSlices;
  s->notes.push_back("one case with usable slices: the bootstrap resamples slices");
  return units;
}

int decimals_for(double error) {
  if (!(error > 0) || !std::isfinite(error)) return 2;
  const int exponent = static_cast<int>(std::floor(std::log10(error)));
  const double leading = error / std::pow(10.0, exponent);
  int d = -exponent + (leading < 3 ? 1 : 0);
  return std::clamp(d, 0, 8);
}

}  // namespace

bool CollapseFitOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& w) {
    *why = "collapse fit: " + w;
    return false;
  };
  if (!(loss_scale > 0)) return fail("loss_scale must be positive");
  if (!(min_b > 0) || !(max_b > min_b)) return fail("min_b and max_b must satisfy 0 < min_b < max_b");
  if (!(initial_b >= min_b && initial_b <= max_b)) return fail("initial_b must lie in [min_b, max_b]");
  if (fixed_b && !(*fixed_b > 0 && std::isfinite(*fixed_b))) return fail("fixed_b must be positive and finite");
  if (max_reweighting_iterations < 1) return fail("max_reweighting_iterations must be at least 1");
  if (!(reweighting_tolerance > 0)) return fail("reweighting_tolerance must be positive");
  if (bootstrap_samples < 0) return fail("bootstrap_samples must be >= 0");
  if (bootstrap_samples > 0 && bootstrap_samples < 40)
    return fail("bootstrap_samples must be 0 or at least 40 (a 95% interval needs the tails)");
  std::string solver_why;
  if (!solver.IsValid(&solver_why)) return fail(solver_why);
  return true;
}

std::vector<CollapsePoint> collapse_points(const std::vector<CaseProfile>& cases, const CollapseFitOptions& o,
                                           int* excluded, std::vector<std::string>* notes) {
  std::vector<CollapsePoint> points;
  int dropped = 0;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const CaseProfile& c = cases[ci];
    const bool sphere = o.spheres_have_zero_order && c.aspect_ratio == 1.0;
    CaseProfile::OrderColumns cols{};
    if (!sphere) {
      cols = c.order_columns(o.order_parameter, o.allow_unlabelled_S);
      if (cols.assumed && notes)
        notes->push_back(c.source + ": S of unstated definition taken as " + to_string(o.order_parameter));
    } else if (notes) {
      notes->push_back(c.name + ": R = 1, S taken as 0 (spheres)");
    }
    auto at = [](const std::vector<double>* v, std::size_t i) {
      return v && !v->empty() ? (*v)[i] : kNaN;
    };
    for (std::size_t i = 0; i < c.size(); ++i) {
      CollapsePoint p;
      p.case_index = static_cast<int>(ci);
      p.slice = static_cast<int>(i);
      p.gdot = c.gdot[i];
      p.omega = c.omega_paper[i];
      p.S = sphere ? 0.0 : at(cols.value, i);
      const double serr = sphere ? 0.0 : at(cols.error, i);
      p.S_err = std::isfinite(serr) ? serr : 0.0;
      const double gerr = c.gdot_err.empty() ? kNaN : c.gdot_err[i];
      p.gdot_err = std::isfinite(gerr) ? gerr : 0.0;
      p.omega_err = c.omega_err.empty() ? kNaN : c.omega_err[i];
      bool keep = c.kinematic(i) && (!o.require_orientation_ok || sphere || c.oriented(i));
      keep = keep && std::isfinite(p.gdot) && std::isfinite(p.omega) && std::isfinite(p.S);
      keep = keep && p.gdot > 0 && p.S >= 0 && p.S <= 1;
      if (o.residual == ResidualKind::kLog) keep = keep && p.omega < 0 && p.S < 1;
      if (keep)
        points.push_back(p);
      else
        ++dropped;
    }
  }
  if (excluded) *excluded = dropped;
  return points;
}

CollapseFit::CollapseFit(CollapseFitOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) throw UsageError(why);
}

CollapseFitSummary CollapseFit::compute(const std::vector<CaseProfile>& cases) const {
  const CollapseFitOptions& o = options_;
  CollapseFitSummary s;
  s.order_parameter = o.order_parameter;
  s.residual = o.residual;
  s.loss = o.loss;
  s.fixed = o.fixed_b.has_value();
  s.n_cases = static_cast<int>(cases.size());
  const std::vector<CollapsePoint> points = collapse_points(cases, o, &s.n_excluded, &s.notes);
  s.n_points = static_cast<int>(points.size());
  if (s.n_excluded > 0) s.notes.push_back(std::to_string(s.n_excluded) + " slice(s) left out (flags, domain)");
  const int min_points = s.fixed ? 1 : 2;
  if (s.n_points < min_points) {
    s.message = "collapse fit: " + std::to_string(s.n_points) + " usable slice(s) in " + std::to_string(s.n_cases) +
                " case(s); need at least " + std::to_string(min_points);
    return s;
  }
  s.weighted = o.residual != ResidualKind::kRelative;
  for (const auto& p : points) s.weighted = s.weighted && std::isfinite(p.omega_err) && p.omega_err > 0;
  if (!s.weighted && o.residual != ResidualKind::kRelative)
    s.notes.push_back("some slices have no omega_err: unweighted fit, errors from the scatter");

  std::vector<int> all(points.size());
  std::iota(all.begin(), all.end(), 0);
  std::vector<double> sigma(points.size());
  if (s.fixed) {
    s.b = *o.fixed_b;
    for (std::size_t k = 0; k < points.size(); ++k) sigma[k] = slice_sigma(points[k], s.b, o.residual, s.weighted);
    s.b_err = 0;
    s.b_err_scaled = 0;
    s.ci95 = {s.b, s.b};
    s.ci_method = CiMethod::kFixed;
    s.dof = s.n_points;
    s.ok = true;
    s.message = "evaluated at fixed b";
  } else {
    SolveOutcome fit = solve_b(points, all, o, s.weighted, o.initial_b);
    s.reweighting_iterations = fit.reweighting_iterations;
    s.full_report = fit.last.full_report;
    s.message = fit.last.message;
    s.b = fit.b;
    if (!fit.ok) {
      s.message = "collapse fit did not converge inside [" + std::to_string(o.min_b) + ", " + std::to_string(o.max_b) +
                  "] (b = " + std::to_string(fit.b) + "): " + fit.last.message;
      return s;
    }
    sigma = fit.sigma;
    s.dof = s.n_points - 1;
    const double chi2_dof = s.dof > 0 ? fit.last.chi2 / s.dof : kNaN;
    if (fit.last.covariance_ok) {
      const double var = fit.last.covariance(0, 0);
      s.b_err = std::sqrt(std::max(var, 0.0) * (s.weighted ? 1.0 : (std::isfinite(chi2_dof) ? chi2_dof : kNaN)));
    }
    s.ok = true;
  }

  // chi2 and per-case residuals at b (without the robust loss).
  s.chi2 = 0;
  s.cases.resize(cases.size());
  for (std::size_t ci = 0; ci < cases.size(); ++ci) s.cases[ci].name = cases[ci].name;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const CollapsePoint& p = points[k];
    const double r = residual_at(p, s.b, sigma[k], o.residual);
    const double model = -(1 - power_of_order(p.S, s.b)) * p.gdot / 2;
    CaseResidual& cr = s.cases[static_cast<std::size_t>(p.case_index)];
    cr.n_points += 1;
    cr.chi2 += r * r;
    cr.residual_mean += r;
    cr.omega_rms += (p.omega - model) * (p.omega - model);
    s.chi2 += r * r;
  }
  for (CaseResidual& cr : s.cases) {
    if (cr.n_points == 0) {
      cr.residual_rms = cr.residual_mean = cr.omega_rms = kNaN;
      continue;
    }
    cr.residual_rms = std::sqrt(cr.chi2 / cr.n_points);
    cr.residual_mean /= cr.n_points;
    cr.omega_rms = std::sqrt(cr.omega_rms / cr.n_points);
  }
  s.chi2_dof = s.dof > 0 ? s.chi2 / s.dof : kNaN;
  if (s.fixed) return s;
  s.b_err_scaled = s.b_err * std::max(1.0, std::sqrt(s.chi2_dof));
  if (!s.weighted) s.b_err_scaled = s.b_err;

  // Bootstrap: resample whole cases (or slices when there is one case), refit from b.
  s.bootstrap_requested = o.bootstrap_samples;
  if (o.bootstrap_samples == 0) {
    s.ci95 = stats::normal_interval95(s.b, s.b_err_scaled);
    s.ci_method = CiMethod::kCovariance;
    return s;
  }
  const std::vector<std::vector<int>> units = resampling_units(points, cases.size(), &s);
  CollapseFitOptions ob = o;
  ob.max_reweighting_iterations = std::min(o.max_reweighting_iterations, 10);
  stats::BootstrapOptions bo;
  bo.samples = o.bootstrap_samples;
  bo.seed = o.seed;
  bo.small_sample_correction = o.bootstrap_small_sample_correction;
  const stats::BootstrapResult boot =
      stats::percentile_bootstrap(units, s.b, bo, [&](const std::vector<int>& use) -> std::optional<double> {
        if (use.size() < 2) return std::nullopt;
        const SolveOutcome f = solve_b(points, use, ob, s.weighted, s.b);
        return f.ok ? std::optional<double>(f.b) : std::nullopt;
      });
  s.bootstrap_used = boot.used;
  if (!boot.enough) {
    s.notes.push_back("bootstrap: only " + std::to_string(boot.used) + " converged samples; interval from the covariance");
    s.ci95 = stats::normal_interval95(s.b, s.b_err_scaled);
    s.ci_method = CiMethod::kCovariance;
    return s;
  }
  s.ci95 = boot.interval;
  s.bootstrap_mean = boot.mean;
  s.bootstrap_sd = boot.sd;
  if (s.bootstrap_sd < 0.5 * s.b_err_scaled) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "bootstrap spread %.3g is below half the covariance error %.3g: few cases carry the information on "
                  "b, and the case-bootstrap interval is likely too narrow",
                  s.bootstrap_sd, s.b_err_scaled);
    s.notes.push_back(buf);
  }
  if (s.bootstrap_used < s.bootstrap_requested)
    s.notes.push_back("bootstrap: " + std::to_string(s.bootstrap_requested - s.bootstrap_used) +
                      " sample(s) did not converge and were dropped");
  return s;
}

std::vector<CollapseFitSummary> fit_by_definition(const std::vector<CaseProfile>& cases,
                                                  const CollapseFitOptions& options) {
  std::vector<CollapseFitSummary> out;
  out.push_back(CollapseFit(options).compute(cases));
  for (OrderParameter p : kAllOrderParameters) {
    if (p == options.order_parameter) continue;
    bool everywhere = !cases.empty();
    for (const auto& c : cases)
      everywhere = everywhere && (c.has_definition(p) || (options.spheres_have_zero_order && c.aspect_ratio == 1.0));
    if (!everywhere) continue;
    CollapseFitOptions o = options;
    o.order_parameter = p;
    o.allow_unlabelled_S = false;
    out.push_back(CollapseFit(o).compute(cases));
  }
  return out;
}

std::string format_value_error(double value, double error) {
  const int d = decimals_for(error);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f ± %.*f", d, value, d, error);
  return buf;
}

std::string CollapseFitSummary::BriefReport() const {
  char buf[256];
  std::string head;
  if (!ok) return "b: fit failed: " + message;
  if (fixed) {
    std::snprintf(buf, sizeof buf, "b = %g (fixed)", b);
    head = buf;
  } else {
    const int d = decimals_for(b_err);
    std::snprintf(buf, sizeof buf, "b = %s (95%% CI %.*f–%.*f)", format_value_error(b, b_err).c_str(), d, ci95[0], d,
                  ci95[1]);
    head = buf;
  }
  std::snprintf(buf, sizeof buf, ", chi2/dof %.2g, %d cases, %d points", chi2_dof, n_cases, n_points);
  return head + buf;
}

std::string CollapseFitSummary::FullReport() const {
  std::string out;
  char buf[320];
  std::snprintf(buf, sizeof buf, "collapse fit (paper Eq. 2), S definition %s, residual %s, loss %s%s\n",
                to_string(order_parameter).c_str(), to_string(residual), to_string(loss), weighted ? ", weighted" : ", unweighted");
  out += buf;
  out += "  " + BriefReport() + "\n";
  if (ok && !fixed) {
    std::snprintf(buf, sizeof buf,
                  "  b = %.6g; covariance error %.3g (x max(1, sqrt(chi2/dof)) = %.3g); interval %s [%.6g, %.6g]\n", b,
                  b_err, b_err_scaled, ci_method ? to_string(*ci_method) : "", ci95[0], ci95[1]);
    out += buf;
    if (bootstrap_requested > 0) {
      std::snprintf(buf, sizeof buf, "  bootstrap: %d of %d samples, mean %.6g, sd %.3g\n", bootstrap_used,
                    bootstrap_requested, bootstrap_mean, bootstrap_sd);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, "  reweighting iterations %d; Ceres: %s\n", reweighting_iterations, message.c_str());
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "  chi2 %.6g over %d dof; %d slices used, %d left out\n", chi2, dof, n_points,
                n_excluded);
  out += buf;
  out += "  case                     points  residual_rms  residual_mean  omega_rms\n";
  for (const CaseResidual& c : cases) {
    std::snprintf(buf, sizeof buf, "  %-24s %6d  %12.4g  %13.4g  %9.3g\n", c.name.c_str(), c.n_points, c.residual_rms,
                  c.residual_mean, c.omega_rms);
    out += buf;
  }
  for (const std::string& n : notes) out += "  note: " + n + "\n";
  return out;
}

}  // namespace rodflow::fit
