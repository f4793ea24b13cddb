// Campaign manifests (src/rodflow/campaign/) and `rodflow reproduce` end to end on a tiny
// campaign: two tiny minimal_dem cases of different R and the shipped LIGGGHTS CS dump.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rodflow/campaign/manifest.h"
#include "rodflow/campaign/plan.h"
#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/geometry/clump_template.h"
#include "test_util.h"

namespace rodflow::campaign {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}
std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

const char* kDump = "liggghts/cs_clump_R2/dump.cs_clump.txt.gz";

std::string minimal_manifest(const std::string& extra_case_keys = "", const std::string& top = "") {
  return top + "campaign = \"t\"\n[[case]]\nname = \"a\"\npreset = \"cs\"\n" + extra_case_keys;
}

// The DataError text of reading `text` as a manifest ("" when it reads).
std::string error_of(const TempDir& dir, const std::string& text) {
  const fs::path p = dir / "m.toml";
  write(p, text);
  try {
    read_manifest(p, test::data_dir());
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(CampaignManifest, ReadsDefaultsCasesAndMergesOptions) {
  TempDir dir;
  const fs::path p = dir / "m.toml";
  write(p, std::string("campaign = \"demo\"\ntitle = \"Demo\"\n"
                       "[defaults.scene]\nlx = 6.0\nrun_time = 40\n"
                       "[defaults.analysis]\nstrain_kinematic = 2.0\nstrain-orientation = 4\n"
                       "[defaults.fit]\nbootstrap = 200\nall_orientations = true\n"
                       "[[case]]\nname = \"cs_R2\"\npreset = \"cs\"\nscene = { aspect_ratio = 2.0, run_time = 50.0 }\n"
                       "analysis = { strain_kinematic = 1.0 }\n"
                       "[[case]]\nname = \"dump\"\ndumps = [\"") +
                kDump + "\"]\nfit = false\nimport = { dt = 2e-5, grain_types = [1] }\n");
  const Manifest m = read_manifest(p, test::data_dir());
  EXPECT_EQ(m.name, "demo");
  EXPECT_EQ(m.title, "Demo");
  EXPECT_EQ(m.sha256.size(), 64u);
  ASSERT_EQ(m.cases.size(), 2u);
  const Case& a = m.cases[0];
  EXPECT_TRUE(a.simulated);
  EXPECT_TRUE(a.in_fit);
  EXPECT_EQ(a.preset, "cs");
  EXPECT_EQ(option_value(a.scene, "lx"), "6");
  EXPECT_EQ(option_value(a.scene, "run_time"), "50");  // the case's value wins over the default
  EXPECT_EQ(option_value(a.scene, "aspect_ratio"), "2");
  EXPECT_EQ(option_value(a.analysis, "strain_kinematic"), "1");
  EXPECT_EQ(option_value(a.analysis, "strain_orientation"), "4");  // '-' read as '_'
  const Case& d = m.cases[1];
  EXPECT_FALSE(d.simulated);
  EXPECT_FALSE(d.in_fit);
  ASSERT_EQ(d.dumps.size(), 1u);
  EXPECT_TRUE(fs::is_regular_file(d.dumps[0]));  // found in the datasets directory
  EXPECT_EQ(option_value(d.analysis, "strain_kinematic"), "2");  // defaults reach dump cases too
  const std::vector<std::string> args = to_arguments(d.import);
  EXPECT_EQ(args, (std::vector<std::string>{"--dt", "2e-05", "--grain-types", "1"}));
  const std::vector<std::string> fit = to_arguments(m.fit);
  EXPECT_EQ(fit, (std::vector<std::string>{"--all-orientations", "--bootstrap", "200"}));  // key order
}

TEST(CampaignManifest, ErrorsNameTheFileAndTheKey) {
  TempDir dir;
  struct Bad {
    std::string text, expect;
  };
  const std::vector<Bad> bad = {
      {minimal_manifest("", "colour = 1\n"), "colour"},
      {minimal_manifest("speed = 3\n"), "case[1].speed"},
      {minimal_manifest("scene = { no_such_key = 1 }\n"), "case 'a'.scene.no_such_key"},
      {minimal_manifest("scene = { aspect_ratio = \"long\" }\n"), "case 'a'.scene.aspect_ratio"},
      {minimal_manifest("analysis = { strain = 3 }\n"), "case 'a'.analysis.strain"},
      {minimal_manifest("", "[defaults.fit]\nbootstraps = 3\n"), "defaults.fit.bootstraps"},
      {minimal_manifest("", "[defaults.plot]\nx = 1\n"), "defaults.plot"},
      {minimal_manifest("dumps = [\"" + std::string(kDump) + "\"]\n"), "case 'a': give either preset"},
      {"campaign = \"t\"\n[[case]]\nname = \"d\"\ndumps = [\"liggghts/none.txt\"]\n", "no dump file liggghts/none.txt"},
      {minimal_manifest("[[case]]\nname = \"a\"\npreset = \"ss\"\n"), "two cases have this name"},
      {minimal_manifest("fit = false\n"), "nothing to fit"},
      {"[[case]]\nname = \"a\"\npreset = \"cs\"\n", "campaign: missing"},
      {"campaign = \"t\"\n[[case]]\nname = \"a b\"\npreset = \"cs\"\n", "must be a file name"},
      {"campaign = \"t\"\n[[case]]\nname = \"a\"\npreset = \"heap\"\n", "'heap' is not cs, ss or ssh"},
  };
  for (const Bad& b : bad) {
    const std::string e = error_of(dir, b.text);
    EXPECT_NE(e.find((dir / "m.toml").string()), std::string::npos) << b.text << "\n-> " << e;
    EXPECT_NE(e.find(b.expect), std::string::npos) << b.text << "\n-> " << e;
  }
  EXPECT_EQ(error_of(dir, minimal_manifest()), "");  // the base of every bad one reads
}

TEST(CampaignManifest, ShippedCampaignsParse) {
  for (const char* name : {"quick", "paper"}) {
    const fs::path p = find_manifest(name, test::data_dir());
    const Manifest m = read_manifest(p, test::data_dir());
    EXPECT_EQ(m.name, name);
    EXPECT_FALSE(m.cases.empty());
    for (const Case& c : m.cases) EXPECT_NO_THROW(plan_case(m, c, "w")) << c.name;
  }
  EXPECT_THROW(find_manifest("no_such_campaign", test::data_dir()), UsageError);
}

TEST(CampaignPlan, CostIsStepsTimesGrainSpheresAndFramesFollowTheOutputInterval) {
  TempDir dir;
  const fs::path p = dir / "m.toml";
  write(p, minimal_manifest("scene = { aspect_ratio = 3.0, lx = 4.5, ly = 5.0, dt = 1e-4, settle_time = 0.5, "
                            "run_time = 1.0, output_interval = 0.4 }\n"));
  const Manifest m = read_manifest(p, test::data_dir());
  const CasePlan plan = plan_case(m, m.cases[0], dir.path());
  // 0.5/1e-4 + 1.0/1e-4 steps; frames: the initial one, then every 4000 steps: 4000, 8000, 12000,
  // 15000 (the last, short chunk ends the run).
  EXPECT_EQ(plan.steps, 15000);
  EXPECT_EQ(plan.frames, 5);
  const int spheres = geometry::make_clump_template(3.0, 0).spheres;
  EXPECT_EQ(plan.spheres_per_body, spheres);
  EXPECT_DOUBLE_EQ(plan.cost, 15000.0 * static_cast<double>(plan.bodies * spheres));
  EXPECT_EQ(plan.trajectory, dir / "a.h5");
  EXPECT_EQ(check_trajectory(plan).state, Reuse::kMissing);
  write(plan.trajectory, "not hdf5");
  EXPECT_EQ(check_trajectory(plan).state, Reuse::kForeign);
}

// ---- end to end ----

std::string tiny_manifest(int seed_of_b) {
  // Tiny cells (4.5 x 5 d, 237-562 bodies on the dense aligned insertion lattice), 0.6 time
  // units: seconds each. The strain thresholds are off (0) because such a short run is a
  // transient, as for the shipped dump; the test checks the plumbing, not the physics.
  std::ostringstream m;
  m << "campaign = \"tiny\"\ntitle = \"Tiny campaign\"\n"
    << "[defaults.scene]\nlx = 4.5\nly = 5.0\nsettle_time = 0.3\nrun_time = 0.3\noutput_interval = 0.05\n"
    << "initial_alignment = \"aligned\"\n"
    << "[defaults.analysis]\nstrain_kinematic = 0\nstrain_orientation = 0\nmin_bodies = 1\n"
    << "[defaults.fit]\nbootstrap = 40\n"
    << "[[case]]\nname = \"R1\"\npreset = \"cs\"\nscene = { aspect_ratio = 1.0 }\n"
    << "[[case]]\nname = \"R2\"\npreset = \"cs\"\nscene = { aspect_ratio = 2.0, seed = " << seed_of_b << " }\n"
    << "[[case]]\nname = \"lig\"\ndumps = [\"" << kDump << "\"]\nimport = { dt = 2e-5 }\n"
    << "analysis = { shear_start = 7.0 }\n";
  return m.str();
}

nlohmann::json run_campaign(const TempDir& dir, std::string* output) {
  const std::string cmd = "reproduce --campaign '" + (dir / "tiny.toml").string() + "' -o '" +
                          (dir / "report").string() + "' --work '" + (dir / "work").string() + "' --json";
  const int rc = test::run_rodflow(cmd, output);
  EXPECT_EQ(rc, 0) << *output;
  const auto brace = output->find("{\n");  // stderr (progress) comes first, then the JSON
  if (rc != 0 || brace == std::string::npos) return {};
  return nlohmann::json::parse(output->substr(brace), nullptr, false);
}

TEST(Reproduce, TinyCampaignEndToEndReusesTrajectoriesAndResimulatesAChangedScene) {
  TempDir dir;
  write(dir / "tiny.toml", tiny_manifest(1));
  std::string out;
  const nlohmann::json first = run_campaign(dir, &out);
  ASSERT_TRUE(first.is_object()) << out;
  EXPECT_EQ(first["simulated"], 2) << out;
  EXPECT_EQ(first["reused"], 0);
  EXPECT_EQ(first["imported"], 1);
  EXPECT_NE(out.find("[reproduce 1/3] R1: simulate"), std::string::npos) << out;  // progress
  EXPECT_NE(out.find("ETA"), std::string::npos);

  const fs::path report = dir / "report";
  const std::string md = read(report / "report.md");
  const nlohmann::json fit = nlohmann::json::parse(read(dir / "work" / "fit.json"));
  const std::string fit_line = fit["summary"];
  EXPECT_EQ(first["fit_line"], fit_line);
  EXPECT_NE(md.find(fit_line), std::string::npos) << "the fit line, as rodflow fit printed it";
  EXPECT_NE(md.find("## Cases"), std::string::npos);
  EXPECT_NE(md.find("## Campaign"), std::string::npos);
  // The systematic table: b refitted with the two other shear-rate derivative methods.
  EXPECT_NE(md.find("b by shear-rate derivative method"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir / "work" / "fit.central.json"));
  EXPECT_TRUE(fs::exists(dir / "work" / "fit.spline.json"));
  EXPECT_TRUE(fs::exists(report / "b_by_derivative.csv"));
  EXPECT_NE(md.find(sha256_file(dir / "tiny.toml")), std::string::npos) << "the manifest hash";
  // The case table has one row per case, in manifest order.
  const std::string cases = read(report / "cases.csv");
  std::istringstream rows(cases);
  std::string line;
  std::vector<std::string> names;
  std::getline(rows, line);  // header
  while (std::getline(rows, line))
    if (!line.empty()) names.push_back(line.substr(0, line.find(',')));
  EXPECT_EQ(names, (std::vector<std::string>{"R1", "R2", "lig"})) << cases;
  for (const char* f : {"b_by_definition.csv", "relations.csv", "inputs.csv", "tables.tex", "campaign.csv"})
    EXPECT_TRUE(fs::is_regular_file(report / f)) << f;
  const std::string campaign_csv = read(report / "campaign.csv");
  EXPECT_NE(campaign_csv.find("R2,cs,1,simulated,2,"), std::string::npos) << campaign_csv;
  EXPECT_NE(campaign_csv.find("lig,dump,1,imported,"), std::string::npos) << campaign_csv;
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_GT(first["figures_rendered"].get<int>(), 0);
    bool png = false;
    for (const auto& e : fs::directory_iterator(report / "figures")) png = png || e.path().extension() == ".png";
    EXPECT_TRUE(png);
  }

  // Rerun: both trajectories are complete and match their scenes: nothing is simulated.
  const auto mtime = fs::last_write_time(dir / "work" / "R1.h5");
  const nlohmann::json second = run_campaign(dir, &out);
  ASSERT_TRUE(second.is_object()) << out;
  EXPECT_EQ(second["simulated"], 0) << out;
  EXPECT_EQ(second["reused"], 2);
  EXPECT_EQ(fs::last_write_time(dir / "work" / "R1.h5"), mtime);
  EXPECT_EQ(second["fit_line"], first["fit_line"]) << "same inputs, same fit";

  // A changed scene key (R2's seed) re-simulates that case only.
  write(dir / "tiny.toml", tiny_manifest(2));
  const nlohmann::json third = run_campaign(dir, &out);
  ASSERT_TRUE(third.is_object()) << out;
  EXPECT_EQ(third["simulated"], 1) << out;
  EXPECT_EQ(third["reused"], 1);
  EXPECT_EQ(third["cases"][0]["source"], "reused");
  EXPECT_EQ(third["cases"][1]["source"], "simulated");

  // A file that is not a minimal_dem trajectory at a work path is not overwritten.
  write(dir / "work" / "R1.h5", "user data");
  const std::string before = read(report / "report.md");
  EXPECT_EQ(test::run_rodflow("reproduce --campaign '" + (dir / "tiny.toml").string() + "' -o '" + report.string() +
                                  "' --work '" + (dir / "work").string() + "'",
                              &out),
            1)
      << out;
  EXPECT_NE(out.find("R1.h5"), std::string::npos) << out;
  EXPECT_EQ(read(dir / "work" / "R1.h5"), "user data");
  EXPECT_EQ(read(report / "report.md"), before) << "the report is left as it was";
}

TEST(Reproduce, DryRunListsCasesAndCostAndUnknownCampaignIsAUsageError) {
  std::string out;
  EXPECT_EQ(test::run_rodflow("reproduce --campaign paper --dry-run", &out), 0) << out;
  for (const char* c : {"cs_R1 ", "cs_R4", "cs_R2_mup1", "ss_V0.1", "ss_V10", "ssh_psi42", "ssh_psi52"})
    EXPECT_NE(out.find(c), std::string::npos) << c << "\n" << out;
  EXPECT_NE(out.find("grain-sphere steps"), std::string::npos) << out;
  EXPECT_EQ(test::run_rodflow("reproduce --campaign no_such_campaign --dry-run", &out), 2) << out;
}

}  // namespace
}  // namespace rodflow::campaign
