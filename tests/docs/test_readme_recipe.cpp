// The README's "Analyse your own LIGGGHTS run" recipe, run exactly as written: the shell block
// after the marker `<!-- recipe: own-liggghts-run -->` in README.md is run by bash (-e -o pipefail)
// in a fresh directory that holds what a checkout holds for it — datasets/ and build/tools/rodflow,
// symbolic links to this checkout's and this build's — and every line of the output block after
// `<!-- recipe output: own-liggghts-run -->` must appear in what it printed on standard output or
// standard error (so the README quotes what the commands print, nothing else). The report the recipe ends with is then read by the CSV
// reader (tests/report/read_report_csv.py: every column of every CSV as numbers or named text).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rodflow/common/child_process.h"
#include "test_util.h"

namespace rodflow {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path checkout() { return test::data_dir().parent_path(); }

// The body of the first fenced block after `marker` ("" when there is none).
std::string block_after(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  if (at == std::string::npos) return "";
  const auto fence = text.find("```", at);
  if (fence == std::string::npos) return "";
  const auto body = text.find('\n', fence);
  const auto close = text.find("\n```", body);
  if (body == std::string::npos || close == std::string::npos) return "";
  return text.substr(body + 1, close - body);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

TEST(ReadmeRecipe, OwnLiggghtsRunRunsAsWrittenFromImportToReport) {
  const std::string readme = read_text(checkout() / "README.md");
  const std::string recipe = block_after(readme, "<!-- recipe: own-liggghts-run -->");
  const std::string expected = block_after(readme, "<!-- recipe output: own-liggghts-run -->");
  ASSERT_FALSE(recipe.empty()) << "README.md has no recipe block";
  ASSERT_FALSE(expected.empty()) << "README.md has no recipe output block";

  ASSERT_EQ(test::run_rodflow("--version"), 0) << test::rodflow_binary();  // the build's binary runs
  test::TempDir dir;
  fs::create_directories(dir / "build" / "tools");
  fs::create_directory_symlink(test::data_dir(), dir / "datasets");
  fs::create_symlink(test::rodflow_binary(), dir / "build" / "tools" / "rodflow");
  process::ChildOptions o;
  o.working_dir = dir.path();
  o.stderr_file = dir / "recipe.stderr";
  const auto result = process::run({"/bin/bash", "-e", "-o", "pipefail", "-c", recipe}, o);
  const std::string err = read_text(dir / "recipe.stderr");
  ASSERT_EQ(result.exit_code, 0) << "the recipe failed:\n" << recipe << "\nstdout:\n"
                                 << result.stdout_text << "\nstderr:\n" << err;
  const std::string printed = result.stdout_text + err;  // the README quotes standard output, then notices
  for (const std::string& line : lines_of(expected))
    EXPECT_NE(printed.find(line), std::string::npos)
        << "README quotes a line the recipe did not print:\n  " << line << "\nit printed:\n" << printed;

  // The first analysis with default options gives numbers: no NaN in its summary line.
  const auto summary = result.stdout_text.find("S = ");
  ASSERT_NE(summary, std::string::npos) << result.stdout_text;
  const std::string line = result.stdout_text.substr(summary, result.stdout_text.find('\n', summary) - summary);
  EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  // It says which slices the automatic thresholds left out and which option would admit them.
  EXPECT_NE(err.find("below it: z = "), std::string::npos) << err;
  EXPECT_NE(err.find("admits it)"), std::string::npos) << err;

  // The recipe ends with a report; its CSVs read as numbers.
  const fs::path report = dir / "my_run" / "report";
  ASSERT_TRUE(fs::exists(report / "report.md")) << result.stdout_text;
  const auto reader = process::run({"/usr/bin/python3", (checkout() / "tests" / "report" / "read_report_csv.py").string(),
                                    report.string()},
                                   process::ChildOptions{});
  EXPECT_EQ(reader.exit_code, 0) << "tests/report/read_report_csv.py failed on " << report << ": " << reader.stdout_text;
}

}  // namespace
}  // namespace rodflow
