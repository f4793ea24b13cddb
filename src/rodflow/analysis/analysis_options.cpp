// Validation of the analysis options and the string conversions of its enums (analysis_options.h).
#include "rodflow/analysis/analysis_options.h"

#include <array>
#include <cmath>
#include <utility>

namespace rodflow::analysis {

namespace {

// The one table of words per enum: to_string and from_string both read it.
template <class E, std::size_t N>
std::string word_of(const std::array<std::pair<E, const char*>, N>& table, E value) {
  for (const auto& [e, w] : table)
    if (e == value) return w;
  return "unknown";
}

template <class E, std::size_t N>
bool parse_word(const std::array<std::pair<E, const char*>, N>& table, std::string_view word, E* out) {
  for (const auto& [e, w] : table) {
    if (word == w) {
      *out = e;
      return true;
    }
  }
  return false;
}

constexpr std::array<std::pair<DerivativeMethod, const char*>, 3> kDerivativeWords{{
    {DerivativeMethod::kInSlice, "inslice"}, {DerivativeMethod::kCentral, "central"}, {DerivativeMethod::kSpline, "spline"}}};
constexpr std::array<std::pair<ShearStartSource, const char*>, 4> kShearStartWords{{
    {ShearStartSource::kOption, "option"}, {ShearStartSource::kScene, "scene"},
    {ShearStartSource::kWallMotion, "wall motion"}, {ShearStartSource::kFirstFrame, "first frame"}}};
constexpr std::array<std::pair<StrainThresholdSource, const char*>, 3> kThresholdWords{{
    {StrainThresholdSource::kOption, "option"}, {StrainThresholdSource::kPaper, "auto (paper)"},
    {StrainThresholdSource::kRunLength, "auto (run length)"}}};
constexpr std::array<std::pair<WindowSource, const char*>, 3> kWindowWords{{
    {WindowSource::kOption, "option"}, {WindowSource::kAutoStrain, "auto (global strain)"},
    {WindowSource::kAutoMidpoint, "auto (midpoint)"}}};
constexpr std::array<std::pair<DriveVelocitySource, const char*>, 3> kDriveWords{{
    {DriveVelocitySource::kDrivingWall, "driving wall"}, {DriveVelocitySource::kSceneVTilde, "scene v_tilde"},
    {DriveVelocitySource::kUnknown, "unknown"}}};

}  // namespace

std::string to_string(DerivativeMethod m) { return word_of(kDerivativeWords, m); }
bool from_string(std::string_view word, DerivativeMethod* out) { return parse_word(kDerivativeWords, word, out); }
std::string to_string(ShearStartSource s) { return word_of(kShearStartWords, s); }
bool from_string(std::string_view word, ShearStartSource* out) { return parse_word(kShearStartWords, word, out); }
std::string to_string(WindowSource s) { return word_of(kWindowWords, s); }
std::string to_string(StrainThresholdSource s) { return word_of(kThresholdWords, s); }
bool from_string(std::string_view word, StrainThresholdSource* out) { return parse_word(kThresholdWords, word, out); }
std::string to_string(DriveVelocitySource s) { return word_of(kDriveWords, s); }
bool from_string(std::string_view word, DriveVelocitySource* out) { return parse_word(kDriveWords, word, out); }

bool from_string(std::string_view word, WindowSource* out) {
  if (parse_word(kWindowWords, word, out)) return true;
  if (word.starts_with("auto (global strain ")) {
    *out = WindowSource::kAutoStrain;
    return true;
  }
  if (word.starts_with("auto (midpoint of the driven run")) {
    *out = WindowSource::kAutoMidpoint;
    return true;
  }
  return false;
}

std::string window_source_description(WindowSource s, double auto_window_strain) {
  switch (s) {
    case WindowSource::kOption: return "option";
    case WindowSource::kAutoStrain: return "auto (global strain " + std::to_string(auto_window_strain) + ")";
    case WindowSource::kAutoMidpoint:
      return "auto (midpoint of the driven run: the global strain " + std::to_string(auto_window_strain) +
             " is reached later or never)";
  }
  return to_string(s);
}

bool AnalysisOptions::IsValid(std::string* why) const {
  auto bad = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(slice > 0.0) || !std::isfinite(slice)) return bad("slice must be a positive thickness");
  if (!(bulk >= 0.0) || !std::isfinite(bulk)) return bad("bulk must be >= 0");
  if (strain_kinematic && !(*strain_kinematic >= 0.0))
    return bad("strain_kinematic must be >= 0");
  if (strain_orientation && !(*strain_orientation >= 0.0))
    return bad("strain_orientation must be >= 0");
  if (!(auto_window_strain >= 0.0)) return bad("auto_window_strain must be >= 0");
  if (theta_bins < 2 || theta_bins % 2 != 0) return bad("theta_bins must be an even number >= 2 (mirror symmetry)");
  if (!(transverse_bin > 0.0)) return bad("transverse_bin must be positive");
  if (!(min_bodies >= 0.0)) return bad("min_bodies must be >= 0");
  if (min_blocks < 2) return bad("min_blocks must be >= 2 (an error needs 2 blocks)");
  if (!(drift_threshold > 0.0) || !std::isfinite(drift_threshold)) return bad("drift_threshold must be a positive |z|");
  if (shear_start && !std::isfinite(*shear_start)) return bad("shear_start must be finite");
  if (window_start && !std::isfinite(*window_start)) return bad("window_start must be finite");
  if (replica < 0) return bad("replica must be >= 1 (or 0: not a replica)");
  if (replica > 0 && group.empty()) return bad("replica needs group (the case it is a replica of)");
  if (group.find('\n') != std::string::npos) return bad("group must be one line");
  return true;
}

}  // namespace rodflow::analysis
