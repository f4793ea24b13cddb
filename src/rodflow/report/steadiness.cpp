// The report's Steadiness section (steadiness.h).
#include "rodflow/report/steadiness.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "rodflow/analysis/strain_criterion.h"

namespace rodflow::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double max_finite(double a, double b) {
  if (!std::isfinite(b)) return a;
  return std::isfinite(a) ? std::max(a, b) : b;
}
double min_finite(double a, double b) {
  if (!std::isfinite(b)) return a;
  return std::isfinite(a) ? std::min(a, b) : b;
}

std::string cell(double v, int digits = 3) { return std::isfinite(v) ? format_value(v, digits) : "–"; }
std::string count(std::size_t n) { return std::to_string(n); }
// "12.4 (5)": the lowest strain of the admitted slices and the threshold it was compared with
// ("(0.42 auto)" for a threshold lowered to a short run).
std::string strain_cell(double lowest, double threshold, const std::string& source) {
  const bool lowered = source == analysis::to_string(analysis::StrainThresholdSource::kRunLength);
  return cell(lowest) + " (" + cell(threshold) + (lowered ? " auto" : "") + ")";
}

}  // namespace

SteadinessRow steadiness_row(const std::string& name, const analysis::AnalysisFile& file) {
  const analysis::CaseResult& r = file.result;
  const analysis::Profiles& p = r.profiles;
  SteadinessRow row;
  row.name = name;
  row.window_frames = r.global.window_frames;
  row.window_start = r.setup.window_start;
  row.window_end = r.setup.t_end;
  row.strain_kinematic = r.setup.strain_kinematic;
  row.strain_orientation = r.setup.strain_orientation;
  row.strain_kinematic_source = analysis::to_string(r.setup.strain_kinematic_source);
  row.strain_orientation_source = analysis::to_string(r.setup.strain_orientation_source);
  row.drift_threshold = r.options.drift_threshold;
  row.min_strain_kinematic = row.min_strain_orientation = kNaN;
  row.max_abs_z = row.admitted_max_abs_z = kNaN;
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    if (!std::isfinite(p.v[k])) continue;  // no data in the window
    ++row.slices;
    const bool kin = p.kinematic_ok[k] != 0, ori = p.orientation_ok[k] != 0;
    row.kinematic_ok += kin ? 1 : 0;
    row.orientation_ok += ori ? 1 : 0;
    if (kin) row.min_strain_kinematic = min_finite(row.min_strain_kinematic, p.strain[k]);
    if (ori) row.min_strain_orientation = min_finite(row.min_strain_orientation, p.strain[k]);
    const bool tested = k < p.drift_tested.size() && p.drift_tested[k] != 0;
    if (!tested) {
      ++row.untested;
      continue;
    }
    const bool flagged = !(k < p.steady_ok.size() && p.steady_ok[k] != 0);
    const double abs_z = max_finite(std::abs(p.S_drift_z[k]), std::abs(p.k_drift_z[k]));
    ++row.tested;
    row.flagged += flagged ? 1 : 0;
    row.max_abs_z = max_finite(row.max_abs_z, abs_z);
    if (!kin && !ori) continue;
    ++row.admitted_tested;
    row.admitted_flagged += flagged ? 1 : 0;
    row.admitted_max_abs_z = max_finite(row.admitted_max_abs_z, abs_z);
  }
  return row;
}

Table steadiness_table(const std::vector<SteadinessRow>& rows) {
  Table t;
  t.caption = "Steadiness: the local-strain criteria (paper Sec. II, App. B) and the drift test (S and "
              "k = -omega_paper/gdot, second against first half of the window; flagged when |z| exceeds the threshold)";
  t.header = {"case", "window", "frames", "slices", "kinematic_ok", "orientation_ok",
              "lowest strain kinematic_ok (threshold)", "lowest strain orientation_ok (threshold)", "drift-tested",
              "drift-flagged", "untested", "admitted: flagged/tested", "max |z| (admitted)", "|z| threshold"};
  for (const SteadinessRow& r : rows)
    t.rows.push_back({r.name, cell(r.window_start, 4) + "–" + cell(r.window_end, 4), count(r.window_frames),
                      count(r.slices), count(r.kinematic_ok), count(r.orientation_ok),
                      strain_cell(r.min_strain_kinematic, r.strain_kinematic, r.strain_kinematic_source),
                      strain_cell(r.min_strain_orientation, r.strain_orientation, r.strain_orientation_source), count(r.tested), count(r.flagged),
                      count(r.untested), count(r.admitted_flagged) + "/" + count(r.admitted_tested),
                      cell(r.max_abs_z) + " (" + cell(r.admitted_max_abs_z) + ")", cell(r.drift_threshold)});
  return t;
}

DataTable steadiness_csv_table(const std::vector<SteadinessRow>& rows) {
  DataTable t;
  t.caption = "Steadiness, one number per column";
  const auto n = [](const char* name, const char* unit, const char* what) { return number_column(name, name, unit, what); };
  t.columns = {text_column("case", "the realisation"),
               n("window_start", "sqrt(d/g)", "start of the averaging window"),
               n("window_end", "sqrt(d/g)", "last frame's time"),
               n("window_frames", "1", "frames in the window"),
               n("slices", "1", "slices with data"),
               n("kinematic_ok", "1", "slices that reached the kinematic strain threshold"),
               n("orientation_ok", "1", "slices that reached the orientation strain threshold"),
               n("strain_kinematic", "1", "kinematic local-strain threshold used"),
               text_column("strain_kinematic_source", "how it was chosen: option, auto (paper), auto (run length)"),
               n("strain_orientation", "1", "orientation local-strain threshold used"),
               text_column("strain_orientation_source", "how it was chosen: option, auto (paper), auto (run length)"),
               n("min_strain_kinematic_ok", "1", "lowest local strain of a kinematic_ok slice"),
               n("min_strain_orientation_ok", "1", "lowest local strain of an orientation_ok slice"),
               n("drift_tested", "1", "slices drift-tested"),
               n("drift_flagged", "1", "slices flagged by the drift test"),
               n("drift_untested", "1", "slices with data not drift-tested"),
               n("admitted_tested", "1", "admitted slices drift-tested"),
               n("admitted_flagged", "1", "admitted slices flagged"),
               n("max_abs_z", "1", "largest |z| of the drift test"),
               n("admitted_max_abs_z", "1", "largest |z| over the admitted slices"),
               n("drift_threshold", "1", "|z| above which a slice drifts")};
  const auto num = [](double v) { return number_cell(v, 6); };
  const auto cnt = [](std::size_t v) { return count_cell(static_cast<std::int64_t>(v)); };
  for (const SteadinessRow& r : rows)
    t.rows.push_back({text_cell(r.name), num(r.window_start), num(r.window_end), cnt(r.window_frames), cnt(r.slices),
                      cnt(r.kinematic_ok), cnt(r.orientation_ok), num(r.strain_kinematic),
                      text_cell(r.strain_kinematic_source), num(r.strain_orientation),
                      text_cell(r.strain_orientation_source), num(r.min_strain_kinematic),
                      num(r.min_strain_orientation), cnt(r.tested), cnt(r.flagged), cnt(r.untested),
                      cnt(r.admitted_tested), cnt(r.admitted_flagged), num(r.max_abs_z), num(r.admitted_max_abs_z),
                      num(r.drift_threshold)});
  return t;
}

std::string steadiness_section(const std::vector<SteadinessRow>& rows) {
  std::size_t flagged = 0, tested = 0, untested = 0, lowered = 0;
  for (const SteadinessRow& r : rows) {
    flagged += r.admitted_flagged;
    tested += r.admitted_tested;
    untested += r.untested;
    lowered += r.strain_kinematic < analysis::kPaperStrainKinematic || r.strain_orientation < analysis::kPaperStrainOrientation
                   ? 1
                   : 0;
  }
  std::ostringstream md;
  md << "## Steadiness\n\n"
     << "Slices count when the local strain they have accumulated at the start of the averaging window reaches "
        "the paper's thresholds (5 for the kinematics, 10 for the orientation; the thresholds used are in brackets, "
        "'auto' marking one lowered to a run too short for the paper's: half its largest local strain). "
        "The drift test compares, per slice, S and k = -omega_paper/gdot in the first and second half of the window: "
        "z = (second - first)/sqrt(err1^2 + err2^2) with block-averaged errors; a slice is flagged when |z| exceeds "
        "the threshold for either, and an untested slice (a half too short, no noise estimate, or gdot not resolved "
        "from zero for both) is not counted as steady. A steady window flags about 5% of slices per quantity by "
        "chance (about 10% for either of the two). Columns per case: all slices with data, then the admitted ones (kinematic_ok or orientation_ok).\n\n";
  md << "Over the admitted slices of " << rows.size() << " case" << (rows.size() == 1 ? "" : "s") << ": " << flagged
     << " of " << tested << " tested slices flagged; " << untested << " slices with data untested";
  if (lowered > 0) md << "; " << lowered << " case" << (lowered == 1 ? "" : "s") << " analysed with thresholds below the paper's";
  md << ".\n\n" << to_markdown(steadiness_table(rows)) << "\n";
  return md.str();
}

}  // namespace rodflow::report
