// rodflow simulate: runs a scene file with minimal_dem and streams the trajectory (schema §4):
// header with templates, bodies, walls and the scene; a frame every output_interval with the
// bodies, the walls (position, velocity, force by the grains) and the observables (energies
// and the energy ledger, max overlap, contact count, top wall z and force).
// Guards: dt above the stable limit is refused (scene validation); the run stops with a
// clear error, keeping the frames written so far, on a non-finite state or an overlap above
// overlap_limit; the skin guard (System::skin_guard) warns once when contacts may have been
// missed between neighbour-list builds and the summary counts the occurrences.
// Energy ledger (observables): dissipated = E0 + wall_work + gravity_work - (kinetic +
// rotational + potential + elastic), gravity_work being the jumps of -M g . x when g changes
// (ssh stages), so the ledger closes across slope changes.
// Checkpoint/restart (issue 3): with --checkpoint FILE the whole Run state is written
// atomically (minimal_dem/checkpoint.h) at the first frame boundary after every
// --checkpoint-interval of simulated time; --resume reads it, refuses another scene (SHA-256 of
// the scene text), reopens the trajectory keeping exactly the frames written up to the
// checkpoint and goes on: the trajectory is bit-identical to an uninterrupted run's.
#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "minimal_dem/checkpoint.h"
#include "minimal_dem/preparation.h"
#include "rodflow/common/atomic_output.h"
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
    "gravity_work", "dissipated_energy", "max_overlap", "contacts", "top_z", "top_force_z"};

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
               el = sys.elastic_energy(), ww = sys.wall_work(), gw = sys.gravity_work();
  // Ledger: energy put in by the walls and by the changes of gravity (the jumps of the
  // potential energy reference at the ssh stage changes) minus the grains' energy change =
  // dissipated (damping, friction, and the integrator's error).
  const double dis = e0 + ww + gw - (ke + re + pe + el);
  f.observables = {ke, re, pe, el, ww, gw, dis, sys.max_overlap(), static_cast<double>(sys.contacts()), top_z, top_fz};
}

}  // namespace

void register_simulate(CLI::App& root) {
  struct Options {
    std::string scene;
    std::string output;
    std::string checkpoint;
    double checkpoint_interval = 0;
    bool resume = false;
    int threads = -1;
    int neighbor_check_every = 1;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand("simulate", "Run a scene with minimal_dem and write its trajectory (H5MD)");
  cmd->add_option("scene", opt->scene, "scene file (TOML, see `rodflow scene`)")->required();
  cmd->add_option("-o,--output", opt->output, "trajectory .h5 to write")->required();
  cmd->add_option("--checkpoint", opt->checkpoint, "checkpoint file (HDF5) written atomically during the run");
  cmd->add_option("--checkpoint-interval", opt->checkpoint_interval,
                  "simulated time between checkpoints (at the next frame boundary; default: 10 output intervals)");
  cmd->add_flag("--resume", opt->resume,
                "continue from --checkpoint (same scene only), keeping the trajectory's frames written up to it; "
                "starts from scratch, with a notice, when the checkpoint does not exist");
  cmd->add_option("--threads", opt->threads, "OpenMP threads (default: the scene's threads; 0 = all cores)");
  cmd->add_option("--neighbor-check-every", opt->neighbor_check_every,
                  "check the Verlet list every K steps instead of every step (faster, unsafe for fast grains: "
                  "the skin guard reports it)");
  cmd->add_flag("--json", opt->json, "print the summary as JSON");
  cmd->callback([opt] {
    if (opt->resume && opt->checkpoint.empty()) throw UsageError("simulate: --resume needs --checkpoint FILE");
    if (opt->checkpoint_interval != 0 && opt->checkpoint.empty())
      throw UsageError("simulate: --checkpoint-interval needs --checkpoint FILE");
    if (opt->checkpoint_interval < 0 || !std::isfinite(opt->checkpoint_interval))
      throw UsageError("simulate: --checkpoint-interval must be > 0");
    if (opt->neighbor_check_every < 1) throw UsageError("simulate: --neighbor-check-every must be >= 1");
    std::ifstream in(opt->scene, std::ios::binary);
    if (!in) throw UsageError(opt->scene + ": cannot open scene file");
    std::ostringstream text_stream;
    text_stream << in.rdbuf();
    const std::string text = text_stream.str();
    const std::string scene_hash = sha256_hex(text);
    const scene::Scene s = scene::resolve(scene::from_toml(text, opt->scene));
    const int threads = opt->threads >= 0 ? opt->threads : s.threads;
    if (threads > 0) omp_set_num_threads(threads);
    Stopwatch clock;

    // One writer per trajectory and checkpoint: a second run on either is refused, naming this one.
    const OutputLock output_lock(opt->output);
    std::optional<OutputLock> checkpoint_lock;
    if (!opt->checkpoint.empty()) checkpoint_lock.emplace(opt->checkpoint);

    // A checkpoint to resume from (refused when it belongs to another scene).
    std::optional<dem::Checkpoint> resume;
    if (opt->resume) {
      if (std::filesystem::exists(opt->checkpoint)) {
        resume = dem::read_checkpoint(opt->checkpoint);
        if (resume->scene_sha256 != scene_hash)
          throw DataError(opt->checkpoint + ": checkpoint of another scene (scene sha256 " + resume->scene_sha256.substr(0, 12) +
                          "...), not of " + opt->scene + " (" + scene_hash.substr(0, 12) + "...): refusing to resume");
      } else {
        std::fprintf(stderr, "rodflow simulate: notice: no checkpoint %s yet: starting from scratch\n", opt->checkpoint.c_str());
      }
    }

    dem::Run run(s);
    dem::System& sys = run.system();
    sys.set_neighbor_check_every(opt->neighbor_check_every);
    const schema::TrajectoryHeader header = make_header(run, opt->scene, text);
    double e0 = sys.kinetic_energy() + sys.rotational_energy() + sys.potential_energy() + sys.elastic_energy();
    std::optional<schema::TrajectoryWriter> writer;
    schema::Frame frame;
    frame.resize(header);
    auto write_frame = [&] {
      fill_frame(run, e0, frame);
      frame.validate(header, opt->output + " frame at t = " + std::to_string(sys.time()));  // NaN guard
      writer->append(frame);
    };
    if (resume) {
      run.restore(resume->run);
      e0 = resume->initial_energy;
      const auto keep = static_cast<std::size_t>(resume->frames_written);
      {  // the trajectory must be this run's, with the frames the checkpoint counts
        if (!std::filesystem::exists(opt->output))
          throw DataError(opt->output + ": cannot resume: the trajectory is missing (checkpoint " + opt->checkpoint + ")");
        schema::TrajectoryReader r(opt->output);
        if (r.header().scene.toml != text)
          throw DataError(opt->output + ": cannot resume: the trajectory was written for another scene than " + opt->scene);
        if (keep == 0 || r.frames() < keep || r.steps()[keep - 1] != sys.steps_done())
          throw DataError(opt->output + ": cannot resume: it holds " + std::to_string(r.frames()) +
                          " complete frames, the checkpoint needs " + std::to_string(keep) + " ending at step " +
                          std::to_string(sys.steps_done()));
      }
      writer.emplace(schema::TrajectoryWriter::reopen(opt->output, keep));
      std::fprintf(stderr, "rodflow simulate: resuming from %s at t = %.6g (step %lld, %zu frames kept)\n",
                   opt->checkpoint.c_str(), sys.time(), static_cast<long long>(sys.steps_done()), keep);
    } else {
      writer.emplace(opt->output, header);
      write_frame();
    }
    const double resumed_at = resume ? sys.time() : -1;
    // Settling check: the insertion lattice is tall, and the deposit is not at rest until the
    // highest grains have fallen (free fall from height H takes sqrt(2 H)).
    double z_insert = 0;
    for (const auto& x : sys.position()) z_insert = std::max(z_insert, x.z);
    bool settle_checked = run.settle_kinetic_energy() >= 0;
    auto check_settled = [&] {
      if (settle_checked || run.settle_kinetic_energy() < 0) return;
      settle_checked = true;
      const double per_body = run.settle_kinetic_energy() / std::max<std::size_t>(1, sys.bodies());
      if (per_body > 1e-3)
        std::fprintf(stderr,
                     "rodflow simulate: notice: kinetic energy %.3g per body (%.4g in all) at the end of settle_time = %g: "
                     "the deposit is not at rest (grains inserted up to z = %.3g d need sqrt(2 z) = %.3g to fall); "
                     "a longer settle_time gives a settled start\n",
                     per_body, run.settle_kinetic_energy(), s.settle_time, z_insert, std::sqrt(2 * z_insert));
    };

    const auto every = std::max<std::int64_t>(1, std::llround(s.output_interval / s.dt));
    const double ck_interval = opt->checkpoint_interval > 0 ? opt->checkpoint_interval : 10 * s.output_interval;
    const auto ck_every = std::max<std::int64_t>(1, std::llround(ck_interval / s.dt));
    std::int64_t next_checkpoint = sys.steps_done() + ck_every;
    std::size_t checkpoints = 0;
    double checkpoint_seconds = 0;
    auto write_checkpoint = [&] {
      Stopwatch ck_clock;
      dem::Checkpoint c;
      c.scene_toml = text;
      c.scene_sha256 = scene_hash;
      c.frames_written = static_cast<std::int64_t>(writer->frames());
      c.initial_energy = e0;
      c.run = run.state();
      dem::write_checkpoint(opt->checkpoint, c);
      ++checkpoints;
      checkpoint_seconds += ck_clock.seconds();
    };
    bool guard_warned = false;
    auto check_guard = [&] {
      const auto& g = sys.skin_guard();
      if (g.events == 0 || guard_warned) return;
      guard_warned = true;
      std::fprintf(stderr,
                   "rodflow simulate: warning: at t = %.6g a sphere had moved %.4g d since the last neighbour-list build, "
                   "more than skin/2 = %.4g d plus the %.3g d one step can explain: contacts may have been missed "
                   "(skin guard; occurrences are counted in the summary)\n",
                   g.first_time, g.first_displacement, 0.5 * s.skin, g.first_step_bound);
    };
    const bool progress = isatty(2);
    Stopwatch run_clock;
    const std::int64_t start = sys.steps_done();
    std::int64_t done = start;
    const std::int64_t total = run.total_steps();
    while (done < total) {
      const std::int64_t n = std::min(every - done % every, total - done);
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
      check_guard();
      check_settled();
      if (!opt->checkpoint.empty() && done >= next_checkpoint && done < total) {
        write_checkpoint();
        next_checkpoint = done + ck_every;
      }
      if (progress) {
        const double rate = (done - start) / std::max(1e-9, run_clock.seconds());
        std::fprintf(stderr, "\r[%s] t = %.3f / %.3f  %.3g steps/s  ETA %.0f s  max overlap %.2e   ", run.stage().c_str(),
                     sys.time(), total * s.dt, rate, (total - done) / std::max(rate, 1e-9), sys.max_overlap());
      }
    }
    if (progress) std::fprintf(stderr, "\n");
    const std::size_t frames = writer->frames();
    writer->close();
    const double seconds = clock.seconds();
    const double sphere_steps =
        static_cast<double>(sys.grain_spheres()) * (total - start) / std::max(1e-9, run_clock.seconds());
    const auto& guard = sys.skin_guard();
    if (opt->json) {
      nlohmann::ordered_json j;
      j["output"] = opt->output;
      j["kind"] = scene::to_string(s.kind);
      j["bodies"] = sys.bodies();
      j["steps"] = total;
      j["steps_this_run"] = total - start;
      j["frames"] = frames;
      j["time"] = sys.time();
      j["resumed_from_time"] = resume ? nlohmann::ordered_json(resumed_at) : nlohmann::ordered_json(nullptr);
      j["settle_kinetic_energy"] = run.settle_kinetic_energy();
      j["kinetic_energy"] = sys.kinetic_energy();
      j["rotational_energy"] = sys.rotational_energy();
      j["max_overlap"] = sys.max_overlap();
      j["neighbor_builds"] = sys.neighbor_builds();
      j["skin_guard_events"] = guard.events;
      j["skin_guard_worst_displacement"] = guard.worst_displacement;
      j["checkpoints_written"] = checkpoints;
      j["checkpoint_seconds"] = checkpoint_seconds;
      j["wall_seconds"] = seconds;
      j["grain_sphere_steps_per_second"] = sphere_steps;
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("%s: %s, %zu bodies, %lld steps, %zu frames to t = %.4g; KE after settling %.4g; skin guard events %lld",
                opt->output.c_str(), scene::to_string(s.kind).c_str(), sys.bodies(), static_cast<long long>(total),
                frames, sys.time(), run.settle_kinetic_energy(), static_cast<long long>(guard.events));
    if (resume) std::printf("; resumed at t = %.6g", resumed_at);
    if (checkpoints) std::printf("; %zu checkpoints (%.3g s)", checkpoints, checkpoint_seconds);
    std::printf("; %.3g s (%.3g grain-sphere-steps/s)\n", seconds, sphere_steps);
  });
}

}  // namespace rodflow::tools
