// The report's Steadiness section (docs/report.md): one row per case, read from its analysis file
// (analysis_file.h): the slices with data in the averaging window, how many pass the paper's
// local-strain criteria (Sec. II, App. B: strain 5 for kinematics, 10 for orientation, unless the
// analysis was run with other thresholds, which the row shows), the lowest strain among the
// admitted slices against its threshold, and the drift test (analysis/drift_test.h: S and
// k = -omega_paper/gdot in the window's two halves): slices tested, flagged (|z| above the
// threshold), untested, and the largest |z|, over every slice with data and over the admitted ones.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "rodflow/analysis/analysis_file.h"
#include "rodflow/report/data_table.h"
#include "rodflow/report/table.h"

namespace rodflow::report {

struct SteadinessRow {
  std::string name;
  std::size_t window_frames = 0;
  double window_start = 0, window_end = 0;
  std::size_t slices = 0;                               // slices with data (finite v)
  std::size_t kinematic_ok = 0, orientation_ok = 0;
  double strain_kinematic = 0, strain_orientation = 0;  // thresholds used
  std::string strain_kinematic_source, strain_orientation_source;  // how each was chosen (analysis_options.h)
  double min_strain_kinematic = 0, min_strain_orientation = 0;  // lowest strain of the kinematic_ok /
                                                                // orientation_ok slices (NaN: none)
  std::size_t tested = 0, flagged = 0, untested = 0;    // over the slices with data
  std::size_t admitted_tested = 0, admitted_flagged = 0;
  double max_abs_z = 0, admitted_max_abs_z = 0;         // NaN when nothing was tested
  double drift_threshold = 2;
};

// From the per-slice columns of the file (a file written before the drift test: all untested).
SteadinessRow steadiness_row(const std::string& name, const analysis::AnalysisFile& file);

// For report.md (formatted cells) and for steadiness.csv (one number per column, empty for none,
// with its units: data_table.h).
Table steadiness_table(const std::vector<SteadinessRow>& rows);
DataTable steadiness_csv_table(const std::vector<SteadinessRow>& rows);

// The Markdown section: a heading, what the columns mean, the table.
std::string steadiness_section(const std::vector<SteadinessRow>& rows);

}  // namespace rodflow::report
