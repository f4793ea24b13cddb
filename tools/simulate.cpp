// rodflow simulate: runs a scene file with minimal_dem and streams the trajectory (schema §4):
// header with templates, bodies, walls and the scene; a frame every output_interval with the
// bodies, the walls (position, velocity, force by the grains) and the observables (energies
// and the energy ledger, max overlap, contact count, top wall z and force).
// Guards: dt above the stable limit is refused (scene validation); the run stops with a
// clear error, keeping the frames written so far, on a non-finite state or an overlap above
// overlap_limit.
#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "minimal_dem/preparation.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/scene/scene.h"
#include "rodflow/version.h"

namespace rodflow::tools {
namespace {

const std::vector<std::string> kObservables = {
    "kinetic_energy", "rotational_energy", "potential_energy", "elastic_energy", "wall_work",
    "dissipated_energy", "max_overlap", "contacts", "top_z", "top_force_z"};

schema::TrajectoryHeader make_header(const dem::Run& run, const std::string& scene_path, const std::string& toml) {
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
  h.observables = kObservables;
  auto& num = h.scene.numbers;
  auto& str = h.scene.strings;
  str["kind"] = scene::to_string(s.kind);
  str["drive"] = s.drive();
  str["driving"] = s.kind == scene::Kind::kSsh ? "gravity" : (s.kind == scene::Kind::kCustom ? "none" : "wall");
  str["effective_mass"] = scene::to_string(s.effective_mass);
  str["damping_velocity"] = scene::to_string(s.damping_velocity);
  str["initial_alignment"] = scene::to_string(s.initial_alignment);
  num["aspect_ratio"] = s.aspect_ratio;
  num["spheres_per_clump"] = h.templates.empty() ? 0 : h.templates[0].spheres;
  num["n_particles"] = static_cast<double>(sys.bodies());
  num["lx"] = dom.length(0);
  num["ly"] = s.kind == scene::Kind::kCustom ? dom.length(1) : s.ly;
  num["m_tilde"] = s.m_tilde;
  num["v_tilde"] = s.v_tilde;
  num["mu_p"] = s.mu_p;
  num["mu_w"] = s.mu_w;
  num["psi_deg"] = s.psi_deg;
  num["psi_prep_deg"] = s.psi_prep_deg;
  num["gravity"] = s.gravity ? 1 : 0;
  num["polydispersity"] = s.polydispersity;
  num["kn"] = s.kn;
  num["kt"] = s.kn * s.kt_over_kn;
  num["restitution"] = s.restitution;
  num["gamman_rate"] = s.gamman_rate;
  num["dt"] = s.dt;
  num["settle_time"] = s.settle_time;
  num["prep_time"] = s.prep_time;
  num["run_time"] = s.run_time;
  num["output_interval"] = s.output_interval;
  num["seed"] = static_cast<double>(s.seed);
  num["skin"] = s.skin;
  num["shear_start"] = run.shear_start();
  num["sidewalls"] = s.has_sidewalls() ? 1 : 0;
  h.scene.toml = toml;
  h.provenance.source = "minimal_dem";
  h.provenance.inputs.push_back({scene_path, sha256_hex(toml), static_cast<std::uint64_t>(toml.size())});
  h.provenance.command_line = command_line();
  h.provenance.code_version = std::string("rodflow ") + kVersion;
  h.provenance.created = utc_timestamp();
  h.provenance.notes.push_back("effective mass: " + scene::to_string(s.effective_mass) +
                               "; top wall contacts use the wall's rigid-body mass M_w");
  return h;
}

void fill_frame(const dem::Run& run, double e0, schema::Frame& f) {
  const dem::System& sys = run.system();
  f.step = sys.steps_done();
  f.time = sys.time();
  const auto& dom = sys.domain();
  f.box_edges = {dom.length(0), run.scene().kind == scene::Kind::kCustom ? dom.length(1) : run.scene().ly,
                 run.scene().kind == scene::Kind::kCustom ? dom.length(2) : run.top_height()};
  const bool periodic = dom.periodic[0] || dom.periodic[1] || dom.periodic[2];
  for (std::size_t b = 0; b < sys.bodies(); ++b) {
    const dem::Vec3 x = sys.position()[b], v = sys.velocity()[b], w = sys.angular_velocity(b);
    const dem::Quat q = sys.orientation()[b];
    for (int a = 0; a < 3; ++a) {
      f.position[3 * b + a] = x[a];
      f.velocity[3 * b + a] = v[a];
      f.angular_velocity[3 * b + a] = w[a];
    }
    f.orientation[4 * b] = q.w;
    f.orientation[4 * b + 1] = q.x;
    f.orientation[4 * b + 2] = q.y;
    f.orientation[4 * b + 3] = q.z;
    if (periodic)
      for (int a = 0; a < 3; ++a) f.image[3 * b + a] = sys.image()[b][a];
  }
  double top_z = 0, top_fz = 0;
  for (std::size_t k = 0; k < run.walls().size(); ++k) {
    const auto& wr = run.walls()[k];
    const dem::WallReport r = wr.bumpy ? sys.bumpy_report(wr.index) : sys.plane_report(wr.index);
    f.walls[k].position = {r.position.x, r.position.y, r.position.z};
    f.walls[k].velocity = {r.velocity.x, r.velocity.y, r.velocity.z};
    f.walls[k].force = {r.force.x, r.force.y, r.force.z};
    if (wr.name == "top") {
      top_z = r.position.z;
      top_fz = r.force.z;
    }
  }
  const double ke = sys.kinetic_energy(), re = sys.rotational_energy(), pe = sys.potential_energy(),
               el = sys.elastic_energy(), ww = sys.wall_work();
  // Ledger: energy put in by the walls minus the grains' energy change = dissipated (damping,
  // friction). Gravity changes during the ssh stages are external work not in wall_work.
  const double dis = e0 + ww - (ke + re + pe + el);
  f.observables = {ke, re, pe, el, ww, dis, sys.max_overlap(), static_cast<double>(sys.contacts()), top_z, top_fz};
}

}  // namespace

void register_simulate(CLI::App& root) {
  struct Options {
    std::string scene;
    std::string output;
    int threads = -1;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("simulate", "Run a scene with minimal_dem and write its trajectory (H5MD)");
  cmd->add_option("scene", opt->scene, "scene file (TOML, see `rodflow scene`)")->required();
  cmd->add_option("-o,--output", opt->output, "trajectory .h5 to write")->required();
  cmd->add_option("--threads", opt->threads, "OpenMP threads (default: the scene's threads; 0 = all cores)");
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  cmd->callback([opt] {
    std::ifstream in(opt->scene, std::ios::binary);
    if (!in) throw UsageError(opt->scene + ": cannot open scene file");
    std::ostringstream text;
    text << in.rdbuf();
    const scene::Scene s = scene::resolve(scene::from_toml(text.str(), opt->scene));
    const int threads = opt->threads >= 0 ? opt->threads : s.threads;
    if (threads > 0) omp_set_num_threads(threads);
    Stopwatch clock;
    dem::Run run(s);
    dem::System& sys = run.system();
    const schema::TrajectoryHeader header = make_header(run, opt->scene, text.str());
    schema::TrajectoryWriter writer(opt->output, header);
    schema::Frame frame;
    frame.resize(header);
    const double e0 = sys.kinetic_energy() + sys.rotational_energy() + sys.potential_energy() + sys.elastic_energy();
    const auto every = std::max<std::int64_t>(1, std::llround(s.output_interval / s.dt));
    const bool progress = isatty(2);
    auto write_frame = [&] {
      fill_frame(run, e0, frame);
      frame.validate(header, opt->output + " frame at t = " + std::to_string(sys.time()));  // NaN guard
      writer.append(frame);
    };
    write_frame();
    Stopwatch run_clock;
    std::int64_t done = 0;
    const std::int64_t total = run.total_steps();
    while (done < total) {
      const std::int64_t n = std::min(every, total - done);
      for (std::int64_t k = 0; k < n; ++k) {
        run.advance(1);
        if (sys.max_overlap() > s.overlap_limit) {
          std::ostringstream os;
          os << opt->scene << ": overlap " << sys.max_overlap() << " d above overlap_limit = " << s.overlap_limit
             << " at t = " << sys.time() << " (step " << sys.steps_done() << "); trajectory kept up to the last frame in "
             << opt->output;
          throw DataError(os.str());
        }
      }
      done += n;
      write_frame();
      if (progress) {
        const double rate = done / std::max(1e-9, run_clock.seconds());
        std::fprintf(stderr, "\r[%s] t = %.3f / %.3f  %.3g steps/s  ETA %.0f s  max overlap %.2e   ", run.stage().c_str(),
                     sys.time(), total * s.dt, rate, (total - done) / std::max(rate, 1e-9), sys.max_overlap());
      }
    }
    if (progress) std::fprintf(stderr, "\n");
    writer.close();
    const double seconds = clock.seconds();
    const double sphere_steps = static_cast<double>(sys.grain_spheres()) * total / std::max(1e-9, run_clock.seconds());
    if (opt->json) {
      nlohmann::ordered_json j;
      j["output"] = opt->output;
      j["kind"] = scene::to_string(s.kind);
      j["bodies"] = sys.bodies();
      j["steps"] = total;
      j["frames"] = writer.frames();
      j["time"] = sys.time();
      j["settle_kinetic_energy"] = run.settle_kinetic_energy();
      j["kinetic_energy"] = sys.kinetic_energy();
      j["max_overlap"] = sys.max_overlap();
      j["neighbor_builds"] = sys.neighbor_builds();
      j["wall_seconds"] = seconds;
      j["grain_sphere_steps_per_second"] = sphere_steps;
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("%s: %s, %zu bodies, %lld steps, %zu frames to t = %.4g; KE after settling %.4g; %.3g s (%.3g grain-sphere-steps/s)\n",
                opt->output.c_str(), scene::to_string(s.kind).c_str(), sys.bodies(), static_cast<long long>(total),
                writer.frames(), sys.time(), run.settle_kinetic_energy(), seconds, sphere_steps);
  });
}

}  // namespace rodflow::tools
