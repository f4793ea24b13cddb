// Spheres, Eq. 2, Jeffery and Talbot relations on the collapse slices (relations.h).
#include "rodflow/fit/relations.h"

#include <cmath>
#include <functional>

namespace rodflow::fit {
namespace {

constexpr double kNaN = CaseProfile::kUnknown;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct Prediction {
  double ratio = kNaN;   // predicted omega/gdot
  double dratio_dS = 0;  // for the S error term
  double S_err = 0;
};

}  // namespace

double jeffery_orbit_ratio(double R) { return -R / (R * R + 1); }

double talbot_ratio(double R, double S2D, double theta_bar_deg) {
  const double beta = (R * R - 1) / (R * R + 1);
  return -0.5 * (1 - beta * S2D * std::cos(2 * theta_bar_deg * kDegree));
}

double s2d_from_planar(double S_planar) { return (4 * S_planar - 1) / 3; }

double eq2_ratio(double S, double b) { return -(1 - (S > 0 ? std::pow(S, b) : 0.0)) / 2; }

std::vector<RelationSummary> compare_relations(const std::vector<CaseProfile>& cases,
                                               const CollapseFitOptions& options, double b) {
  const std::vector<CollapsePoint> points = collapse_points(cases, options, nullptr, nullptr);
  constexpr int planar = static_cast<int>(OrderParameter::kPlanar);

  using Predictor = std::function<Prediction(const CollapsePoint&, const CaseProfile&)>;
  struct Relation {
    std::string name;
    Predictor predict;
  };
  const std::vector<Relation> relations = {
      {"spheres", [](const CollapsePoint&, const CaseProfile&) { return Prediction{-0.5, 0, 0}; }},
      {"eq2",
       [b](const CollapsePoint& p, const CaseProfile&) {
         const double d = p.S > 0 ? b * std::pow(p.S, b - 1) / 2 : 0.0;
         return Prediction{eq2_ratio(p.S, b), d, p.S_err};
       }},
      {"jeffery",
       [](const CollapsePoint&, const CaseProfile& c) {
         if (std::isnan(c.aspect_ratio)) return Prediction{};
         return Prediction{jeffery_orbit_ratio(c.aspect_ratio), 0, 0};
       }},
      {"talbot",
       [](const CollapsePoint& p, const CaseProfile& c) {
         if (c.aspect_ratio == 1.0) return Prediction{-0.5, 0, 0};  // beta = 0 for spheres
         if (std::isnan(c.aspect_ratio) || c.theta_bar.empty()) return Prediction{};
         const std::vector<double>* S = nullptr;
         const std::vector<double>* S_err = nullptr;
         if (!c.S_by[planar].empty()) {
           S = &c.S_by[planar];
           S_err = &c.S_by_err[planar];
         } else if (c.s_definition == "planar") {
           S = &c.S;
           S_err = &c.S_err;
         }
         if (!S) return Prediction{};
         const std::size_t i = static_cast<std::size_t>(p.slice);
         const double theta = c.theta_bar[i];
         if (!std::isfinite((*S)[i]) || !std::isfinite(theta)) return Prediction{};
         const double R = c.aspect_ratio, beta = (R * R - 1) / (R * R + 1);
         const double serr = S_err->empty() || !std::isfinite((*S_err)[i]) ? 0.0 : (*S_err)[i];
         // d ratio / d S_planar = (1/2) beta cos(2 theta_bar) (4/3)
         const double d = 0.5 * beta * std::cos(2 * theta * kDegree) * 4.0 / 3.0;
         return Prediction{talbot_ratio(R, s2d_from_planar((*S)[i]), theta), d, serr};
       }},
  };

  std::vector<RelationSummary> out;
  for (const Relation& rel : relations) {
    RelationSummary s;
    s.name = rel.name;
    s.case_mean.assign(cases.size(), kNaN);
    std::vector<double> case_sum(cases.size(), 0.0);
    std::vector<int> case_n(cases.size(), 0);
    double chi2 = 0, c2 = 0;
    bool weighted = true;
    for (const CollapsePoint& p : points) {
      const CaseProfile& c = cases[static_cast<std::size_t>(p.case_index)];
      const Prediction pr = rel.predict(p, c);
      if (!std::isfinite(pr.ratio) || pr.ratio == 0) continue;
      const double pred = pr.ratio * p.gdot;
      const double var = p.omega_err * p.omega_err + pr.ratio * pr.ratio * p.gdot_err * p.gdot_err +
                         std::pow(pr.dratio_dS * p.gdot * pr.S_err, 2);
      weighted = weighted && std::isfinite(p.omega_err) && p.omega_err > 0;
      chi2 += weighted ? (p.omega - pred) * (p.omega - pred) / var : 0.0;
      const double collapse = p.omega / pred - 1;
      c2 += collapse * collapse;
      case_sum[static_cast<std::size_t>(p.case_index)] += collapse;
      case_n[static_cast<std::size_t>(p.case_index)] += 1;
      s.n_points += 1;
    }
    s.available = s.n_points > 0;
    if (!s.available) {
      s.note = rel.name == "talbot" ? "needs aspect_ratio, theta_bar and the planar S"
                                    : (rel.name == "jeffery" ? "needs aspect_ratio" : "no slices");
      out.push_back(std::move(s));
      continue;
    }
    s.chi2_dof = weighted ? chi2 / s.n_points : kNaN;
    if (!weighted) s.note = "no omega_err: chi2 not computed";
    s.collapse_rms = std::sqrt(c2 / s.n_points);
    double mean = 0, mean2 = 0;
    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
      if (case_n[ci] == 0) continue;
      s.case_mean[ci] = case_sum[ci] / case_n[ci];
      s.n_cases += 1;
      mean += s.case_mean[ci];
      mean2 += s.case_mean[ci] * s.case_mean[ci];
    }
    mean /= s.n_cases;
    s.case_spread = s.n_cases > 1 ? std::sqrt(std::max(0.0, (mean2 - s.n_cases * mean * mean) / (s.n_cases - 1))) : 0.0;
    int with_points = 0;
    for (int n : case_n) with_points += n > 0;
    if (with_points < static_cast<int>(cases.size()) && s.note.empty())
      s.note = "evaluated on " + std::to_string(with_points) + " of " + std::to_string(cases.size()) + " cases";
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace rodflow::fit
