// The 2 sigma verdict of the cross-check on the realisation means (see crosscheck_compare.h).
#include "rodflow/bench/crosscheck_compare.h"

#include <algorithm>
#include <cmath>

namespace rodflow::bench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

std::size_t RealisationEstimate::count() const {
  return static_cast<std::size_t>(std::count_if(values.begin(), values.end(), [](double v) { return std::isfinite(v); }));
}

double RealisationEstimate::mean() const {
  double sum = 0;
  std::size_t n = 0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++n;
  return n > 0 ? sum / static_cast<double>(n) : kNaN;
}

double RealisationEstimate::spread() const {
  const std::size_t n = count();
  if (n < 2) return kNaN;
  const double m = mean();
  double sum = 0;
  for (double v : values)
    if (std::isfinite(v)) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(n - 1));
}

double RealisationEstimate::standard_error() const {
  return spread() / std::sqrt(static_cast<double>(count()));
}

double RealisationEstimate::mean_block_error() const {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double e = k < block_errors.size() ? block_errors[k] : kNaN;
    if (std::isfinite(values[k]) && std::isfinite(e)) sum += e, ++n;
  }
  return n > 0 ? sum / static_cast<double>(n) : kNaN;
}

double RealisationEstimate::spread_ratio() const { return spread() / mean_block_error(); }

double RealisationEstimate::error() const {
  const std::size_t n = count();
  if (n >= 2) return standard_error();
  return n == 1 ? mean_block_error() : kNaN;
}

std::string to_string(RuleBasis b) {
  switch (b) {
    case RuleBasis::kRealisations: return "realisations";
    case RuleBasis::kBlockErrors: return "block errors";
    case RuleBasis::kMixed: return "mixed";
  }
  return "?";
}

bool from_string(const std::string& text, RuleBasis* b) {
  for (RuleBasis x : {RuleBasis::kRealisations, RuleBasis::kBlockErrors, RuleBasis::kMixed})
    if (text == to_string(x)) {
      *b = x;
      return true;
    }
  return false;
}

double ComparisonRow::sigma() const {
  const double ea = a.error(), eb = b.error();
  return std::sqrt(ea * ea + eb * eb);
}

double ComparisonRow::score() const { return std::abs(difference()) / sigma(); }

RuleBasis ComparisonRow::basis() const {
  const std::size_t na = a.count(), nb = b.count();
  if (na >= 2 && nb >= 2) return RuleBasis::kRealisations;
  if (na <= 1 && nb <= 1) return RuleBasis::kBlockErrors;
  return RuleBasis::kMixed;
}

bool ComparisonRow::comparable() const {
  return std::isfinite(difference()) && std::isfinite(sigma()) && sigma() > 0;
}

bool ComparisonRow::agree() const { return comparable() && std::abs(difference()) <= kAgreementSigmas * sigma(); }

std::string ComparisonRow::verdict() const { return comparable() ? (agree() ? "agree" : "DISAGREE") : "n/a"; }

const std::vector<ProfileQuantity>& compared_profiles() {
  using P = analysis::Profiles;
  static const std::vector<ProfileQuantity> q = {
      {"v", "v_x (sqrt(g d))", &P::v, &P::v_err},
      {"omega", "omega_paper (sqrt(g/d))", &P::omega_paper, &P::omega_err},
      {"gdot", "gdot (sqrt(g/d))", &P::gdot, &P::gdot_err},
      {"S", "S", &P::S, &P::S_err},
      {"theta_bar", "theta_bar (deg)", &P::theta_bar, &P::theta_bar_err},
  };
  return q;
}

namespace {

std::size_t most_slices(std::span<const analysis::CaseResult> runs) {
  std::size_t n = 0;
  for (const auto& r : runs) n = std::max(n, r.profiles.z.size());
  return n;
}

bool has_bodies(std::span<const analysis::CaseResult> runs, std::size_t k) {
  return std::any_of(runs.begin(), runs.end(), [&](const auto& r) { return k < r.profiles.n.size() && r.profiles.n[k] > 0; });
}

// The realisations' values of profile q at slice k (NaN where a realisation has no body there).
RealisationEstimate slice_estimate(std::span<const analysis::CaseResult> runs, const ProfileQuantity& q, std::size_t k) {
  RealisationEstimate e;
  for (const auto& r : runs) {
    const bool present = k < r.profiles.z.size() && r.profiles.n[k] > 0;
    e.values.push_back(present ? (r.profiles.*q.value)[k] : kNaN);
    e.block_errors.push_back(present ? (r.profiles.*q.error)[k] : kNaN);
  }
  return e;
}

double slice_centre(std::span<const analysis::CaseResult> runs, std::size_t k) {
  for (const auto& r : runs)
    if (k < r.profiles.z.size()) return r.profiles.z[k];
  return kNaN;
}

RealisationEstimate global_estimate(std::span<const analysis::CaseResult> runs, double analysis::GlobalResult::*value,
                                    double analysis::GlobalResult::*error) {
  RealisationEstimate e;
  for (const auto& r : runs) {
    e.values.push_back(r.global.*value);
    e.block_errors.push_back(r.global.*error);
  }
  return e;
}

}  // namespace

std::vector<ComparisonRow> compare_realisations(std::span<const analysis::CaseResult> a,
                                                std::span<const analysis::CaseResult> b) {
  std::vector<ComparisonRow> rows;
  const std::size_t n = std::max(most_slices(a), most_slices(b));
  for (const ProfileQuantity& q : compared_profiles())
    for (std::size_t k = 0; k < n; ++k) {
      if (!has_bodies(a, k) || !has_bodies(b, k)) continue;
      ComparisonRow r{q.name, slice_centre(a, k), slice_estimate(a, q, k), slice_estimate(b, q, k)};
      if (r.a.count() + r.b.count() > 0) rows.push_back(std::move(r));
    }
  using G = analysis::GlobalResult;
  const double global = kNaN;
  rows.push_back({"S (global)", global, global_estimate(a, &G::S, &G::S_err), global_estimate(b, &G::S, &G::S_err)});
  rows.push_back({"theta_bar (global)", global, global_estimate(a, &G::theta_bar, &G::theta_bar_err),
                  global_estimate(b, &G::theta_bar, &G::theta_bar_err)});
  rows.push_back({"k (global)", global, global_estimate(a, &G::k, &G::k_err), global_estimate(b, &G::k, &G::k_err)});
  return rows;
}

Tally tally(const std::vector<ComparisonRow>& rows) {
  Tally t;
  for (const ComparisonRow& r : rows) {
    t.comparable += r.comparable();
    t.agree += r.agree();
    t.by_realisations += r.comparable() && r.basis() == RuleBasis::kRealisations;
  }
  return t;
}

}  // namespace rodflow::bench
