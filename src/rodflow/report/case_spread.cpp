// The spread between the realisations of each case (case_spread.h).
#include "rodflow/report/case_spread.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

namespace rodflow::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The mean to the decimal place that shows the smaller of sd and block error with two significant
// digits (as format_with_error places a value), else to 4 significant digits.
std::string mean_cell(const QuantitySpread& q) {
  if (!std::isfinite(q.mean)) return "–";
  double scale = kNaN;
  for (double e : {q.sd, q.block_error})
    if (std::isfinite(e) && e > 0 && !(scale <= e)) scale = e;
  if (!std::isfinite(scale)) return format_value(q.mean, 4);
  const int decimals = std::max(0, 1 - static_cast<int>(std::floor(std::log10(scale))));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, q.mean);
  return buf;
}

}  // namespace

QuantitySpread quantity_spread(const std::vector<double>& values, const std::vector<double>& errors) {
  QuantitySpread q;
  double sum = 0, error_sum = 0;
  int errors_n = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    sum += values[i];
    ++q.n;
    if (i < errors.size() && std::isfinite(errors[i])) {
      error_sum += errors[i];
      ++errors_n;
    }
  }
  q.mean = q.n ? sum / q.n : kNaN;
  q.block_error = errors_n ? error_sum / errors_n : kNaN;
  q.sd = q.sem = kNaN;
  if (q.n >= 2) {
    double ss = 0;
    for (double v : values)
      if (std::isfinite(v)) ss += (v - q.mean) * (v - q.mean);
    q.sd = std::sqrt(ss / (q.n - 1));
    q.sem = q.sd / std::sqrt(static_cast<double>(q.n));
  }
  return q;
}

std::vector<GroupSpread> case_spread(const std::vector<CaseRow>& rows) {
  std::vector<std::string> order;
  for (const CaseRow& r : rows) {
    bool seen = false;
    for (const auto& g : order) seen = seen || g == r.group;
    if (!seen) order.push_back(r.group);
  }
  std::vector<GroupSpread> out;
  for (const std::string& g : order) {
    std::vector<double> S, S_err, phi, phi_err, theta, theta_err, k, k_err;
    for (const CaseRow& r : rows) {
      if (r.group != g) continue;
      S.push_back(r.S);
      S_err.push_back(r.S_err);
      phi.push_back(r.phi);
      phi_err.push_back(r.phi_err);
      theta.push_back(r.theta_bar);
      theta_err.push_back(r.theta_bar_err);
      k.push_back(r.k_analysis);
      k_err.push_back(r.k_analysis_err);
    }
    GroupSpread s;
    s.group = g;
    s.replicas = static_cast<int>(S.size());
    s.S = quantity_spread(S, S_err);
    s.phi = quantity_spread(phi, phi_err);
    s.theta_bar = quantity_spread(theta, theta_err);
    s.k = quantity_spread(k, k_err);
    out.push_back(std::move(s));
  }
  return out;
}

DataTable spread_table(const std::vector<GroupSpread>& groups, const std::string& definition) {
  DataTable t;
  t.caption = "Spread between realisations, per case: mean over the replicas, their standard deviation (sd, n - 1), "
              "the standard error of the mean (sd / sqrt(n)) and the mean block-averaged error of one replica; "
              "sd / block error well above 1: the block errors understate the realisation spread. S (" +
              definition + ") and theta_bar global, phi the mean over the slices used, k the analysis's slope of "
              "omega_paper = -k gdot";
  const std::string per_row = "the row's unit column";
  t.columns = {text_column("case", "the case (group of realisations)"),
               text_column("quantity", "S, phi, theta_bar or k"),
               csv_only(text_column("", "unit of the row's values: 1 (S, phi, k) or deg (theta_bar)", "unit")),
               number_column("replicas", "replicas", "1", "replicas with a finite value"),
               number_column("mean", "mean", per_row, "mean over the replicas"),
               number_column("sd", "sd", per_row, "standard deviation between the replicas (n - 1)"),
               number_column("sem", "sem", per_row, "standard error of the mean, sd / sqrt(n)"),
               number_column("block error", "block_error", per_row, "mean block-averaged error of one replica"),
               number_column("sd / block error", "sd_over_block_error", "1", "sd divided by the block error")};
  for (const GroupSpread& g : groups) {
    const std::tuple<const char*, const char*, const char*, const QuantitySpread*> quantities[] = {
        {"S", "S", "1", &g.S}, {"phi", "phi", "1", &g.phi}, {"theta_bar [deg]", "theta_bar", "deg", &g.theta_bar},
        {"k", "k", "1", &g.k}};
    for (const auto& [name, csv_name, unit, q] : quantities)
      t.rows.push_back({text_cell(g.group), Cell{name, {csv_name}}, Cell{"", {unit}}, count_cell(q->n),
                        custom_cell(mean_cell(*q), {q->mean}), number_cell(q->sd, 2), number_cell(q->sem, 2),
                        number_cell(q->block_error, 2), number_cell(q->sd / q->block_error, 2)});
  }
  return t;
}

}  // namespace rodflow::report
