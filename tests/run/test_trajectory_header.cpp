// The trajectory header and frames of a minimal_dem run (run/trajectory_header.h,
// run/frame_observables.h): /parameters/scene holds exactly the keys of the one scene-key table,
// with the scene's values, the top wall's load among them; the frame's observables follow
// observable_names() and the energy ledger starts at zero dissipation.
#include <gtest/gtest.h>

#include <set>

#include "rodflow/run/frame_observables.h"
#include "rodflow/run/trajectory_header.h"
#include "rodflow/scene/scene.h"

namespace rodflow::run {
namespace {

constexpr double kRoundOff = 1e-12;  // E0 minus a sum of the same four energies, O(1e2) each

scene::Scene tiny_scene() {
  scene::Scene s = scene::preset(scene::Kind::kCs);
  s.lx = 21;
  s.n_particles = 60;
  s.kn = 2e5;
  s.settle_time = 0.1;
  s.run_time = 0.1;
  s.output_interval = 0.05;
  return scene::resolve(s);
}

TEST(TrajectoryHeader, SceneParametersAreExactlyTheKeyTable) {
  const dem::Run run(tiny_scene());
  const schema::TrajectoryHeader h = make_header(run, {"tiny.toml", "# text\n", "rodflow simulate tiny.toml"});
  std::set<std::string> names;
  for (const auto& k : scene_keys()) {
    EXPECT_TRUE(names.insert(k.name).second) << "key listed twice: " << k.name;
    if (k.type == SceneKey::Type::kNumber)
      EXPECT_EQ(h.scene.numbers.count(k.name), 1u) << k.name;
    else
      EXPECT_EQ(h.scene.strings.count(k.name), 1u) << k.name;
  }
  EXPECT_EQ(h.scene.numbers.size() + h.scene.strings.size(), names.size());
  EXPECT_EQ(h.scene.strings.at("kind"), "cs");
  EXPECT_EQ(h.scene.numbers.at("aspect_ratio"), run.scene().aspect_ratio);
  EXPECT_EQ(h.scene.numbers.at("kt"), run.scene().kn * run.scene().kt_over_kn);
  EXPECT_EQ(h.scene.numbers.at("n_particles"), static_cast<double>(run.system().bodies()));
  EXPECT_EQ(h.scene.numbers.at("shear_start"), run.shear_start());
  EXPECT_EQ(h.scene.toml, "# text\n");
  EXPECT_EQ(h.provenance.command_line, "rodflow simulate tiny.toml");
  ASSERT_EQ(h.provenance.inputs.size(), 1u);
  EXPECT_EQ(h.provenance.inputs[0].path, "tiny.toml");
  EXPECT_EQ(h.observables, observable_names());
  EXPECT_EQ(h.bodies(), run.system().bodies());
}

// The load on the top wall is recorded so that a user can compare the mean top_force_z with it:
// the weight M_w g (the engine's wall mass), or P Lx Ly, and none without a top wall.
TEST(TrajectoryHeader, RecordsTheTopWallLoad) {
  constexpr double kMassRoundOff = 1e-9;  // relative: M_w from N_p m_p, P Lx Ly / (Lx Ly)
  const dem::Run weight(tiny_scene());
  const schema::TrajectoryHeader w = make_header(weight, {"w.toml", "", ""});
  EXPECT_EQ(w.scene.strings.at("top_wall_load"), "weight");
  const double mass = weight.system().setup().bumpy[1].mass;
  EXPECT_NEAR(w.scene.numbers.at("top_wall_force"), mass, kMassRoundOff * mass);
  EXPECT_NEAR(w.scene.numbers.at("top_wall_pressure"), mass / (weight.scene().lx * weight.scene().ly), kMassRoundOff * mass);

  scene::Scene s = tiny_scene();
  s.gravity = false;
  s.top_wall_load = scene::TopWallLoad::kPressure;
  s.top_wall_pressure = 12.5;
  const dem::Run pressure(scene::resolve(s));
  const schema::TrajectoryHeader p = make_header(pressure, {"p.toml", "", ""});
  EXPECT_EQ(p.scene.strings.at("top_wall_load"), "pressure");
  EXPECT_NEAR(p.scene.numbers.at("top_wall_pressure"), 12.5, kMassRoundOff * 12.5);
  EXPECT_NEAR(p.scene.numbers.at("top_wall_force"), 12.5 * s.lx * s.ly, kMassRoundOff * 12.5 * s.lx * s.ly);
  EXPECT_EQ(p.scene.numbers.at("gravity"), 0.0);

  scene::Scene heap = scene::preset(scene::Kind::kSsh);
  heap.n_particles = 20;
  heap.settle_time = heap.prep_time = heap.run_time = 0.01;
  const dem::Run ssh(scene::resolve(heap));
  const schema::TrajectoryHeader h = make_header(ssh, {"h.toml", "", ""});
  EXPECT_EQ(h.scene.strings.at("top_wall_load"), "none");
  EXPECT_EQ(h.scene.numbers.at("top_wall_force"), 0.0);
}

TEST(FrameObservables, FirstFrameHasNoDissipationAndNamedObservables) {
  const dem::Run run(tiny_scene());
  const schema::TrajectoryHeader h = make_header(run, {"tiny.toml", "", ""});
  schema::Frame f;
  f.resize(h);
  const double e0 = total_energy(run.system());
  fill_frame(run, e0, f);
  ASSERT_EQ(f.observables.size(), observable_names().size());
  const auto at = [&](const std::string& name) {
    for (std::size_t i = 0; i < observable_names().size(); ++i)
      if (observable_names()[i] == name) return f.observables[i];
    ADD_FAILURE() << "no observable " << name;
    return 0.0;
  };
  EXPECT_NEAR(at("dissipated_energy"), 0.0, kRoundOff * std::max(1.0, std::abs(e0)));
  EXPECT_EQ(at("potential_energy"), run.system().potential_energy());
  EXPECT_EQ(f.step, 0);
  EXPECT_NO_THROW(f.validate(h, "first frame"));
}

}  // namespace
}  // namespace rodflow::run
