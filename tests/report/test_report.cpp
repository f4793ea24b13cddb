// `rodflow report` on a tiny campaign: three synthetic cases (R = 1, 2, 4) written with
// analysis::write_analysis_file, fitted by the real `rodflow fit`, then reported. The case table
// is checked against values the test computes itself from what it wrote (S, theta_bar, phi over
// the slices used, k of the weighted line through the origin with its Birge-scaled error, alpha,
// slices used) as numbers in cases.csv and formatted in report.md; report.md carries the fit line
// verbatim and the inputs' sha256; every CSV reads as numbers in Python (read_report_csv.py) with
// its units sidecar; figures are PNG/SVG/PDF with gnuplot (the collapse in two panels with the
// paper's and the fitted alpha(S), each case in its palette colour) and scripts only without it
// (PATH without gnuplot); a failed report leaves no directory behind and an existing one untouched.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rodflow/analysis/analysis_file.h"
#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/report/directory_output.h"
#include "rodflow/report/fit_result.h"
#include "rodflow/report/paper_figures.h"
#include "rodflow/report/report.h"
#include "rodflow/report/table.h"
#include "test_util.h"

namespace rodflow::report {
namespace {

constexpr double kEq2Roughly = 0.05;
constexpr double kCsvDigits = 1e-9;  // CSV numbers carry 10 significant digits  // the synthetic S carries an offset of 0.07: Eq. 2 holds only roughly

namespace fs = std::filesystem;

constexpr double kB = 2.6;          // the exponent the synthetic omega follow (paper's value)
constexpr double kOmegaErr = 0.004;  // slice error of omega_paper

struct Spec {
  std::string name;
  double R, mu_p, S0;  // S0: slice S at the bottom; it falls by 0.02 per slice
  double gdot_scale = 1.0;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// Slices: 8; kinematic_ok except slice 7; orientation_ok except slice 0 (so k uses 7 slices and
// the collapse fit 6). omega = -(1 - S^b) gdot / 2 plus a deterministic +-1.5 sigma zig-zag
// (chi2/dof > 1, so the Birge scaling of k_err shows).
analysis::CaseResult make_case(const Spec& s) {
  analysis::CaseResult r;
  const std::size_t n = 8;
  analysis::Profiles& p = r.profiles;
  auto resize = [n](std::vector<double>& v) { v.assign(n, 0.0); };
  for (auto* v : {&p.z, &p.z_mean, &p.n, &p.v, &p.v_err, &p.dvdz, &p.dvdz_err, &p.gdot, &p.gdot_err, &p.omega_y,
                  &p.omega_paper, &p.omega_err, &p.S, &p.S_err, &p.S_planar, &p.S_planar_err, &p.S_director3d,
                  &p.S_director3d_err, &p.S_qtensor, &p.S_qtensor_err, &p.theta_bar, &p.theta_bar_err, &p.phi,
                  &p.phi_err, &p.strain, &p.dvdz_inslice, &p.dvdz_inslice_err, &p.dvdz_central, &p.dvdz_central_err,
                  &p.dvdz_spline, &p.dvdz_spline_err, &p.dvdz_creep, &p.v_rescaled, &p.talbot_rate})
    resize(*v);
  p.kinematic_ok.assign(n, 1);
  p.orientation_ok.assign(n, 1);
  p.zone.assign(n, 0);
  p.kinematic_ok[7] = 0;
  p.orientation_ok[0] = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double z = 1.0 + 2.0 * static_cast<double>(k);
    const double gdot = s.gdot_scale * 0.5 * std::exp(-z / 8.0);
    const double S = s.R == 1.0 ? 0.05 : s.S0 - 0.02 * static_cast<double>(k);
    const double alpha = s.R == 1.0 ? 1.0 : 1.0 - std::pow(S, kB);
    p.z[k] = p.z_mean[k] = z;
    p.n[k] = 40;
    p.v[k] = 4.0 * std::exp(-z / 8.0);
    p.v_err[k] = 0.01;
    p.dvdz[k] = p.dvdz_inslice[k] = -gdot;
    p.gdot[k] = gdot;
    p.gdot_err[k] = 0.0;
    p.omega_paper[k] = -alpha * gdot / 2 + (k % 2 ? 1.5 : -1.5) * kOmegaErr;
    p.omega_y[k] = p.omega_paper[k];
    p.omega_err[k] = kOmegaErr;
    p.S[k] = p.S_planar[k] = S;
    p.S_director3d[k] = S * 0.8;
    p.S_qtensor[k] = S * 0.9;
    p.S_err[k] = p.S_planar_err[k] = p.S_director3d_err[k] = p.S_qtensor_err[k] = 0.002;
    p.theta_bar[k] = 10.0 - k;
    p.phi[k] = 0.55 + 0.01 * static_cast<double>(k) + 0.001 * s.R;
    p.strain[k] = 30.0;
  }
  analysis::OrientationResult& o = r.orientation;
  o.theta_edges = {-90, -45, 0, 45, 90};
  o.theta_centres = {-67.5, -22.5, 22.5, 67.5};
  o.pdf = {0.002, 0.01, 0.008, 0.002};
  o.pdf_err = {0.0005, 0.0005, 0.0005, 0.0005};
  o.omega_theta = {-0.7, -0.3, -0.35, -0.65};
  o.omega_theta_err = {0.05, 0.05, 0.05, 0.05};
  for (double t : o.theta_centres) {
    const double th = t * M_PI / 180;
    o.jeffery.push_back(-(s.R * s.R * std::sin(th) * std::sin(th) + std::cos(th) * std::cos(th)) / (s.R * s.R + 1));
  }
  o.counts = {10, 50, 40, 10};
  analysis::GlobalResult& g = r.global;
  g.S = g.S_planar = s.R == 1.0 ? 0.05 : s.S0 - 0.05;
  g.S_err = g.S_planar_err = 0.003;
  g.S_director3d = g.S * 0.8;
  g.S_qtensor = g.S * 0.9;
  g.S_director3d_err = g.S_qtensor_err = 0.003;
  g.theta_bar = 5.0 + s.R;
  g.theta_bar_err = 0.2;
  g.aspect_ratio = s.R;
  g.k = 0.123;  // the analysis's own slope: the report must take the fit's
  g.k_err = 0.01;
  g.kinematic_slices = 7;
  g.orientation_slices = 7;
  g.window_frames = 20;
  g.bodies = 320;
  r.transient.time = {0, 1, 2, 3};
  r.transient.gamma_g = {0, 0.5, 1.0, 1.5};
  r.transient.S = r.transient.S_planar = {0.3, 0.4, 0.45, g.S};
  r.transient.gamma_min = r.transient.S_director3d = r.transient.S_qtensor = r.transient.height = {1, 1, 1, 1};
  r.options.strain_kinematic = 0;
  r.options.strain_orientation = 0;
  r.setup.kind = "cs";
  r.setup.ly = 10;
  return r;
}

fs::path write_case(const fs::path& dir, const Spec& s) {
  schema::TrajectoryHeader h;
  h.scene.strings = {{"kind", "cs"}, {"name", s.name}};
  h.scene.numbers = {{"aspect_ratio", s.R}, {"mu_p", s.mu_p}, {"mu_w", 0.3}, {"ly", 10.0}, {"m_tilde", 1.2},
                     {"v_tilde", 1.0}};
  h.provenance.source = "synthetic report test";
  const fs::path p = dir / (s.name + ".analysis.h5");
  analysis::write_analysis_file(p, make_case(s), h, {"traj.h5", "synthetic", "test", "2026-01-01T00:00:00Z"});
  return p;
}

// Weighted line omega = -k gdot through the origin over the kinematic_ok slices (gdot_err = 0),
// its error from the weights, scaled by max(1, sqrt(chi2/dof)).
void expected_slope(const analysis::CaseResult& r, double* k, double* k_err) {
  const auto& p = r.profiles;
  double swgg = 0, swgw = 0;
  for (std::size_t i = 0; i < p.z.size(); ++i) {
    if (!p.kinematic_ok[i]) continue;
    const double w = 1 / (p.omega_err[i] * p.omega_err[i]);
    swgg += w * p.gdot[i] * p.gdot[i];
    swgw += w * p.gdot[i] * -p.omega_paper[i];
  }
  *k = swgw / swgg;
  double chi2 = 0;
  int m = 0;
  for (std::size_t i = 0; i < p.z.size(); ++i) {
    if (!p.kinematic_ok[i]) continue;
    const double d = (p.omega_paper[i] + *k * p.gdot[i]) / p.omega_err[i];
    chi2 += d * d;
    ++m;
  }
  *k_err = std::sqrt(1 / swgg) * std::max(1.0, std::sqrt(chi2 / (m - 1)));
}

const std::vector<Spec> kCampaign = {{"R1", 1.0, 0.3, 0.0}, {"R2", 2.0, 0.3, 0.62}, {"R4", 4.0, 0.5, 0.80}};

// The campaign, its fit (rodflow fit), and a second fit on gdot scaled by 1.05 standing for
// another --derivative method. Made once for all tests (a few seconds).
class Campaign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    std::string args, args2;
    fs::create_directories(*dir_ / "central");
    for (const Spec& s : kCampaign) {
      cases_.push_back(write_case(dir_->path(), s));
      Spec s2 = s;
      s2.gdot_scale = 1.05;
      args += " '" + cases_.back().string() + "'";
      args2 += " '" + write_case(*dir_ / "central", s2).string() + "'";
    }
    fit_ = *dir_ / "fit.json";
    fit_status_ = test::run_rodflow("fit" + args + " --bootstrap 50 -o '" + fit_.string() + "'", &fit_output_);
    fit_status_ += test::run_rodflow("fit" + args2 + " --bootstrap 50 -o '" + (*dir_ / "fit_central.json").string() + "'");
    case_args_ = args;
  }
  static void TearDownTestSuite() {
    delete dir_;
    cases_.clear();
  }
  void SetUp() override { ASSERT_EQ(fit_status_, 0) << fit_output_; }

  static std::string report_args(const fs::path& out) {
    return "report --fit '" + fit_.string() + "'" + case_args_ + " -o '" + out.string() + "'";
  }

  static test::TempDir* dir_;
  static std::vector<fs::path> cases_;
  static fs::path fit_;
  static int fit_status_;
  static std::string fit_output_, case_args_;
};
test::TempDir* Campaign::dir_ = nullptr;
std::vector<fs::path> Campaign::cases_;
fs::path Campaign::fit_;
int Campaign::fit_status_ = -1;
std::string Campaign::fit_output_, Campaign::case_args_;

// Runs a shell command line; returns the exit code, output in *out.
int run_shell(const std::string& cmd, std::string* out) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buf[4096];
  out->clear();
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out->append(buf, n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(Campaign, CaseTableFitLineProvenanceFigures) {
  const fs::path out = *dir_ / "reports" / "tiny";
  std::string log;
  // --fit-derivative before the case files: each occurrence takes one METHOD=FILE.
  ASSERT_EQ(test::run_rodflow("report --fit '" + fit_.string() + "' --fit-derivative central='" +
                                  (*dir_ / "fit_central.json").string() + "'" + case_args_ + " -o '" + out.string() +
                                  "' --title 'Tiny campaign'",
                              &log),
            0)
      << log;
  EXPECT_NE(log.find("report of 3 cases, 8 figures (8 rendered) -> " + out.string()), std::string::npos) << log;

  const std::string md = read_text(out / "report.md");
  // The case table, value by value: numbers in cases.csv (value and error in their own columns,
  // empty cells for missing values), formatted in report.md.
  const auto rows = read_csv(out / "cases.csv");
  const FitResult fitted = read_fit_result(fit_);
  ASSERT_EQ(rows.size(), 4u);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(rows[0].begin(), rows[0].end(), name);
    EXPECT_NE(it, rows[0].end()) << "cases.csv has no column " << name;
    return static_cast<std::size_t>(it - rows[0].begin());
  };
  const auto number = [](const std::string& cell) { return cell.empty() ? std::nan("") : std::stod(cell); };
  EXPECT_EQ(rows[0][0], "case");
  for (std::size_t i = 0; i < kCampaign.size(); ++i) {
    const Spec& s = kCampaign[i];
    const analysis::CaseResult r = make_case(s);
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), rows[0].size());
    EXPECT_EQ(row[col("case")], s.name);
    EXPECT_EQ(row[col("group")], s.name);  // no /parameters group: the case is its own group
    EXPECT_EQ(row[col("replica")], "");    // nor a replica number
    EXPECT_EQ(row[col("seed")], "");       // no seed in these scenes
    EXPECT_EQ(row[col("kind")], "cs");
    EXPECT_EQ(number(row[col("R")]), s.R);
    EXPECT_EQ(number(row[col("mu_p")]), s.mu_p);
    EXPECT_EQ(number(row[col("mu_w")]), 0.3);
    EXPECT_EQ(number(row[col("L_y")]), 10.0);
    EXPECT_EQ(number(row[col("M_tilde")]), 1.2);
    EXPECT_EQ(number(row[col("V_tilde")]), 1.0);
    EXPECT_EQ(row[col("psi")], "");  // no psi in a CS scene
    EXPECT_TRUE(test::near_relative(number(row[col("S")]), r.global.S_planar, kCsvDigits));
    EXPECT_TRUE(test::near_relative(number(row[col("S_err")]), r.global.S_planar_err, kCsvDigits));
    EXPECT_TRUE(test::near_relative(number(row[col("theta_bar")]), r.global.theta_bar, kCsvDigits));
    EXPECT_NE(md.find(format_with_error(r.global.S_planar, r.global.S_planar_err)), std::string::npos) << md;
    // Slices used: kinematic_ok (0..6) and orientation_ok (1..7), i.e. 1..6; for spheres the fit
    // needs no orientation_ok (their S is taken as 0), so 0..6. The count is the fit's own.
    const int first = s.R == 1.0 ? 0 : 1;
    double phi = 0;
    for (int k = first; k <= 6; ++k) phi += r.profiles.phi[k];
    EXPECT_TRUE(test::near_relative(number(row[col("phi")]), phi / (7 - first), kCsvDigits));
    double k = 0, k_err = 0;
    expected_slope(r, &k, &k_err);
    EXPECT_TRUE(test::near_relative(number(row[col("k")]), k, kCsvDigits));
    EXPECT_TRUE(test::near_relative(number(row[col("k_err")]), k_err, kCsvDigits));
    EXPECT_EQ(row[col("k_source")], "fit");
    EXPECT_TRUE(test::near_relative(number(row[col("alpha")]), 2 * k, kCsvDigits));
    EXPECT_TRUE(test::near_relative(number(row[col("alpha_err")]), 2 * k_err, kCsvDigits));
    EXPECT_NE(md.find(format_with_error(k, k_err)), std::string::npos) << md;
    EXPECT_EQ(row[col("slices_used")], std::to_string(7 - first)) << s.name;
    EXPECT_EQ(row[col("slices")], "8");
    ASSERT_NE(fitted.find_case(s.name), nullptr);
    EXPECT_EQ(row[col("slices_used")], std::to_string(fitted.find_case(s.name)->points)) << s.name
                                                                                       << ": as the fit used them";
    if (s.R != 1.0) {
      EXPECT_NEAR(k, (1 - std::pow(s.S0 - 0.07, kB)) / 2, kEq2Roughly);  // Eq. 2 holds roughly
    }
  }
  // The spread table: one group per case here (no replicas), four quantities each.
  const auto spread = read_csv(out / "case_spread.csv");
  ASSERT_EQ(spread.size(), 1u + 4 * kCampaign.size());
  EXPECT_EQ(spread[0][0], "case");
  EXPECT_EQ(spread[0][5], "sd");
  EXPECT_EQ(spread[1][0], "R1");
  EXPECT_EQ(spread[1][3], "1");  // one replica
  EXPECT_EQ(spread[1][5], "");   // no spread from one
  EXPECT_NE(md.find("## Realisation spread"), std::string::npos);

  // The fit line, verbatim as `rodflow fit` printed it and as fit.json stores it.
  const std::string fit_line = fit_output_.substr(0, fit_output_.find('\n'));
  ASSERT_EQ(fit_line.rfind("b = ", 0), 0u) << fit_output_;
  EXPECT_EQ(read_fit_result(fit_).summary, fit_line);
  EXPECT_NE(md.find("```\n" + fit_line + "\n```"), std::string::npos) << md;
  EXPECT_EQ(md.rfind("# Tiny campaign\n", 0), 0u);
  // The Steadiness section and its CSV (report/steadiness.h): these cases carry no drift test.
  EXPECT_NE(md.find("## Steadiness\n"), std::string::npos) << md;
  const auto steady = read_csv(out / "steadiness.csv");
  ASSERT_EQ(steady.size(), 4u);
  EXPECT_EQ(steady[0][4], "slices");
  EXPECT_EQ(steady[1][4], "8");
  EXPECT_EQ(steady[0][13], "drift_tested");
  EXPECT_EQ(steady[1][13], "0");
  EXPECT_EQ(steady[0][15], "drift_untested");
  EXPECT_EQ(steady[1][15], "8");
  // b by definition, chosen first; the systematic table; the relations.
  const auto defs = read_csv(out / "b_by_definition.csv");
  ASSERT_EQ(defs.size(), 4u);
  EXPECT_EQ(defs[0][0], "definition");
  EXPECT_EQ(defs[1][0], "planar");
  EXPECT_EQ(defs[1][1], "1");  // chosen
  EXPECT_EQ(defs[2][0], "director3d");
  EXPECT_EQ(defs[2][1], "0");
  EXPECT_NE(md.find("| planar (chosen) |"), std::string::npos) << md;
  const auto deriv = read_csv(out / "b_by_derivative.csv");
  ASSERT_EQ(deriv.size(), 3u);
  EXPECT_EQ(deriv[1][0], "inslice");
  EXPECT_EQ(deriv[1][1], "1");  // main
  EXPECT_EQ(deriv[2][0], "central");
  const FitResult central = read_fit_result(*dir_ / "fit_central.json");
  const FitResult main = read_fit_result(fit_);
  EXPECT_EQ(deriv[0][2], "b");
  EXPECT_EQ(deriv[0][3], "b_err");
  EXPECT_TRUE(test::near_relative(std::stod(deriv[2][2]), central.b, kCsvDigits));
  EXPECT_TRUE(test::near_relative(std::stod(deriv[2][3]), central.b_err, kCsvDigits));
  EXPECT_EQ(deriv[0][6], "b_minus_main");
  EXPECT_TRUE(test::near_relative(std::stod(deriv[2][6]), central.b - main.b, kCsvDigits));
  EXPECT_NE(md.find(format_with_error(central.b, central.b_err)), std::string::npos) << md;
  EXPECT_NE(central.b, main.b);
  // The fit line with its systematic part (central against inslice) and the paper's values.
  EXPECT_NE(md.find("```\n" + fit_line_with_systematics(main, "inslice", {{"central", central}}) + "\n```"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("paper: 2.6 (CS, SS, SSH with gravity"), std::string::npos);
  // The functional forms, one row each, and the sentence naming the preferred one.
  const auto forms = read_csv(out / "functional_forms.csv");
  ASSERT_EQ(forms.size(), 4u);
  EXPECT_EQ(forms[1][0], "1 - S^b");
  EXPECT_NE(md.find(functional_forms_sentence(main)), std::string::npos);
  EXPECT_FALSE(functional_forms_sentence(main).empty());
  const auto rel = read_csv(out / "relations.csv");
  ASSERT_EQ(rel.size(), 5u);
  EXPECT_EQ(rel[3][0], "jeffery");
  EXPECT_EQ(rel[4][0], "talbot");
  // Provenance: every input's hash.
  for (const fs::path& c : cases_) EXPECT_NE(md.find(sha256_file(c)), std::string::npos) << c;
  EXPECT_NE(md.find(sha256_file(fit_)), std::string::npos);
  EXPECT_NE(md.find(sha256_file(*dir_ / "fit_central.json")), std::string::npos);
  EXPECT_NE(md.find("rodflow version"), std::string::npos);
  // LaTeX and CSV.
  const std::string tex = read_text(out / "tables.tex");
  EXPECT_NE(tex.find("\\label{tab:cases}"), std::string::npos);
  EXPECT_NE(tex.find("\\label{tab:b}"), std::string::npos);
  EXPECT_NE(tex.find("R4 & R4 & -- & -- & cs & 4"), std::string::npos) << tex;
  EXPECT_TRUE(fs::exists(out / "inputs.csv"));
  // Figures: PNG signature, SVG, script; embedded in the page.
  for (const char* name : {"fig2_velocity", "fig2_omega", "fig3_pdf_theta", "fig3_omega_theta", "fig4_collapse",
                           "fig4_collapse_log", "fig3a_inset_S_phi", "fig5a_inset_S_strain"}) {
    const std::string png = read_text(out / "figures" / (std::string(name) + ".png"));
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
    EXPECT_NE(read_text(out / "figures" / (std::string(name) + ".svg")).find("<svg"), std::string::npos) << name;
    EXPECT_TRUE(fs::exists(out / "figures" / (std::string(name) + ".gp"))) << name;
    EXPECT_NE(md.find("](figures/" + std::string(name) + ".png)"), std::string::npos) << name;
  }
  // Jeffery's curve for each case, dashed in the case's colour, one legend entry for them all.
  const std::string jeffery = read_text(out / "figures" / "fig3_omega_theta.gp");
  for (std::size_t i = 0; i < kCampaign.size(); ++i)
    EXPECT_NE(jeffery.find(std::string("with lines lw 3 dt 2 lc rgb \"") + kPalette[i] + "\""), std::string::npos)
        << kCampaign[i].name;
  EXPECT_NE(jeffery.find("keyentry"), std::string::npos);
  // The collapse figure: alpha against S and omega/alpha against gdot, both over the used slices
  // (6 per rod case, 7 for the spheres) with x and y errors (4 columns per row), and the paper's
  // and this run's alpha(S) and -gdot/2 as sampled curves (2 columns).
  const std::string gp = read_text(out / "figures" / "fig4_collapse.gp");
  EXPECT_NE(gp.find("set multiplot title"), std::string::npos);
  std::size_t panels = 0;
  for (auto at = gp.find("set lmargin at screen"); at != std::string::npos; at = gp.find("set lmargin at screen", at + 1))
    ++panels;
  EXPECT_EQ(panels, 2u);
  EXPECT_NE(gp.find("paper: α = 1 − S^{2.6}"), std::string::npos) << gp.substr(gp.size() - 2000);
  EXPECT_NE(gp.find("this run: α = 1 − S^{" + format_value(main.b, 3) + "}"), std::string::npos);
  int with_errors = 0;
  std::istringstream in(gp);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("$data", 0) == 0) inside = true;
    else if (line == "EOD") inside = false;
    else if (inside && std::count(line.begin(), line.end(), ' ') == 3) ++with_errors;
  }
  EXPECT_EQ(with_errors, 2 * 19);
  for (const char* name : {"fig2_velocity", "fig4_collapse"})
    EXPECT_EQ(read_text(out / "figures" / (std::string(name) + ".pdf")).substr(0, 5), "%PDF-") << name;
  // No temporary siblings left.
  for (const auto& e : fs::directory_iterator(out.parent_path())) EXPECT_EQ(e.path().filename(), "tiny");
}

TEST_F(Campaign, CsvTablesReadAsNumbersByPython) {
  // Every CSV of a report read as a script would (tests/report/read_report_csv.py: the csv module
  // and float()): each has its units sidecar, every number column parses, text columns are the
  // named ones, no "±", "–" or "nan" anywhere.
  const fs::path out = *dir_ / "csv";
  std::string log;
  ASSERT_EQ(test::run_rodflow("report --fit '" + fit_.string() + "' --fit-derivative central='" +
                                  (*dir_ / "fit_central.json").string() + "'" + case_args_ + " -o '" + out.string() + "'",
                              &log),
            0)
      << log;
  const fs::path script = test::data_dir().parent_path() / "tests" / "report" / "read_report_csv.py";
  ASSERT_EQ(run_shell("/usr/bin/python3 '" + script.string() + "' '" + out.string() + "'", &log), 0) << log;
  const auto j = nlohmann::json::parse(log.substr(log.find('{')));
  const auto files = j["files"].get<std::vector<std::string>>();
  for (const char* name : {"cases.csv", "case_spread.csv", "b_vs_paper.csv", "b_by_definition.csv", "b_by_derivative.csv",
                           "functional_forms.csv", "relations.csv", "claims.csv", "claim_values.csv", "inputs.csv",
                           "steadiness.csv"})
    EXPECT_NE(std::find(files.begin(), files.end(), name), files.end()) << name << " not read";
  EXPECT_GT(j["numbers"].get<int>(), 100);
  const auto cases = j["columns"]["cases.csv"].get<std::vector<std::string>>();
  for (const char* c : {"S", "S_err", "k", "k_err", "alpha", "alpha_err", "slices_used", "slices"})
    EXPECT_NE(std::find(cases.begin(), cases.end(), c), cases.end()) << c;
  // The sidecar names the units.
  const std::string units = read_text(out / "cases.units.csv");
  EXPECT_NE(units.find("L_y,number,d,"), std::string::npos) << units;
  EXPECT_NE(units.find("theta_bar,number,deg,"), std::string::npos) << units;
  EXPECT_NE(units.find("case,text,,"), std::string::npos) << units;
}

TEST_F(Campaign, WithoutGnuplotFiguresAreScriptsWithANotice) {
  const fs::path out = *dir_ / "nognuplot";
  std::string log;
  // A PATH without gnuplot (the binary is called by its absolute path).
  ASSERT_EQ(run_shell("PATH=/nonexistent '" + test::rodflow_binary().string() + "' " + report_args(out), &log), 0) << log;
  EXPECT_NE(log.find("8 figures (0 rendered)"), std::string::npos) << log;
  EXPECT_NE(log.find("gnuplot is not installed"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(out / "figures" / "fig4_collapse.gp"));
  EXPECT_FALSE(fs::exists(out / "figures" / "fig4_collapse.png"));
  const std::string md = read_text(out / "report.md");
  EXPECT_NE(md.find("gnuplot is not installed: only the script [figures/fig4_collapse.gp]"), std::string::npos) << md;
  EXPECT_EQ(md.find(".png)"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "cases.csv"));
}

TEST_F(Campaign, FailureLeavesNoPartialReportAndKeepsTheOldOne) {
  const fs::path out = *dir_ / "keep";
  fs::create_directories(out);
  { std::ofstream(out / "marker.txt") << "old report\n"; }
  { std::ofstream(*dir_ / "bad.h5") << "not an analysis file\n"; }
  std::string log;
  const std::string bad = (*dir_ / "bad.h5").string();
  EXPECT_EQ(test::run_rodflow(report_args(out) + " '" + bad + "'", &log), 1) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_NE(log.find(bad), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(out / "marker.txt"));
  EXPECT_FALSE(fs::exists(out / "report.md"));
  // A fresh output: nothing at all is left.
  const fs::path fresh = *dir_ / "fresh" / "r";
  EXPECT_EQ(test::run_rodflow(report_args(fresh) + " '" + bad + "'", &log), 1) << log;
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_FALSE(fs::exists(fresh.parent_path()));
  // A bad fit file names itself.
  { std::ofstream(*dir_ / "bad.json") << "{\"b\": 2}\n"; }
  EXPECT_EQ(test::run_rodflow("report --fit '" + (*dir_ / "bad.json").string() + "'" + case_args_ + " -o '" +
                                  out.string() + "'",
                              &log),
            1);
  EXPECT_NE(log.find((*dir_ / "bad.json").string() + ": missing key b_err"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(out / "marker.txt"));
  // Success replaces the old report as a whole.
  ASSERT_EQ(test::run_rodflow(report_args(out), &log), 0) << log;
  EXPECT_FALSE(fs::exists(out / "marker.txt"));
  EXPECT_TRUE(fs::exists(out / "report.md"));
  for (const auto& e : fs::directory_iterator(dir_->path())) EXPECT_EQ(e.path().filename().string().find(".keep"), std::string::npos);
}

TEST_F(Campaign, UsageErrorsExitTwo) {
  std::string log;
  const fs::path out = *dir_ / "usage";
  EXPECT_EQ(test::run_rodflow(report_args(out) + " --fit-derivative bogus='" + fit_.string() + "'", &log), 2) << log;
  EXPECT_NE(log.find("bogus"), std::string::npos) << log;
  EXPECT_EQ(test::run_rodflow(report_args(out) + " --fit-derivative central", &log), 2) << log;
  EXPECT_EQ(test::run_rodflow("report --fit '" + fit_.string() + "' -o '" + out.string() + "'", &log), 2) << log;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Campaign, LibraryNotesCasesMissingFromTheFit) {
  // A case the fit did not see: its k is the analysis file's, and the page says so.
  const fs::path extra = write_case(*dir_ / "central", {"R8", 8.0, 0.3, 0.9});
  ReportOptions o;
  o.fit = fit_;
  o.cases = {cases_[0], extra};
  o.output = *dir_ / "lib" / "r";
  const ReportSummary s = write_report(o);
  EXPECT_EQ(s.n_cases, 2);
  ASSERT_GE(s.notices.size(), 2u);
  const std::string md = read_text(o.output / "report.md");
  EXPECT_NE(md.find("case R8 (" + extra.string() + ") is not in"), std::string::npos) << md;
  EXPECT_NE(md.find("0.123 ± 0.010 (analysis)"), std::string::npos) << md;
  EXPECT_NE(md.find("case R2 of " + fit_.string() + " has no analysis file here"), std::string::npos) << md;
  o.cases = {cases_[0], cases_[0]};
  EXPECT_THROW(write_report(o), DataError);  // the same case twice
  o.cases.clear();
  EXPECT_THROW(write_report(o), UsageError);
}

TEST(DirectoryOutput, FailureMidWriteLeavesNothingAndKeepsTheOld) {
  test::TempDir dir;
  const fs::path out = dir / "reports" / "x";
  // A failure after files were written: no directory, not even the parents created for it.
  try {
    DirectoryOutput o(out);
    std::ofstream(o.path() / "report.md") << "partial\n";
    throw DataError("disk full");
  } catch (const DataError&) {
  }
  EXPECT_FALSE(fs::exists(dir / "reports"));
  // An existing directory survives a failed rewrite and is replaced as a whole by a good one.
  fs::create_directories(out);
  std::ofstream(out / "old.txt") << "old\n";
  {
    DirectoryOutput o(out);
    std::ofstream(o.path() / "new.txt") << "new\n";
  }  // no commit
  EXPECT_TRUE(fs::exists(out / "old.txt"));
  EXPECT_FALSE(fs::exists(out / "new.txt"));
  {
    DirectoryOutput o(fs::path(out.string() + "/"));  // a trailing separator names the same directory
    std::ofstream(o.path() / "new.txt") << "new\n";
    o.commit();
  }
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_TRUE(fs::exists(out / "new.txt"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir / "reports")) {
    EXPECT_EQ(e.path().filename(), "x");
    ++entries;
  }
  EXPECT_EQ(entries, 1);
}

TEST(DirectoryOutput, UncreatableDirectoryNamesTheSystemsReason) {
  test::TempDir dir;
  std::ofstream(dir / "file") << "a file where a directory is needed\n";
  try {
    DirectoryOutput o(dir / "file" / "sub" / "report");
    FAIL() << "no error";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot create the output directory: Not a directory"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace rodflow::report
