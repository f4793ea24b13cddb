// Reading case profiles (case_reader.h): round trips through a tiny analysis file and a CSV
// table, the same fit from both, and one-line errors that name the file for bad inputs.
#include "rodflow/fit/case_reader.h"

#include <cmath>
#include <fstream>

#include "fit/analysis_file_writer.h"
#include "fit/synthetic_cases.h"
#include "rodflow/common/error.h"
#include "rodflow/fit/collapse_fit.h"
#include "test_util.h"

namespace rodflow::fit {
namespace {

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string error_of(const std::filesystem::path& p) {
  try {
    read_case_file(p);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseReader, AnalysisFileRoundTrip) {
  rodflow::test::TempDir dir;
  auto cases = test::make_synthetic_cases({}, 3);
  CaseProfile c = cases[2];
  c.name = "R2_mu0.3";
  c.kinematic_ok.assign(c.size(), 1);
  c.kinematic_ok[0] = 0;
  c.orientation_ok.assign(c.size(), 1);
  const auto path = dir / "R2.analysis.h5";
  test::write_analysis_file(path, c);
  const CaseProfile r = read_case_file(path);
  EXPECT_EQ(r.name, "R2_mu0.3");
  EXPECT_EQ(r.source, path.string());
  EXPECT_EQ(r.aspect_ratio, c.aspect_ratio);
  EXPECT_EQ(r.s_definition, "planar");
  EXPECT_EQ(r.z, c.z);  // float64 on disk: bit-exact
  EXPECT_EQ(r.gdot, c.gdot);
  EXPECT_EQ(r.omega_paper, c.omega_paper);
  EXPECT_EQ(r.omega_err, c.omega_err);
  EXPECT_EQ(r.S, c.S);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r.S_by[k], c.S_by[k]);
  EXPECT_EQ(r.kinematic_ok, c.kinematic_ok);
  EXPECT_EQ(r.global_S, 0.5);
  EXPECT_EQ(r.parameters.at("scene.kind"), "cs");
  EXPECT_EQ(r.parameters.at("scene.mu_p"), "0.29999999999999999");
}

TEST(CaseReader, AnalysisWriterLayoutInt32FlagsAndProfilesAttribute) {
  rodflow::test::TempDir dir;
  CaseProfile c = test::make_synthetic_cases({}, 4)[1];
  c.s_definition = "qtensor";
  c.kinematic_ok.assign(c.size(), 1);
  c.orientation_ok.assign(c.size(), 0);
  c.orientation_ok[3] = 1;
  test::write_analysis_file(dir / "w.analysis.h5", c, test::Layout::kAnalysisWriter);
  const CaseProfile r = read_case_file(dir / "w.analysis.h5");
  EXPECT_EQ(r.s_definition, "qtensor");
  EXPECT_EQ(r.kinematic_ok, c.kinematic_ok);
  EXPECT_EQ(r.orientation_ok, c.orientation_ok);
}

TEST(CaseReader, RealisationAndDriftColumnsFromAnAnalysisFile) {
  rodflow::test::TempDir dir;
  CaseProfile c = test::make_synthetic_cases({}, 3)[1];
  c.name = "R2.r3";
  c.group = "R2";
  c.replica = 3;
  c.steady_ok.assign(c.size(), 1);
  c.steady_ok[2] = 0;
  c.S_drift_z.assign(c.size(), 0.5);
  c.S_drift_z[2] = 3.1;
  c.k_drift_z.assign(c.size(), CaseProfile::kUnknown);
  test::write_analysis_file(dir / "r3.analysis.h5", c);
  const CaseProfile r = read_case_file(dir / "r3.analysis.h5");
  EXPECT_EQ(r.group, "R2");
  EXPECT_EQ(r.group_name(), "R2");
  EXPECT_EQ(r.replica, 3);
  EXPECT_EQ(r.steady_ok, c.steady_ok);
  EXPECT_FALSE(r.steady(2));
  EXPECT_EQ(r.S_drift_z, c.S_drift_z);
  ASSERT_EQ(r.k_drift_z.size(), c.size());
  EXPECT_TRUE(std::isnan(r.k_drift_z[0]));
  // Without the attributes: group = the case name, replica 0; no drift columns: all steady.
  CaseProfile plain = test::make_synthetic_cases({}, 3)[0];
  test::write_analysis_file(dir / "plain.analysis.h5", plain);
  const CaseProfile q = read_case_file(dir / "plain.analysis.h5");
  EXPECT_EQ(q.group_name(), q.name);
  EXPECT_EQ(q.replica, 0);
  EXPECT_TRUE(q.steady_ok.empty());
  EXPECT_TRUE(q.steady(0));
}

TEST(CaseReader, CsvRealisationAndSteadyColumn) {
  rodflow::test::TempDir dir;
  write_text(dir / "r.csv", "# case: R2.r2\n# group: R2\n# replica: 2\nz,gdot,omega_paper,S,steady_ok,S_drift_z\n"
                            "1,0.5,-0.2,0.6,1,0.3\n3,0.4,-0.15,0.6,0,2.5\n");
  const CaseProfile r = read_case_file(dir / "r.csv");
  EXPECT_EQ(r.group, "R2");
  EXPECT_EQ(r.replica, 2);
  EXPECT_EQ(r.steady_ok, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(r.S_drift_z, (std::vector<double>{0.3, 2.5}));
  write_text(dir / "bad.csv", "# replica: two\nz,gdot,omega_paper,S\n1,0.5,-0.2,0.6\n");
  EXPECT_NE(error_of(dir / "bad.csv").find("bad.csv: replica 'two' is not a non-negative integer"), std::string::npos)
      << error_of(dir / "bad.csv");
  write_text(dir / "flag.csv", "z,gdot,omega_paper,S,steady_ok\n1,0.5,-0.2,0.6,2\n");
  EXPECT_NE(error_of(dir / "flag.csv").find("'steady_ok' must be 0 or 1"), std::string::npos);
}

TEST(CaseReader, NameFromFileWhenParametersHaveNone) {
  rodflow::test::TempDir dir;
  CaseProfile c = test::make_synthetic_cases({}, 3)[0];
  c.name.clear();
  test::write_analysis_file(dir / "R3_long.analysis.h5", c);
  EXPECT_EQ(read_case_file(dir / "R3_long.analysis.h5").name, "R3_long");
}

TEST(CaseReader, CsvTableAndTheSameFitFromBothFormats) {
  rodflow::test::TempDir dir;
  const auto cases = test::make_synthetic_cases({}, 8);
  std::vector<CaseProfile> from_h5, from_csv;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const CaseProfile& c = cases[k];
    const auto h5 = dir / (c.name + ".analysis.h5");
    test::write_analysis_file(h5, c);
    from_h5.push_back(read_case_file(h5));
    std::ostringstream csv;
    csv.precision(17);
    csv << "# case: " << c.name << "\n# aspect_ratio: " << c.aspect_ratio << "\n# order_parameter: planar\n";
    csv << "# a plain comment line\n";
    csv << "z, gdot, omega_paper, S, omega_err, S_err, gdot_err, S_planar, S_director3d, S_qtensor, theta_bar, v\n";
    for (std::size_t i = 0; i < c.size(); ++i)
      csv << c.z[i] << "," << c.gdot[i] << "," << c.omega_paper[i] << "," << c.S[i] << "," << c.omega_err[i] << ","
          << c.S_err[i] << "," << c.gdot_err[i] << "," << c.S_by[0][i] << "," << c.S_by[1][i] << "," << c.S_by[2][i]
          << "," << c.theta_bar[i] << ",1.0\n";
    write_text(dir / (c.name + ".csv"), csv.str());
    from_csv.push_back(read_case_file(dir / (c.name + ".csv")));
    EXPECT_EQ(from_csv.back().name, c.name);
    EXPECT_EQ(from_csv.back().omega_paper, c.omega_paper);  // 17 digits round-trip doubles exactly
  }
  CollapseFitOptions o;
  o.bootstrap_samples = 0;
  const CollapseFitSummary a = CollapseFit(o).compute(from_h5), b = CollapseFit(o).compute(from_csv);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.b, b.b);
  EXPECT_EQ(a.chi2, b.chi2);
}

TEST(CaseReader, CsvMinimalTableWithMissingValues) {
  rodflow::test::TempDir dir;
  write_text(dir / "pub.csv", "z,gdot,omega_paper,S\n1,0.5,-0.2,0.6\n3,0.3,-0.12,\n5,0.1,nan,0.62\n");
  const CaseProfile c = read_case_file(dir / "pub.csv");
  EXPECT_EQ(c.name, "pub");
  EXPECT_TRUE(std::isnan(c.aspect_ratio));
  EXPECT_TRUE(c.omega_err.empty());
  EXPECT_TRUE(std::isnan(c.S[1]));
  EXPECT_TRUE(std::isnan(c.omega_paper[2]));
}

TEST(CaseReader, BadInputsNameTheFileAndTheProblem) {
  rodflow::test::TempDir dir;
  write_text(dir / "nogdot.csv", "z,omega_paper,S\n1,-0.2,0.5\n");
  EXPECT_NE(error_of(dir / "nogdot.csv").find("nogdot.csv: missing column 'gdot'"), std::string::npos);
  write_text(dir / "short.csv", "z,gdot,omega_paper,S\n1,0.5,-0.2,0.6\n2,0.4,-0.1\n");
  EXPECT_NE(error_of(dir / "short.csv").find("short.csv:3: 3 fields, the header has 4"), std::string::npos);
  write_text(dir / "word.csv", "z,gdot,omega_paper,S\n1,fast,-0.2,0.6\n");
  EXPECT_NE(error_of(dir / "word.csv").find("word.csv:2: column 'gdot': 'fast' is not a number"), std::string::npos);
  write_text(dir / "inf.csv", "z,gdot,omega_paper,S\n1,0.5,inf,0.6\n");  // nan is missing; inf is bad data
  EXPECT_NE(error_of(dir / "inf.csv").find("inf.csv:2: column 'omega_paper': 'inf' is not finite"), std::string::npos);
  write_text(dir / "neg.csv", "z,gdot,omega_paper,S\n1,-0.5,-0.2,0.6\n");
  EXPECT_NE(error_of(dir / "neg.csv").find("gdot is negative"), std::string::npos);
  write_text(dir / "empty.csv", "# case: x\n");
  EXPECT_NE(error_of(dir / "empty.csv").find("no header line"), std::string::npos);
  write_text(dir / "def.csv", "# order_parameter: nematic\nz,gdot,omega_paper,S\n1,0.5,-0.2,0.6\n");
  EXPECT_NE(error_of(dir / "def.csv").find("unknown order parameter definition 'nematic'"), std::string::npos);
  EXPECT_NE(error_of(dir / "absent.csv").find("absent.csv: no such file"), std::string::npos);
  write_text(dir / "text.h5", "not hdf5");
  EXPECT_NE(error_of(dir / "text.h5").find("text.h5: not an HDF5 file"), std::string::npos);
  write_text(dir / "table.txt", "z\n");
  EXPECT_NE(error_of(dir / "table.txt").find("unknown file type"), std::string::npos);
  // An HDF5 file without /profiles (e.g. a trajectory).
  hid_t f = H5Fcreate((dir / "traj.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  EXPECT_NE(error_of(dir / "traj.h5").find("no /profiles group"), std::string::npos);
  // An analysis file whose columns disagree in length.
  CaseProfile c = test::make_synthetic_cases({}, 1)[0];
  c.omega_err.pop_back();
  test::write_analysis_file(dir / "ragged.h5", c);
  EXPECT_NE(error_of(dir / "ragged.h5").find("column 'omega_err' has 11 values, z has 12"), std::string::npos);
}

}  // namespace
}  // namespace rodflow::fit
