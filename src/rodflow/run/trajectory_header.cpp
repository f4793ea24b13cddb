// The trajectory header of a minimal_dem run and the one table of its scene keys
// (trajectory_header.h; docs/trajectory-schema.md).
#include "rodflow/run/trajectory_header.h"

#include "rodflow/common/clock.h"
#include "rodflow/common/sha256.h"
#include "rodflow/scene/scene.h"
#include "rodflow/version.h"

namespace rodflow::run {
namespace {

using Type = SceneKey::Type;

SceneKey number(const char* name, const char* meaning, std::function<double(const dem::Run&)> get) {
  return {name, Type::kNumber, meaning, std::move(get), {}};
}
SceneKey text(const char* name, const char* meaning, std::function<std::string(const dem::Run&)> get) {
  return {name, Type::kString, meaning, {}, std::move(get)};
}
// A number copied from the resolved scene.
template <class T>
SceneKey scene_number(const char* name, const char* meaning, T scene::Scene::*member) {
  return number(name, meaning, [member](const dem::Run& r) { return static_cast<double>(r.scene().*member); });
}
bool custom(const dem::Run& r) { return r.scene().kind == scene::Kind::kCustom; }
// The force pushing the top wall towards the bed (m g): its prescribed load, or its weight
// M_w g_z under the drive's gravity (a pressure-loaded wall feels no gravity); 0 without one.
double top_wall_force(const dem::Run& r) {
  for (const auto& spec : r.system().setup().bumpy)
    if (spec.name == "top") return spec.load ? *spec.load : (r.scene().gravity ? -spec.mass * r.system().setup().gravity.z : 0.0);
  return 0.0;
}

}  // namespace

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> table = {
      text("kind", "cs | ss | ssh | custom", [](const dem::Run& r) { return scene::to_string(r.scene().kind); }),
      text("drive", "how the flow is driven, in words", [](const dem::Run& r) { return r.scene().drive(); }),
      text("driving", "gravity (ssh) | wall (cs, ss) | none (custom)",
           [](const dem::Run& r) {
             return r.scene().kind == scene::Kind::kSsh ? std::string("gravity") : custom(r) ? "none" : "wall";
           }),
      text("effective_mass", "[contact] effective_mass",
           [](const dem::Run& r) { return scene::to_string(r.scene().effective_mass); }),
      text("damping_velocity", "[contact] damping_velocity",
           [](const dem::Run& r) { return scene::to_string(r.scene().damping_velocity); }),
      text("initial_alignment", "[scene] initial_alignment",
           [](const dem::Run& r) { return scene::to_string(r.scene().initial_alignment); }),
      scene_number("aspect_ratio", "R = a/d", &scene::Scene::aspect_ratio),
      number("spheres_per_clump", "spheres of the first template (0 without templates)",
             [](const dem::Run& r) {
               const auto& t = r.system().setup().templates;
               return t.empty() ? 0.0 : static_cast<double>(t[0].spheres);
             }),
      number("n_particles", "bodies in the run", [](const dem::Run& r) { return static_cast<double>(r.system().bodies()); }),
      number("lx", "cell length along x, d", [](const dem::Run& r) { return r.system().domain().length(0); }),
      number("ly", "cell width along y, d",
             [](const dem::Run& r) { return custom(r) ? r.system().domain().length(1) : r.scene().ly; }),
      scene_number("m_tilde", "top wall mass / grain mass", &scene::Scene::m_tilde),
      text("top_wall_load", "[top_wall] load: weight | pressure (none without a top wall)",
           [](const dem::Run& r) { return r.scene().has_top_wall() ? scene::to_string(r.scene().top_wall_load) : std::string("none"); }),
      number("top_wall_force", "force pushing the top wall towards the bed, m g: M_w g or P Lx Ly (0 without a top wall)",
             top_wall_force),
      number("top_wall_pressure", "top_wall_force / (Lx Ly), m g/d^2",
             [](const dem::Run& r) { return top_wall_force(r) / (r.system().domain().length(0) * r.scene().ly); }),
      scene_number("v_tilde", "driving wall velocity / sqrt(g d)", &scene::Scene::v_tilde),
      scene_number("mu_p", "grain-grain friction", &scene::Scene::mu_p),
      scene_number("mu_w", "sidewall friction", &scene::Scene::mu_w),
      scene_number("psi_deg", "slope, degrees", &scene::Scene::psi_deg),
      scene_number("psi_prep_deg", "ssh: slope of the preliminary flow, degrees", &scene::Scene::psi_prep_deg),
      number("gravity", "1 with gravity, 0 without", [](const dem::Run& r) { return r.scene().gravity ? 1.0 : 0.0; }),
      scene_number("polydispersity", "+-, d", &scene::Scene::polydispersity),
      scene_number("kn", "normal stiffness, m g/d", &scene::Scene::kn),
      number("kt", "tangential stiffness kn * kt_over_kn, m g/d",
             [](const dem::Run& r) { return r.scene().kn * r.scene().kt_over_kn; }),
      scene_number("restitution", "normal restitution e", &scene::Scene::restitution),
      scene_number("gamman_rate", "> 0: LIGGGHTS hooke/stiffness damping rate", &scene::Scene::gamman_rate),
      scene_number("dt", "time step, sqrt(d/g)", &scene::Scene::dt),
      scene_number("settle_time", "deposition time", &scene::Scene::settle_time),
      scene_number("prep_time", "ssh: preliminary flow time", &scene::Scene::prep_time),
      scene_number("run_time", "driven time after settling", &scene::Scene::run_time),
      scene_number("output_interval", "time between frames", &scene::Scene::output_interval),
      scene_number("seed", "random seed of the insertion", &scene::Scene::seed),
      scene_number("skin", "Verlet list skin, d", &scene::Scene::skin),
      number("shear_start", "time the drive starts", [](const dem::Run& r) { return r.shear_start(); }),
      number("sidewalls", "1 with sidewalls, 0 when y is periodic",
             [](const dem::Run& r) { return r.scene().has_sidewalls() ? 1.0 : 0.0; }),
  };
  return table;
}

schema::SceneParameters scene_parameters(const dem::Run& run, const std::string& scene_toml) {
  schema::SceneParameters p;
  for (const SceneKey& k : scene_keys()) {
    if (k.type == Type::kNumber)
      p.numbers[k.name] = k.number(run);
    else
      p.strings[k.name] = k.string(run);
  }
  p.toml = scene_toml;
  return p;
}

const std::vector<std::string>& observable_names() {
  static const std::vector<std::string> names = {
      "kinetic_energy", "rotational_energy", "potential_energy", "elastic_energy", "wall_work",   "gravity_work",
      "dissipated_energy", "max_overlap", "contacts", "top_z", "top_force_z"};
  return names;
}

schema::TrajectoryHeader make_header(const dem::Run& run, const HeaderSource& source) {
  const dem::System& sys = run.system();
  const scene::Scene& s = run.scene();
  schema::TrajectoryHeader h;
  const auto& dom = sys.domain();
  for (int a = 0; a < 3; ++a) {
    h.boundary[a] = dom.periodic[a] ? schema::Boundary::kPeriodic : schema::Boundary::kNone;
    h.origin[a] = dom.lo[a];
  }
  if (s.kind != scene::Kind::kCustom) h.origin[2] = 0.0;  // the bottom wall's sphere centres
  h.templates = sys.setup().templates;
  for (std::size_t b = 0; b < sys.bodies(); ++b) {
    h.id.push_back(static_cast<std::int64_t>(b + 1));
    h.species.push_back(sys.species(b));
    h.mass.push_back(sys.mass(b));
    const dem::Vec3 I = sys.inertia(b);
    h.inertia.insert(h.inertia.end(), {I.x, I.y, I.z});
  }
  for (const auto& w : run.walls()) {
    schema::WallInfo info;
    info.name = w.name;
    if (w.bumpy) {
      info.kind = "bumpy";
      const auto r = sys.bumpy_report(w.index);
      info.geometry = {1.5, 1.0, static_cast<double>(sys.setup().bumpy[w.index].spheres.size()), r.position.z};
      info.description = "triangular lattice of fixed d = 1 spheres, spacing 1.5 d";
    } else {
      info.kind = "plane";
      const auto& p = sys.setup().planes[w.index];
      info.geometry = {p.point.x, p.point.y, p.point.z, p.normal.x, p.normal.y, p.normal.z};
      info.description = "flat frictional wall, mu = " + std::to_string(p.mu);
    }
    h.walls.push_back(info);
  }
  h.observables = observable_names();
  h.scene = scene_parameters(run, source.scene_toml);
  h.provenance.source = "minimal_dem";
  h.provenance.inputs.push_back(
      {source.scene_path, sha256_hex(source.scene_toml), static_cast<std::uint64_t>(source.scene_toml.size())});
  h.provenance.command_line = source.command_line;
  h.author = source.author;
  h.provenance.code_version = std::string("rodflow ") + kVersion;
  h.provenance.created = utc_timestamp();
  h.provenance.notes.push_back("effective mass: " + scene::to_string(s.effective_mass) +
                               "; top wall contacts use the wall's rigid-body mass M_w");
  return h;
}

}  // namespace rodflow::run
