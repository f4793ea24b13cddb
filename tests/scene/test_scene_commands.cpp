// Every command reads a scene file through scene::load_file (issue 17): simulate refuses a
// directory and an empty file instead of running the default scene; import --scene and
// analyze --scene validate exactly as simulate does; `rodflow scene` refuses values beyond the
// limits at once (docs/limits.md). Runs the rodflow binary.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "test_util.h"

namespace rodflow::scene {
namespace {

// Before the fixes these commands ran for hours or exhausted the memory: a time limit turns
// that into a failure (exit code 124 from timeout) instead of a hung suite.
constexpr int kCommandSeconds = 60;
// "Refused quickly": well below the seconds a default scene takes to set up.
constexpr double kQuickSeconds = 10.0;

int run_limited(const std::string& args, std::string* output) {
  std::string cmd = "timeout " + std::to_string(kCommandSeconds) + " '";
  cmd.append(test::rodflow_binary().string()).append("' ").append(args).append(" 2>&1");
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  output->clear();
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) output->append(buf, n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// One line of output that names `path`.
void expect_one_line_naming(const std::string& out, const std::string& path) {
  EXPECT_NE(out.find(path), std::string::npos) << out;
  EXPECT_EQ(out.find('\n'), out.size() - 1) << out;
}

TEST(SceneCommands, SimulateRefusesDirectoryAndEmptyFile) {
  test::TempDir dir;
  std::ofstream(dir / "empty.toml").close();
  std::ofstream(dir / "norun.toml") << "[run]\nseed = 2\n";
  for (const std::string& input : {dir.path().string(), (dir / "empty.toml").string(), (dir / "norun.toml").string()}) {
    std::string out;
    EXPECT_EQ(run_limited("simulate " + input + " -o " + (dir / "out.h5").string(), &out), 1) << out;
    expect_one_line_naming(out, input);
    EXPECT_FALSE(std::filesystem::exists(dir / "out.h5")) << input;
  }
}

TEST(SceneCommands, ImportAndAnalyzeValidateTheSceneAsSimulate) {
  test::TempDir dir;
  const std::pair<const char*, const char*> bad[] = {{"typo.toml", "[scene]\naspect_ratoi = 2.0\n"},
                                                     {"dt.toml", "[scene]\n[run]\ndt = -1e-5\n"},
                                                     {"nan.toml", "[scene]\nly = nan\n"},
                                                     {"preset.toml", "[scene]\nkind = \"cs2\"\n"}};
  const std::string dump = (dir / "dump.txt").string(), traj = (dir / "traj.h5").string();
  std::ofstream(dump) << "ITEM: TIMESTEP\n0\n";
  std::ofstream(traj) << "not read: the scene is checked first\n";
  for (const auto& [file, text] : bad) {
    const std::string path = (dir / file).string();
    std::ofstream(path) << text;
    std::string out;
    EXPECT_EQ(run_limited("import liggghts " + dump + " --scene " + path + " -o " + (dir / "i.h5").string(), &out), 1) << out;
    expect_one_line_naming(out, path);
    EXPECT_EQ(run_limited("analyze " + traj + " --scene " + path + " -o " + (dir / "a.h5").string(), &out), 1) << out;
    expect_one_line_naming(out, path);
  }
}

TEST(SceneCommands, SceneRefusesValuesBeyondTheLimitsQuickly) {
  test::TempDir dir;
  for (const char* set_text : {"aspect_ratio=1e9", "spheres_per_clump=10000000", "n_particles=1e12"}) {
    const std::string set = set_text;
    std::string out;
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(run_limited("scene --preset cs --set " + set + " -o " + (dir / "s.toml").string(), &out), 2) << out;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, kQuickSeconds) << set;
    EXPECT_NE(out.find("docs/limits.md"), std::string::npos) << out;
    EXPECT_NE(out.find(set.substr(0, set.find('='))), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir / "s.toml"));
  }
}

}  // namespace
}  // namespace rodflow::scene
