// The delete-one jackknife standard error of an estimate over n resampling units (Efron & Tibshirani,
// An Introduction to the Bootstrap, 1993, Ch. 11; with clusters as units it is the cluster
// jackknife): from the n estimates theta_(i) made without unit i,
//     theta_(.) = mean of theta_(i),   se^2 = (n - 1)/n * sum_i (theta_(i) - theta_(.))^2.
// For a mean of n values it is exactly sd/sqrt(n). Used by the collapse fit (fit/collapse_fit.h),
// whose units are realisations (runs), with a Student-t interval on n - 1 degrees of freedom.
#pragma once
#include <span>

namespace rodflow::stats {

struct JackknifeResult {
  bool ok = false;    // at least two units, every leave-one-out estimate finite
  int units = 0;
  double mean = 0;    // theta_(.)
  double se = 0;      // the jackknife standard error
};

JackknifeResult delete_one_jackknife(std::span<const double> leave_one_out);

}  // namespace rodflow::stats
