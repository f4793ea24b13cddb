// `rodflow fit` end to end: synthetic analysis files and CSV tables with a known b in, the fit
// result JSON of docs/fit-result.md and the one-line summary out; bad input exits 1 with one line
// naming the file, bad options exit 2, and no output file is left behind on failure.
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "fit/analysis_file_writer.h"
#include "fit/synthetic_cases.h"
#include "test_util.h"

namespace rodflow::fit {
namespace {

using rodflow::test::run_rodflow;
using rodflow::test::TempDir;

// Writes the synthetic cases: even ones as analysis files, odd ones as CSV tables.
std::vector<std::string> write_cases(const TempDir& dir, const std::vector<CaseProfile>& cases) {
  std::vector<std::string> files;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const CaseProfile& c = cases[k];
    if (k % 2 == 0) {
      const auto p = dir / (c.name + ".analysis.h5");
      test::write_analysis_file(p, c);
      files.push_back(p.string());
      continue;
    }
    const auto p = dir / (c.name + ".csv");
    std::ofstream out(p);
    out.precision(17);
    out << "# case: " << c.name << "\n# aspect_ratio: " << c.aspect_ratio << "\n# order_parameter: planar\n";
    out << "z,gdot,gdot_err,omega_paper,omega_err,S,S_err,S_planar,S_director3d,S_director3d_err,S_qtensor,"
           "S_qtensor_err,theta_bar\n";
    for (std::size_t i = 0; i < c.size(); ++i)
      out << c.z[i] << "," << c.gdot[i] << "," << c.gdot_err[i] << "," << c.omega_paper[i] << "," << c.omega_err[i]
          << "," << c.S[i] << "," << c.S_err[i] << "," << c.S_by[0][i] << "," << c.S_by[1][i] << ","
          << c.S_by_err[1][i] << "," << c.S_by[2][i] << "," << c.S_by_err[2][i] << "," << c.theta_bar[i] << "\n";
    files.push_back(p.string());
  }
  return files;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += " '" + x + "'";
  return s;
}

TEST(FitCommand, RecoversKnownBAndWritesTheFitResult) {
  TempDir dir;
  test::SyntheticSpec spec;
  const auto files = write_cases(dir, test::make_synthetic_cases(spec, 77));
  std::string out;
  const auto json_path = dir / "fit.json";
  const int rc = run_rodflow("fit" + join(files) + " -o '" + json_path.string() + "'", &out);
  ASSERT_EQ(rc, 0) << out;
  // The fit line, exactly in the documented shape: one method for the ± and the interval.
  const std::regex line(
      R"(b = [0-9.]+ ± [0-9.]+ \(95% CI [0-9.]+–[0-9.]+, jackknife-t over 8 realisations\), chi2/dof [0-9.e+]+, )"
      R"(96 points in 8 realisations of 8 cases)");
  EXPECT_TRUE(std::regex_search(out, line)) << out;
  std::ifstream in(json_path);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
  for (const char* key : {"b", "b_err", "b_se", "b_ci95", "ci_method", "ci_dof", "b_err_covariance", "chi2_dof",
                          "n_cases", "n_realisations", "n_points", "b_by_definition", "cases", "spheres",
                          "functional_forms", "options", "provenance", "relations"})
    EXPECT_TRUE(j.contains(key)) << key;
  const double b = j["b"], err = j["b_err"];
  EXPECT_LT(std::abs(b - spec.b), 3 * err);
  EXPECT_EQ(j["n_cases"], 8);
  EXPECT_EQ(j["n_points"], 96);
  EXPECT_EQ(j["b_ci95"].size(), 2u);
  EXPECT_LT(j["b_ci95"][0].get<double>(), b);
  EXPECT_GT(j["b_ci95"][1].get<double>(), b);
  EXPECT_EQ(j["ci_method"], "jackknife-t");
  EXPECT_EQ(j["ci_dof"], 7);
  EXPECT_EQ(j["functional_forms"]["preferred"], "power");  // the data obey 1 - S^b
  EXPECT_FALSE(j["spheres"]["available"].get<bool>());
  // All three definitions, the chosen one (planar) first.
  ASSERT_EQ(j["b_by_definition"].size(), 3u);
  EXPECT_EQ(j["b_by_definition"].begin().key(), "planar");
  EXPECT_EQ(j["b_by_definition"]["planar"]["b"].get<double>(), b);
  ASSERT_EQ(j["cases"].size(), 8u);
  for (const auto& c : j["cases"]) {
    for (const char* key : {"name", "group", "replica", "k", "k_err", "S", "residual_rms", "b_without"})
      EXPECT_TRUE(c.contains(key)) << key;
    EXPECT_EQ(c["group"], c["name"]);  // no group recorded: the case name
    EXPECT_EQ(c["replica"], 0);
    // k = (1 - S^b)/2 for the case's S (0.35..0.9) lies in (0.05, 0.5).
    EXPECT_GT(c["k"].get<double>(), 0.05);
    EXPECT_LT(c["k"].get<double>(), 0.5);
  }
  EXPECT_EQ(j["provenance"]["inputs"].size(), 8u);
  EXPECT_EQ(j["provenance"]["inputs"][0]["sha256"].get<std::string>().size(), 64u);
  EXPECT_TRUE(j["relations"]["jeffery"]["available"].get<bool>());
  EXPECT_GT(j["relations"]["jeffery"]["chi2_dof"].get<double>(), 10 * j["chi2_dof"].get<double>());
}

TEST(FitCommand, ManifestFixedBAndOptions) {
  TempDir dir;
  const auto files = write_cases(dir, test::make_synthetic_cases({}, 5));
  std::ofstream(dir / "cases.toml") << "cases = [\"case0.analysis.h5\", \"case1.csv\"]\n"
                                    << "[[case]]\nfile = \"case2.analysis.h5\"\nname = \"renamed\"\n";
  std::string out;
  const auto json_path = dir / "fixed.json";
  ASSERT_EQ(run_rodflow("fit --manifest '" + (dir / "cases.toml").string() +
                            "' --fixed-b 2.6 --residual log --loss huber -o '" + json_path.string() + "'",
                        &out),
            0)
      << out;
  EXPECT_NE(out.find("b = 2.6 (fixed)"), std::string::npos) << out;
  std::ifstream in(json_path);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
  EXPECT_EQ(j["n_cases"], 3);
  EXPECT_EQ(j["cases"][2]["name"], "renamed");
  EXPECT_TRUE(j["fixed_b"].get<bool>());
  EXPECT_EQ(j["options"]["residual"], "log");
}

TEST(FitCommand, BadInputIsOneLineNamingTheFile) {
  TempDir dir;
  std::ofstream(dir / "bad.csv") << "z,gdot,S\n1,0.5,0.6\n";
  const auto json_path = dir / "fit.json";
  std::string out;
  EXPECT_EQ(run_rodflow("fit '" + (dir / "bad.csv").string() + "' -o '" + json_path.string() + "'", &out), 1);
  EXPECT_NE(out.find("bad.csv: missing column 'omega_paper'"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_FALSE(std::filesystem::exists(json_path));
  EXPECT_EQ(run_rodflow("fit '" + (dir / "missing.h5").string() + "' -o '" + json_path.string() + "'", &out), 1);
  EXPECT_NE(out.find("missing.h5: no such file"), std::string::npos) << out;
}

TEST(FitCommand, BadOptionsExitTwo) {
  TempDir dir;
  const auto files = write_cases(dir, test::make_synthetic_cases({}, 5));
  std::string out;
  EXPECT_EQ(run_rodflow("fit" + join(files) + " --loss square -o '" + (dir / "f.json").string() + "'", &out), 2);
  EXPECT_NE(out.find("--loss"), std::string::npos) << out;
  EXPECT_EQ(run_rodflow("fit -o '" + (dir / "f.json").string() + "'", &out), 2);
  EXPECT_NE(out.find("no cases"), std::string::npos) << out;
  EXPECT_EQ(run_rodflow("fit" + join(files) + " --bootstrap 5 -o '" + (dir / "f.json").string() + "'", &out), 2);
  EXPECT_EQ(run_rodflow("fit" + join(files) + " --ci-method covariance -o '" + (dir / "f.json").string() + "'", &out),
            2);
  EXPECT_NE(out.find("--ci-method"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "f.json"));
}

}  // namespace
}  // namespace rodflow::fit
