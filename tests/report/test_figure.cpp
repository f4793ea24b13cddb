// Figures: the gnuplot script carries the data and the model curves; rendering produces a
// non-empty PNG (checked by its signature) and SVG when gnuplot is installed, and a clear notice
// with the script only when it is not.
#include "rodflow/report/figure.h"

#include <fstream>

#include "test_util.h"

namespace rodflow::report {
namespace {

Figure sample() {
  Figure f;
  f.name = "collapse";
  f.title = "omega/alpha vs gdot";
  f.x_label = "gdot";
  f.y_label = "omega/alpha";
  f.log_x = true;
  Series s;
  s.title = "cs R=2";
  s.x = {0.01, 0.1, 1.0, -1.0};
  s.y = {-0.005, -0.05, -0.5, 3.0};
  s.y_err = {0.001, 0.002, 0.003, 0.0};
  s.style = SeriesStyle::kErrorBars;
  f.series.push_back(s);
  f.functions.push_back({"-0.5*x", "-gdot/2"});
  return f;
}

TEST(Figure, ScriptHoldsDataAndCurves) {
  const std::string gp = gnuplot_script(sample());
  EXPECT_NE(gp.find("$data0 << EOD\n0.01 -0.005 0.001\n"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("\n-1 3"), std::string::npos) << "non-positive x dropped on a log axis";
  EXPECT_NE(gp.find("set logscale x"), std::string::npos);
  EXPECT_NE(gp.find("-0.5*x with lines"), std::string::npos);
}

TEST(Figure, RendersPngAndSvgWhenGnuplotExists) {
  test::TempDir dir;
  const auto result = render(sample(), dir.path());
  EXPECT_TRUE(std::filesystem::exists(dir / "collapse.gp"));
  if (!gnuplot_available()) {
    EXPECT_FALSE(result.rendered);
    EXPECT_NE(result.message.find("gnuplot not installed"), std::string::npos);
    GTEST_SKIP() << "gnuplot not installed: " << result.message;
  }
  ASSERT_TRUE(result.rendered) << result.message;
  std::ifstream png(dir / "collapse.png", std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::ifstream svg(dir / "collapse.svg");
  std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left a temporary: " << e.path();
}

}  // namespace
}  // namespace rodflow::report
