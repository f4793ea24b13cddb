// The slice profiles as a text table (profile_listing.h).
#include "rodflow/analysis/profile_listing.h"

#include <cmath>
#include <cstdio>

namespace rodflow::analysis {
namespace {

std::string cell(double v, const char* format) {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string threshold(double value, StrainThresholdSource source) {
  return cell(value, "%.3g") + " (" + to_string(source) + ")";
}

}  // namespace

std::string profile_listing(const CaseResult& r) {
  const Profiles& p = r.profiles;
  const CaseSetup& s = r.setup;
  std::string out = "slice profiles: window " + cell(s.window_start, "%.6g") + " to " + cell(s.t_end, "%.6g") +
                    ", shear start " + cell(s.shear_start, "%.6g") + " (" + to_string(s.shear_start_source) +
                    "); strain thresholds kinematic " + threshold(s.strain_kinematic, s.strain_kinematic_source) +
                    ", orientation " + threshold(s.strain_orientation, s.strain_orientation_source) +
                    "; z in d, v in sqrt(g d), gdot and omega in sqrt(g/d), theta in deg\n";
  char line[320];
  std::snprintf(line, sizeof line, "%7s %7s %8s %7s %8s %7s %9s %8s %6s %6s %7s %6s %6s %7s  %s\n", "z", "n", "v",
                "v_err", "gdot", "err", "omega", "err", "S", "err", "theta", "err", "phi", "strain", "used");
  out += line;
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    const bool kin = p.kinematic_ok[k] != 0, ori = p.orientation_ok[k] != 0;
    const std::string used = kin && ori ? "kinematic+orientation" : kin ? "kinematic" : ori ? "orientation" : "-";
    std::snprintf(line, sizeof line, "%7s %7s %8s %7s %8s %7s %9s %8s %6s %6s %7s %6s %6s %7s  %s\n",
                  cell(p.z[k], "%.3g").c_str(), cell(p.n[k], "%.1f").c_str(), cell(p.v[k], "%.4f").c_str(),
                  cell(p.v_err[k], "%.4f").c_str(), cell(p.gdot[k], "%.4f").c_str(), cell(p.gdot_err[k], "%.4f").c_str(),
                  cell(p.omega_paper[k], "%.5f").c_str(), cell(p.omega_err[k], "%.5f").c_str(),
                  cell(p.S[k], "%.3f").c_str(), cell(p.S_err[k], "%.3f").c_str(), cell(p.theta_bar[k], "%.1f").c_str(),
                  cell(p.theta_bar_err[k], "%.1f").c_str(), cell(p.phi[k], "%.3f").c_str(),
                  cell(p.strain[k], "%.3g").c_str(), used.c_str());
    out += line;
  }
  return out;
}

}  // namespace rodflow::analysis
