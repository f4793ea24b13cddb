// The short rows of the stiff and extreme matrix (rodflow/bench/stability.h, issue 6 item 2) on
// the small cells (40 R = 2 clumps, 1 time unit sheared): every row that runs has no NaN,
// no lost body, max overlap < 2% d and a ledger within 1%; the rows that must be refused are
// refused at setup with a reason. The bench cells and the remaining rows: `rodflow bench
// stability` (README "Stability matrix", rodflow/bench/stability_report.h).
#include "rodflow/bench/stability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rodflow/bench/dem_checks.h"
#include "rodflow/common/error.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/scene/scene.h"

namespace rodflow::bench {
namespace {

const StabilityRow& row(const std::string& name) {
  static const std::vector<StabilityRow> rows = stability_matrix(MatrixSize::kTest);
  for (const auto& r : rows)
    if (r.name == name) return r;
  throw std::runtime_error("no stability row " + name);
}

void expect_pass(const std::string& name) {
  const StabilityResult r = run_row(row(name));
  const RunVerdict& v = r.verdict;
  EXPECT_TRUE(r.ok) << name << ": " << r.verdict_text;
  EXPECT_TRUE(v.refusal.empty()) << v.refusal;
  EXPECT_FALSE(v.nan);
  EXPECT_EQ(v.lost, 0u);
  EXPECT_LT(v.max_overlap, kOverlapBound);
  EXPECT_GT(v.max_overlap, 0.0) << "no contact at all: the row tests nothing";
  EXPECT_LE(v.ledger, kLedgerBound);
  EXPECT_GT(v.steps, 1000) << "the run stopped early";
}

void expect_refusal(const std::string& name, const std::string& key) {
  const StabilityResult r = run_row(row(name));
  EXPECT_TRUE(r.ok) << name << ": " << r.verdict_text;
  EXPECT_NE(r.verdict.refusal.find(key), std::string::npos) << r.verdict.refusal;
}

// Bounds (stability.h): 2% d overlap is the issue's; 1% of the energy scale for the ledger
// (first-order quadrature of the wall power: bench accuracy measures it against dt).
TEST(Stability, BaseCellRuns) { expect_pass("base"); }
TEST(Stability, FrictionlessGrains) { expect_pass("mu_p = 0"); }
TEST(Stability, LightTopWall) { expect_pass("light top wall"); }
TEST(Stability, NearOverlappingInsertion) { expect_pass("near-overlapping insertion"); }

TEST(Stability, RefusesDtAboveTheStableLimit) { expect_refusal("dt above limit", "stable limit"); }
TEST(Stability, RefusesAnUltralightTopWall) { expect_refusal("ultralight top wall", "oscillates"); }
TEST(Stability, RefusesOverlappingInsertion) { expect_refusal("overlapping insertion", "overlap_limit"); }

TEST(Stability, TopWallGuardAtItsThreshold) {
  // The guard (scene.cpp): period 2 pi sqrt(M_w / (n_bumps kn)) >= 10 dt, M_w = m_tilde N m_p,
  // n_bumps = round(Lx / 1.5) floor(Ly / (1.5 sqrt(3)/2)). 5% either side of the threshold.
  const scene::Scene s = scene::resolve(row("base").scene);
  const double m_p = geometry::make_clump_template(s.aspect_ratio, 0).mass;
  const double bumps = std::round(s.lx / 1.5) * std::floor(s.ly / (1.5 * std::sqrt(3.0) / 2));
  auto m_tilde_for = [&](double period) {
    const double w = period / (2 * geometry::kPi);
    return bumps * s.kn * w * w / (static_cast<double>(s.n_particles) * m_p);
  };
  scene::Scene t = s;
  t.m_tilde = m_tilde_for(1.05 * 10 * s.dt);
  EXPECT_NO_THROW(scene::validate(t, "test"));
  t.m_tilde = m_tilde_for(0.95 * 10 * s.dt);
  EXPECT_THROW(scene::validate(t, "test"), DataError);
}

}  // namespace
}  // namespace rodflow::bench
