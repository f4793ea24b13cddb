// Test helper: writes a tiny rodflow analysis file (docs/analysis-file.md: /profiles,
// /global, /parameters with the interface names) with the HDF5 C API, so the fit's reader and
// `rodflow fit` can be tested without the analysis module. Only the datasets the fits read.
#pragma once
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "rodflow/fit/case_profile.h"

namespace rodflow::fit::test {

inline void h5_write_doubles(hid_t group, const std::string& name, const std::vector<double>& v) {
  hsize_t dims[1] = {v.size()};
  hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t ds = H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error("cannot create " + name);
  H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(ds);
  H5Sclose(space);
}

inline void h5_write_flags(hid_t group, const std::string& name, const std::vector<std::uint8_t>& v) {
  hsize_t dims[1] = {v.size()};
  hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t ds = H5Dcreate2(group, name.c_str(), H5T_STD_U8LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(ds, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(ds);
  H5Sclose(space);
}

inline void h5_attr_double(hid_t obj, const std::string& name, double value) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(a);
  H5Sclose(space);
}

inline void h5_attr_int(hid_t obj, const std::string& name, int value) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name.c_str(), H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_INT, &value);
  H5Aclose(a);
  H5Sclose(space);
}

inline void h5_attr_string(hid_t obj, const std::string& name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value.c_str());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

// Writes the profile's columns under their interface names (the drift-test columns S_drift_z,
// k_drift_z, steady_ok too when given); the case name and R go to /parameters/scene (as the
// analysis writer copies the scene), R also to /global; group and replica (when set) are
// attributes of /parameters.
// layout kFitHelper: uint8 flags, order_parameter in /parameters/analysis.
// layout kAnalysisWriter: int32 flags and order_parameter attributes on /profiles and /global,
// as src/rodflow/analysis/analysis_file.cpp writes them.
enum class Layout { kFitHelper, kAnalysisWriter };

inline void h5_write_ints(hid_t group, const std::string& name, const std::vector<std::uint8_t>& v) {
  std::vector<int> w(v.begin(), v.end());
  hsize_t dims[1] = {w.size()};
  hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t ds = H5Dcreate2(group, name.c_str(), H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, w.data());
  H5Dclose(ds);
  H5Sclose(space);
}

inline void write_analysis_file(const std::filesystem::path& path, const CaseProfile& c,
                                Layout layout = Layout::kFitHelper) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot create " + path.string());
  hid_t prof = H5Gcreate2(f, "/profiles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  auto put = [&](const char* name, const std::vector<double>& v) {
    if (!v.empty()) h5_write_doubles(prof, name, v);
  };
  put("z", c.z);
  put("gdot", c.gdot);
  put("gdot_err", c.gdot_err);
  put("omega_paper", c.omega_paper);
  put("omega_err", c.omega_err);
  put("S", c.S);
  put("S_err", c.S_err);
  put("theta_bar", c.theta_bar);
  for (OrderParameter p : kAllOrderParameters) {
    put((std::string("S_") + to_string(p)).c_str(), c.S_by[static_cast<int>(p)]);
    put((std::string("S_") + to_string(p) + "_err").c_str(), c.S_by_err[static_cast<int>(p)]);
  }
  const bool writer = layout == Layout::kAnalysisWriter;
  auto flags = writer ? h5_write_ints : h5_write_flags;
  if (!c.kinematic_ok.empty()) flags(prof, "kinematic_ok", c.kinematic_ok);
  if (!c.orientation_ok.empty()) flags(prof, "orientation_ok", c.orientation_ok);
  put("S_drift_z", c.S_drift_z);
  put("k_drift_z", c.k_drift_z);
  if (!c.steady_ok.empty()) h5_write_flags(prof, "steady_ok", c.steady_ok);
  if (writer && !c.s_definition.empty()) h5_attr_string(prof, "order_parameter", c.s_definition);
  H5Gclose(prof);
  hid_t global = H5Gcreate2(f, "/global", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (!std::isnan(c.aspect_ratio)) h5_attr_double(global, "aspect_ratio", c.aspect_ratio);
  h5_attr_double(global, "S", 0.5);
  h5_attr_double(global, "theta_bar", 8.0);
  H5Gclose(global);
  hid_t params = H5Gcreate2(f, "/parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (!c.group.empty()) h5_attr_string(params, "group", c.group);
  if (c.replica > 0) h5_attr_int(params, "replica", c.replica);
  hid_t scene = H5Gcreate2(params, "scene", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (!c.name.empty()) h5_attr_string(scene, "name", c.name);
  h5_attr_string(scene, "kind", "cs");
  h5_attr_double(scene, "mu_p", 0.3);
  H5Gclose(scene);
  hid_t analysis = H5Gcreate2(params, "analysis", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (!writer && !c.s_definition.empty()) h5_attr_string(analysis, "order_parameter", c.s_definition);
  H5Gclose(analysis);
  H5Gclose(params);
  H5Fclose(f);
}

}  // namespace rodflow::fit::test
