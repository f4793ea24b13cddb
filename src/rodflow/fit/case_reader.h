// Reading the per-case profiles the fits use (case_profile.h) from two kinds of file:
//
// (a) rodflow analysis files (HDF5, written by `rodflow analyze`, docs/analysis-file.md), read by
//     the analysis-file codec (analysis::read_analysis_profiles):
//     /profiles/{z, gdot, gdot_err, omega_paper, omega_err, S, S_err, S_planar, S_director3d,
//     S_qtensor (+ _err), theta_bar, kinematic_ok, orientation_ok}  one value per slice, and the
//     optional drift-test columns S_drift_z, k_drift_z, steady_ok (in /profiles, else /slices);
//     /global attributes S, S_err, theta_bar, aspect_ratio; /parameters attributes (and those of
//     its subgroups, as "group.key") kept as text. The case name is the /parameters attribute
//     name (or case, scene.name), else the file name without ".analysis.h5"; aspect_ratio comes
//     from /global, else /parameters[.group]; the definition of S from an order_parameter
//     attribute on /profiles or /global, else in /parameters (at any depth). The realisation:
//     /parameters attributes group (text; absent: the case name) and replica (integer >= 0).
//
// (b) CSV profile tables, for tabulated published data or other codes (docs/fit-csv.md):
//       # case: R2_mu0.3           optional; default: the file name without extension
//       # aspect_ratio: 2          optional; needed by the Jeffery/Talbot comparison
//       # order_parameter: planar  optional; which definition the column S is
//       z,gdot,omega_paper,S,omega_err,S_err
//       1.0,0.412,-0.151,0.55,0.004,0.01
//     Lines starting with '#' are comments; "# key: value" comments are metadata (unknown keys
//     are kept as parameters). The first other line names the columns, separated by commas.
//     Required columns: z, gdot (|dv_x/dz|), omega_paper (the paper's sign: -gdot/2 for spheres),
//     S (or one of S_planar, S_director3d, S_qtensor). Optional: gdot_err, omega_err, S_err,
//     S_planar, S_director3d, S_qtensor and their _err, theta_bar [deg], kinematic_ok,
//     orientation_ok, steady_ok (0/1, true/false), S_drift_z, k_drift_z. "# group:" and
//     "# replica:" name the realisation. Other columns are ignored. Empty fields and "nan" are
//     missing values. Units are the paper's reduced units (d, sqrt(d/g)).
//
// Every failure throws DataError with one line that names the file (and line) and what is wrong.
#pragma once
#include <filesystem>

#include "rodflow/fit/case_profile.h"

namespace rodflow::fit {

CaseProfile read_analysis_h5(const std::filesystem::path& path);
CaseProfile read_profile_csv(const std::filesystem::path& path);
// By extension: .h5/.hdf5 -> read_analysis_h5, .csv -> read_profile_csv; validates the result.
CaseProfile read_case_file(const std::filesystem::path& path);

}  // namespace rodflow::fit
