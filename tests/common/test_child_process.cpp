// Child processes (common/child_process.h): arguments reach the child unquoted and unglobbed,
// output is captured or written to a file, exit codes and signals come back, a non-zero exit is a
// DataError naming the command, and run_json parses the child's JSON output.
#include "rodflow/common/child_process.h"

#include <fstream>
#include <string>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::process {
namespace {

TEST(ChildProcess, CapturesOutputWithArgumentsPassedVerbatim) {
  const ChildResult r = run({"/bin/echo", "a b", "*", "$HOME"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.stdout_text, "a b * $HOME\n");
}

TEST(ChildProcess, ReportsExitCodeAndSignal) {
  EXPECT_EQ(run({"sh", "-c", "exit 3"}).exit_code, 3);
  const ChildResult killed = run({"sh", "-c", "kill -9 $$"});
  EXPECT_EQ(killed.exit_code, -1);
  EXPECT_EQ(killed.signal, 9);
}

TEST(ChildProcess, WritesStdoutToAFileInTheWorkingDirectoryWithEnvironment) {
  test::TempDir dir;
  ChildOptions o;
  o.stdout_file = dir / "out.txt";
  o.working_dir = dir.path();
  o.environment = {{"RODFLOW_CHILD_TEST", "x y"}};
  EXPECT_TRUE(run({"sh", "-c", "pwd; echo \"$RODFLOW_CHILD_TEST\""}, o).ok());
  std::ifstream in(dir / "out.txt");
  std::string pwd, value;
  std::getline(in, pwd);
  std::getline(in, value);
  EXPECT_EQ(std::filesystem::canonical(pwd), std::filesystem::canonical(dir.path()));
  EXPECT_EQ(value, "x y");
}

TEST(ChildProcess, FailureNamesTheCommandAndItsLastLine) {
  try {
    run_checked({"sh", "-c", "echo first; echo 'the reason'; exit 1"}, "step");
    FAIL() << "no exception";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step: `sh -c"), std::string::npos) << m;
    EXPECT_NE(m.find("exit 1"), std::string::npos) << m;
    EXPECT_NE(m.find("last line: the reason"), std::string::npos) << m;
  }
  EXPECT_THROW(run({"/nonexistent/program"}), DataError);
}

TEST(ChildProcess, RunJsonParsesTheOutputAndRefusesText) {
  const nlohmann::json j = run_json({"echo", R"({"b": 2.5, "n": [1, 2]})"}, "json");
  EXPECT_EQ(j.at("b").get<double>(), 2.5);
  EXPECT_EQ(j.at("n").size(), 2u);
  EXPECT_THROW(run_json({"echo", "progress {not json"}, "json"), DataError);
}

TEST(ChildProcess, ProgramsOnPath) {
  EXPECT_TRUE(on_path("sh"));
  EXPECT_TRUE(on_path("/bin/sh"));
  EXPECT_FALSE(on_path("rodflow-no-such-program"));
  EXPECT_FALSE(on_path("/nonexistent/sh"));
}

TEST(ChildProcess, SelfExecutableIsThisBinary) {
  EXPECT_TRUE(std::filesystem::exists(self_executable()));
  EXPECT_NE(self_executable().filename().string().find("test_child_process"), std::string::npos);
}

}  // namespace
}  // namespace rodflow::process
