// Shear-rate estimates per slice, the chosen derivative and the strain criterion (velocity_gradient.h).
#include "rodflow/analysis/velocity_gradient.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

#include "rodflow/analysis/derivatives.h"
#include "rodflow/analysis/mirror.h"
#include "rodflow/analysis/strain_criterion.h"
#include "rodflow/analysis/theory.h"

namespace rodflow::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Slice mean heights and velocities of one record (NaN for slices without data).
void slice_means(const SliceRecordLayout& layout, std::span<const int> usable, std::span<const double> sums,
                 std::vector<double>* zm, std::vector<double>* vm) {
  const std::size_t n = layout.slices();
  zm->assign(n, kNaN);
  vm->assign(n, kNaN);
  for (std::size_t k = 0; k < n; ++k) {
    const auto s = layout.slice(sums, k);
    if (usable[k] && s[kN] > 0) {
      (*zm)[k] = s[kZ] / s[kN];
      (*vm)[k] = s[kV] / s[kN];
    }
  }
}

Estimator inslice_estimator(const SliceSeries& ss) {
  return [layout = ss.layout, usable = ss.usable](std::span<const double> sums) {
    std::vector<double> out(layout.slices(), kNaN);
    for (std::size_t k = 0; k < out.size(); ++k) {
      const auto s = layout.slice(sums, k);
      if (usable[k] && s[kN] > 0) out[k] = least_squares_slope(s[kN], s[kZ], s[kV], s[kZZ], s[kZV]);
    }
    return out;
  };
}

Estimator central_estimator(const SliceSeries& ss) {
  return [layout = ss.layout, usable = ss.usable](std::span<const double> sums) {
    std::vector<double> zm, vm;
    slice_means(layout, usable, sums, &zm, &vm);
    return central_differences(zm, vm);
  };
}

// Weights 1/v_err^2 of the usable slices (the median error where one is missing); NaN elsewhere.
std::vector<double> spline_weights(const SliceSeries& ss, const Profiles& P, std::size_t* points) {
  const std::size_t n = ss.layout.slices();
  std::vector<double> w(n, kNaN);
  std::vector<double> good_err;
  for (std::size_t k = 0; k < n; ++k)
    if (ss.usable[k] && P.v_err[k] > 0.0 && std::isfinite(P.v_err[k])) good_err.push_back(P.v_err[k]);
  std::sort(good_err.begin(), good_err.end());
  const double fallback = good_err.empty() ? 1.0 : good_err[good_err.size() / 2];
  *points = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!ss.usable[k] || !std::isfinite(P.v[k])) continue;
    const double e = P.v_err[k] > 0.0 && std::isfinite(P.v_err[k]) ? P.v_err[k] : fallback;
    w[k] = 1.0 / (e * e);
    ++*points;
  }
  return w;
}

// The spline derivative with the weights and lambda of the whole-window fit kept for every record;
// nullopt with fewer than 3 usable slices.
std::optional<Estimator> spline_estimator(const SliceSeries& ss, const Profiles& P) {
  std::size_t points = 0;
  std::vector<double> w = spline_weights(ss, P, &points);
  if (points < 3) return std::nullopt;
  const double lambda = SmoothingSpline(P.z_mean, P.v, w).lambda();
  return Estimator([layout = ss.layout, usable = ss.usable, w = std::move(w), lambda](std::span<const double> sums) {
    const std::size_t n = layout.slices();
    std::vector<double> zm, vm, out(n, kNaN);
    slice_means(layout, usable, sums, &zm, &vm);
    // x must increase: slice mean heights do, slices being disjoint.
    std::size_t pts = 0;
    for (std::size_t k = 0; k < n; ++k) pts += std::isfinite(vm[k]) && std::isfinite(w[k]);
    if (pts < 3) return out;
    const SmoothingSpline sp(zm, vm, w, lambda);
    for (std::size_t k = 0; k < n; ++k)
      if (std::isfinite(vm[k]) && std::isfinite(w[k])) out[k] = sp.derivative(zm[k]);
    return out;
  });
}

void central_estimate(const SliceSeries& ss, Profiles* P) {
  for (const auto& c : block_estimate(ss.series, central_estimator(ss), ss.min_blocks)) {
    P->dvdz_central.push_back(c.value);
    P->dvdz_central_err.push_back(c.error);
  }
}

void spline_estimate(const SliceSeries& ss, Profiles* P, CaseSetup* setup) {
  const std::size_t n = ss.layout.slices();
  P->dvdz_spline.assign(n, kNaN);
  P->dvdz_spline_err.assign(n, kNaN);
  const std::optional<Estimator> spline = spline_estimator(ss, *P);
  if (!spline) {
    setup->notices.push_back("fewer than 3 usable slices: no spline derivative");
    return;
  }
  const auto Sp = block_estimate(ss.series, *spline, ss.min_blocks);
  for (std::size_t k = 0; k < n; ++k) {
    P->dvdz_spline[k] = Sp[k].value;
    P->dvdz_spline_err[k] = Sp[k].error;
  }
}

}  // namespace

void VelocityGradient::reduce(const SliceSeries& ss, Profiles* profiles, CaseSetup* setup) {
  central_estimate(ss, profiles);
  spline_estimate(ss, profiles, setup);
}

Estimator dvdz_estimator(const SliceSeries& ss, const Profiles& profiles, DerivativeMethod method) {
  switch (method) {
    case DerivativeMethod::kInSlice: return inslice_estimator(ss);
    case DerivativeMethod::kCentral: return central_estimator(ss);
    case DerivativeMethod::kSpline: break;
  }
  if (std::optional<Estimator> spline = spline_estimator(ss, profiles)) return std::move(*spline);
  return [n = ss.layout.slices()](std::span<const double>) { return std::vector<double>(n, kNaN); };
}

void apply_derivative_and_criteria(const AnalysisOptions& options, CaseSetup* setup, std::span<const int> usable,
                                   Profiles* profiles) {
  Profiles& P = *profiles;
  CaseSetup& S = *setup;
  switch (options.derivative) {
    case DerivativeMethod::kInSlice: P.dvdz = P.dvdz_inslice, P.dvdz_err = P.dvdz_inslice_err; break;
    case DerivativeMethod::kCentral: P.dvdz = P.dvdz_central, P.dvdz_err = P.dvdz_central_err; break;
    case DerivativeMethod::kSpline: P.dvdz = P.dvdz_spline, P.dvdz_err = P.dvdz_spline_err; break;
  }
  const double duration = shear_duration(S.window_start, S.shear_start);
  const std::size_t n = P.dvdz.size();
  std::vector<int> data(n, 0);
  S.max_strain = kNaN;
  for (std::size_t k = 0; k < n; ++k) {
    const double g = P.dvdz[k];
    P.gdot.push_back(std::abs(g));
    P.gdot_err.push_back(P.dvdz_err[k]);
    P.omega_paper.push_back(omega_paper(P.omega_y[k], g));
    P.strain.push_back(local_strain(std::abs(g), duration));
    data[k] = usable[k] && std::isfinite(g);
    if (data[k] && !(P.strain[k] <= S.max_strain)) S.max_strain = P.strain[k];
    P.theta_bar[k] *= theta_mirror_factor(g);
    P.talbot_rate.push_back(talbot_mean_rate(setup->aspect_ratio, (4.0 * P.S_planar[k] - 1.0) / 3.0, P.theta_bar[k]));
  }
  const StrainThreshold kin = resolve_strain_threshold(options.strain_kinematic, kPaperStrainKinematic, S.max_strain);
  StrainThreshold ori = resolve_strain_threshold(options.strain_orientation, kPaperStrainOrientation, S.max_strain);
  if (!options.strain_kinematic && ori.source == StrainThresholdSource::kRunLength && ori.value < kin.value) {
    ori.value = kin.value;
    ori.raised = true;
  }
  S.strain_kinematic = kin.value;
  S.strain_kinematic_source = kin.source;
  S.strain_orientation = ori.value;
  S.strain_orientation_source = ori.source;
  for (std::size_t k = 0; k < n; ++k) {
    P.kinematic_ok.push_back(strain_reached(data[k], P.strain[k], kin.value));
    P.orientation_ok.push_back(strain_reached(data[k], P.strain[k], ori.value));
  }
  for (const auto& [which, option, t, paper] :
       {std::tuple{"kinematic", "--strain-kinematic", kin, kPaperStrainKinematic},
        std::tuple{"orientation", "--strain-orientation", ori, kPaperStrainOrientation}}) {
    const std::string notice = excluded_slices_notice(which, option, t, paper, S.max_strain, P.z, P.strain, data);
    if (!notice.empty()) S.notices.push_back(notice);
  }
  P.S = select_order(options.order, P.S_planar, P.S_director3d, P.S_qtensor);
  P.S_err = select_order(options.order, P.S_planar_err, P.S_director3d_err, P.S_qtensor_err);
}

}  // namespace rodflow::analysis
