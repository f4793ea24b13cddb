// Global collapse fit of b (collapse_fit.h; paper Eq. 2): the points, the fit, chi2 and the
// per-realisation residuals, and the interval over realisations (jackknife-t or bootstrap-t).
#include "rodflow/fit/collapse_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>

#include "rodflow/common/error.h"
#include "rodflow/stats/bootstrap.h"
#include "rodflow/stats/jackknife.h"

namespace rodflow::fit {
namespace {

constexpr double kNaN = CaseProfile::kUnknown;

// The resampling units: the indices of each realisation's points (spheres carry none).
std::vector<std::vector<int>> realisation_units(const std::vector<CollapsePoint>& points, std::size_t n_cases,
                                                std::vector<int>* unit_case) {
  std::vector<std::vector<int>> by_case(n_cases);
  for (std::size_t k = 0; k < points.size(); ++k) by_case[static_cast<std::size_t>(points[k].case_index)].push_back(static_cast<int>(k));
  std::vector<std::vector<int>> units;
  for (std::size_t c = 0; c < n_cases; ++c)
    if (!by_case[c].empty()) {
      units.push_back(std::move(by_case[c]));
      unit_case->push_back(static_cast<int>(c));
    }
  return units;
}

// b +- t se, the printed error the half-width / 1.96.
void set_t_interval(CollapseFitSummary* s, CiMethod method, double se, int dof) {
  s->ci_method = method;
  s->b_se = se;
  s->ci_dof = dof;
  s->t_quantile = student_t_quantile95(dof);
  s->ci95 = {s->b - s->t_quantile * se, s->b + s->t_quantile * se};
  s->b_err = s->t_quantile * se / stats::kNormalQuantile95TwoSided;
}

void set_covariance_interval(CollapseFitSummary* s, const std::string& why) {
  s->ci_method = CiMethod::kCovariance;
  s->b_se = s->b_err = s->b_err_covariance_scaled;
  s->t_quantile = stats::kNormalQuantile95TwoSided;
  s->ci_dof = 0;
  s->ci95 = stats::normal_interval95(s->b, s->b_err);
  s->notes.push_back(why + ": the interval is the covariance's, which takes the slices as independent and "
                           "misses the scatter between runs");
}

// The interval over realisations (jackknife-t or bootstrap-t), or the covariance one.
void realisation_interval(const std::vector<CollapsePoint>& points, const std::vector<CaseProfile>& cases,
                          const CollapseFitOptions& o, CollapseFitSummary* s) {
  std::vector<int> unit_case;
  const std::vector<std::vector<int>> units = realisation_units(points, cases.size(), &unit_case);
  s->n_realisations = static_cast<int>(units.size());
  std::set<std::string> groups;
  for (int c : unit_case) groups.insert(cases[static_cast<std::size_t>(c)].group_name());
  s->n_groups = static_cast<int>(groups.size());
  if (units.size() < 2) return set_covariance_interval(s, "one realisation carries information on b");
  ModelSettings m = model_settings(o);
  m.max_reweighting_iterations = std::min(o.max_reweighting_iterations, 10);
  const int dof = static_cast<int>(units.size()) - 1;
  if (o.interval == CiMethod::kBootstrapT) {
    s->bootstrap_requested = o.bootstrap_samples;
    if (o.bootstrap_samples == 0) return set_covariance_interval(s, "no bootstrap samples requested");
    stats::BootstrapOptions bo;
    bo.samples = o.bootstrap_samples;
    bo.seed = o.seed;
    bo.small_sample_correction = false;
    const stats::BootstrapResult boot =
        stats::percentile_bootstrap(units, s->b, bo, [&](const std::vector<int>& use) -> std::optional<double> {
          if (use.size() < 2) return std::nullopt;
          const CollapseSolve f = solve_collapse(points, use, m, s->weighted, s->b);
          return f.ok ? std::optional<double>(f.q) : std::nullopt;
        });
    s->bootstrap_used = boot.used;
    if (!boot.enough)
      return set_covariance_interval(s, "bootstrap: only " + std::to_string(boot.used) + " converged samples");
    s->bootstrap_mean = boot.mean;
    s->bootstrap_sd = boot.sd;
    const double n = static_cast<double>(units.size());
    const double widen = o.bootstrap_small_sample_correction ? std::sqrt(n / (n - 1)) : 1.0;
    if (s->bootstrap_used < s->bootstrap_requested)
      s->notes.push_back("bootstrap: " + std::to_string(s->bootstrap_requested - s->bootstrap_used) +
                         " sample(s) did not converge and were dropped");
    return set_t_interval(s, CiMethod::kBootstrapT, boot.sd * widen, dof);
  }
  std::vector<double> without(units.size());
  for (std::size_t u = 0; u < units.size(); ++u) {
    std::vector<int> use;
    for (std::size_t v = 0; v < units.size(); ++v)
      if (v != u) use.insert(use.end(), units[v].begin(), units[v].end());
    const CollapseSolve f = use.size() >= 2 ? solve_collapse(points, use, m, s->weighted, s->b) : CollapseSolve{};
    without[u] = f.ok ? f.q : kNaN;
    s->cases[static_cast<std::size_t>(unit_case[u])].b_without = without[u];
  }
  const stats::JackknifeResult jk = stats::delete_one_jackknife(without);
  if (!jk.ok) return set_covariance_interval(s, "jackknife: a fit without one realisation did not converge");
  set_t_interval(s, CiMethod::kJackknifeT, jk.se, dof);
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
  if (interval != CiMethod::kJackknifeT && interval != CiMethod::kBootstrapT)
    return fail("interval must be jackknife-t or bootstrap-t");
  if (bootstrap_samples < 0) return fail("bootstrap_samples must be >= 0");
  if (bootstrap_samples > 0 && bootstrap_samples < 40)
    return fail("bootstrap_samples must be 0 or at least 40 (a standard deviation needs enough samples)");
  std::string solver_why;
  if (!solver.IsValid(&solver_why)) return fail(solver_why);
  return true;
}

CollapseFit::CollapseFit(CollapseFitOptions options) : options_(std::move(options)) {
  std::string why;
  if (!options_.IsValid(&why)) throw UsageError(why);
}

CollapseFitSummary CollapseFit::compute(const std::vector<CaseProfile>& cases) const {
  const CollapseFitOptions& o = options_;
  const ModelSettings model = model_settings(o);
  CollapseFitSummary s;
  s.order_parameter = o.order_parameter;
  s.residual = o.residual;
  s.loss = o.loss;
  s.fixed = o.fixed_b.has_value();
  s.n_cases = static_cast<int>(cases.size());
  s.spheres = sphere_rotation(cases);
  const std::vector<CollapsePoint> all_points = collapse_points(cases, o, &s.n_excluded, &s.notes, &s.n_drifting);
  std::vector<CollapsePoint> points;  // those with information on b
  for (const CollapsePoint& p : all_points) (p.sphere ? s.n_sphere_points : s.n_points) += 1;
  std::copy_if(all_points.begin(), all_points.end(), std::back_inserter(points), [](const auto& p) { return !p.sphere; });
  if (!s.spheres.realisations.empty())
    s.notes.push_back(std::to_string(s.spheres.realisations.size()) +
                      " sphere realisation(s) (R = 1, S = 0): no information on b, left out of its points, dof and "
                      "resampling; their k against 1/2 is reported");
  if (s.n_excluded > 0) s.notes.push_back(std::to_string(s.n_excluded) + " slice(s) left out (flags, domain)");
  if (s.n_drifting > 0)
    s.notes.push_back(std::to_string(s.n_drifting) + " of them for the drift test alone (steady_ok = 0; "
                      "--keep-drifting keeps them)");
  const int min_points = s.fixed ? 1 : 2;
  if (s.n_points < min_points) {
    s.message = "collapse fit: " + std::to_string(s.n_points) + " usable non-sphere slice(s) in " +
                std::to_string(s.n_cases) + " case(s); need at least " + std::to_string(min_points);
    if (s.n_drifting > 0)
      s.message += " (" + std::to_string(s.n_drifting) + " more left out by the drift test alone: --keep-drifting "
                   "keeps them)";
    return s;
  }
  s.weighted = o.residual != ResidualKind::kRelative;
  for (const auto& p : all_points) s.weighted = s.weighted && std::isfinite(p.omega_err) && p.omega_err > 0;
  if (!s.weighted && o.residual != ResidualKind::kRelative)
    s.notes.push_back("some slices have no omega_err: unweighted fit, errors from the scatter");

  std::vector<int> all(points.size());
  std::iota(all.begin(), all.end(), 0);
  double chi2_fit = kNaN;
  CollapseSolve fit;
  if (s.fixed) {
    s.b = *o.fixed_b;
    s.b_err = s.b_se = 0;
    s.ci95 = {s.b, s.b};
    s.ci_method = CiMethod::kFixed;
    s.dof = s.n_points;
    s.ok = true;
    s.message = "evaluated at fixed b";
  } else {
    fit = solve_collapse(points, all, model, s.weighted, o.initial_b);
    s.reweighting_iterations = fit.reweighting_iterations;
    s.full_report = fit.last.full_report;
    s.message = fit.last.message;
    s.b = fit.q;
    if (!fit.ok) {
      s.message = "collapse fit did not converge inside [" + std::to_string(o.min_b) + ", " + std::to_string(o.max_b) +
                  "] (b = " + std::to_string(fit.q) + "): " + fit.last.message;
      return s;
    }
    s.dof = s.n_points - 1;
    chi2_fit = fit.last.chi2;
    s.ok = true;
  }

  // chi2 over the points with information on b; residuals per realisation over every point.
  s.chi2 = 0;
  s.cases.resize(cases.size());
  for (std::size_t ci = 0; ci < cases.size(); ++ci) s.cases[ci].name = cases[ci].name;
  for (const CollapsePoint& p : all_points) {
    const double sigma = slice_sigma(p, s.b, model, s.weighted);
    const double r = slice_residual(p, s.b, sigma, model);
    const double m = -hampering(CollapseForm::kPower, p.S, s.b) * p.gdot / 2;
    CaseResidual& cr = s.cases[static_cast<std::size_t>(p.case_index)];
    cr.n_points += 1;
    cr.chi2 += r * r;
    cr.residual_mean += r;
    cr.omega_rms += (p.omega - m) * (p.omega - m);
    if (!p.sphere) s.chi2 += r * r;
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
  if (fit.last.covariance_ok) {
    const double unweighted_scale = s.weighted ? 1.0 : (s.dof > 0 ? chi2_fit / s.dof : kNaN);
    s.b_err_covariance = std::sqrt(std::max(fit.last.covariance(0, 0), 0.0) * unweighted_scale);
  }
  s.b_err_covariance_scaled =
      s.weighted ? s.b_err_covariance * std::max(1.0, std::sqrt(s.chi2_dof)) : s.b_err_covariance;
  realisation_interval(points, cases, o, &s);
  if (o.compare_forms) s.forms = compare_forms(points, all, model, s.weighted);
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

}  // namespace rodflow::fit
