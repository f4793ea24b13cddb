// The case analysis file (docs/analysis-file.md; its dataset names are an interface read by
// `rodflow fit` and the reports) and the same tables as CSV: the one codec of this format.
//
//   /profiles/{z, z_mean, n, v, v_err, dvdz, dvdz_err, gdot, gdot_err, omega_y, omega_paper,
//              omega_err, S, S_err, S_planar(_err), S_director3d(_err), S_qtensor(_err),
//              theta_bar, theta_bar_err, phi, phi_err, strain, kinematic_ok, orientation_ok, zone,
//              dvdz_inslice(_err), dvdz_central(_err), dvdz_spline(_err), dvdz_creep, v_rescaled,
//              talbot_rate, S_drift_z, k_drift_z, drift_tested, steady_ok}
//   /orientation/{theta_edges, theta_centres, pdf, pdf_err, omega_theta, omega_theta_err,
//                 jeffery, counts}
//   /global  attributes S, S_err, S_planar(_err), S_director3d(_err), S_qtensor(_err), theta_bar,
//            theta_bar_err, s2d, k, k_err, k_chi2_dof, aspect_ratio, jeffery_orbit_average,
//            talbot_rate, kinematic_slices, orientation_slices, window_frames, bodies,
//            drift_tested_slices, drift_flagged_slices, drift_admitted_tested_slices,
//            drift_admitted_flagged_slices, drift_max_abs_z, drift_admitted_max_abs_z,
//            order_parameter, derivative
//   /transient/{time, gamma_g, gamma_min, S, S_planar, S_director3d, S_qtensor, height}
//   /zones/{shear_lo, shear_hi, creep_lo, creep_hi, creep_lambda, creep_lambda_err, creep_vc,
//           creep_zc, creep_rms_log, slip_velocity, drive_velocity, localized}  (scalar datasets)
//   /transverse/<shear|creep>/{y, n, v, omega_y, v_rescaled, omega_rescaled}
//   /parameters/scene (the trajectory's scene), /parameters/analysis (options),
//   /parameters/setup (what was inferred), /parameters/provenance; /parameters attributes
//   group (string) and replica (integer, 1-based) when the analysis was given them (a campaign's
//   realisations: options.group, options.replica).
// Angles in degrees, lengths in d, times in sqrt(d/g). Written atomically (common/atomic_output.h).
// CSV: profiles.csv, orientation.csv, transient.csv, zones.csv, global.csv,
// transverse_<zone>.csv, each with a header line.
//
// read_analysis_file() reads every dataset and attribute above back (for `rodflow report`, which
// tabulates and plots them: paper Figs. 2-5): the CaseResult (zones.zone, dvdz_creep, v_rescaled
// from /profiles; setup.notices split at newlines; the options and setup fields stored in
// /parameters), the scene's attributes and the provenance. A file without /profiles and /global
// is "not a rodflow analysis file"; a missing dataset or attribute is a DataError naming the file
// and the object, except the drift test's columns and attributes and the drift_threshold option
// (files written before the test: NaN z, drift_tested = steady_ok = 0, zero counts, threshold 2).
//
// read_analysis_profiles() reads only what the fits need (rodflow fit, fit/case_reader.h), from a
// rodflow analysis file or from another code's file holding just those objects: the /profiles
// datasets (z, gdot, omega_paper required; the others empty when absent; integer, float and enum
// types accepted), the /global attributes when present, every /parameters attribute as text and
// the order_parameter attribute of /profiles or /global.
#pragma once
#include <filesystem>
#include <memory>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/analysis/case_analysis.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::analysis {

// Object names of the analysis file (the interface other programs read).
namespace analysis_names {
inline constexpr const char* kProfiles = "/profiles";
inline constexpr const char* kOrientation = "/orientation";
inline constexpr const char* kGlobal = "/global";
inline constexpr const char* kTransient = "/transient";
inline constexpr const char* kZones = "/zones";
inline constexpr const char* kTransverse = "/transverse";
inline constexpr const char* kParameters = "/parameters";
inline constexpr const char* kScene = "/parameters/scene";
inline constexpr const char* kAnalysis = "/parameters/analysis";
inline constexpr const char* kSetup = "/parameters/setup";
inline constexpr const char* kProvenance = "/parameters/provenance";
inline constexpr const char* kOrderParameter = "order_parameter";  // attribute of /profiles and /global
inline constexpr const char* kSceneToml = "toml";                  // attribute of /parameters/scene
inline constexpr const char* kGroup = "group";                     // attribute of /parameters
inline constexpr const char* kReplica = "replica";                 // attribute of /parameters
}  // namespace analysis_names

struct AnalysisProvenance {
  std::string trajectory;       // path of the analysed trajectory
  std::string command_line;
  std::string code_version;
  std::string created;          // ISO 8601 UTC
};

// The analysis file at path, written atomically (AnalysisFileWriter(path).write(...)).
void write_analysis_file(const std::filesystem::path& path, const CaseResult& result,
                         const schema::TrajectoryHeader& header, const AnalysisProvenance& provenance);

// An analysis file opened before its result exists: the temporary is created at once (its
// failure, or another writer's lock, thrown here) and opened in HDF5 on another thread while the
// caller computes the result. The open is HDF5's own start in a process (library, free lists, the
// file's metadata cache): 2-3 ms that `rodflow analyze` would otherwise pay after the analysis,
// on one core. With an HDF5 built without thread safety the open runs here instead.
// Destroyed without write(), it removes the temporary (AtomicOutput).
class AnalysisFileWriter {
 public:
  explicit AnalysisFileWriter(const std::filesystem::path& path);
  ~AnalysisFileWriter();
  AnalysisFileWriter(const AnalysisFileWriter&) = delete;
  AnalysisFileWriter& operator=(const AnalysisFileWriter&) = delete;
  // Writes the file (once) and renames it over path; throws what the open threw.
  void write(const CaseResult& result, const schema::TrajectoryHeader& header, const AnalysisProvenance& provenance);

 private:
  struct Open;
  std::unique_ptr<Open> open_;
};

// An analysis file as read back.
struct AnalysisFile {
  std::filesystem::path path;
  CaseResult result;
  schema::SceneParameters scene;  // /parameters/scene: numbers, strings, and the TOML text
  AnalysisProvenance provenance;
  std::string trajectory_source;  // /parameters/provenance trajectory_source
};

// Throws DataError naming the file (no such file, not HDF5, not an analysis file, missing object).
AnalysisFile read_analysis_file(const std::filesystem::path& path);

// The per-slice profiles and global values the fits read (see the top of this file).
struct AnalysisProfiles {
  std::vector<double> z, gdot, gdot_err, omega_paper, omega_err, S, S_err;
  std::vector<double> S_planar, S_planar_err, S_director3d, S_director3d_err, S_qtensor, S_qtensor_err;
  std::vector<double> theta_bar, kinematic_ok, orientation_ok;
  std::vector<double> S_drift_z, k_drift_z, drift_tested, steady_ok;  // empty when absent (drift_test.h)
  std::optional<double> global_S, global_S_err, global_theta_bar, global_aspect_ratio;
  std::map<std::string, std::string> parameters;  // "scene.aspect_ratio" -> "2", numbers with 17 digits
  std::optional<std::string> order_parameter;     // /profiles, else /global attribute
};

// Throws DataError naming the file (no such file, not HDF5, no /profiles, a missing required
// dataset, a profile that is not one-dimensional or not numeric).
AnalysisProfiles read_analysis_profiles(const std::filesystem::path& path);

// Writes the CSV tables into dir (created when missing), each file atomically.
void write_analysis_csv(const std::filesystem::path& dir, const CaseResult& result);

}  // namespace rodflow::analysis
