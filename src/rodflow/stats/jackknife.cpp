// Delete-one jackknife standard error (jackknife.h).
#include "rodflow/stats/jackknife.h"

#include <cmath>

namespace rodflow::stats {

JackknifeResult delete_one_jackknife(std::span<const double> leave_one_out) {
  JackknifeResult r;
  r.units = static_cast<int>(leave_one_out.size());
  if (r.units < 2) return r;
  double sum = 0;
  for (double v : leave_one_out) {
    if (!std::isfinite(v)) return r;
    sum += v;
  }
  const double n = static_cast<double>(r.units);
  r.mean = sum / n;
  double ss = 0;
  for (double v : leave_one_out) ss += (v - r.mean) * (v - r.mean);
  r.se = std::sqrt((n - 1) / n * ss);
  r.ok = true;
  return r;
}

}  // namespace rodflow::stats
