// `rodflow simulate` as a library entry point: the checkpointed run loop with its guards and the
// trajectory written under another name until it is complete (simulation.h).
#include "rodflow/run/simulation.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "minimal_dem/checkpoint.h"
#include "rodflow/common/atomic_output.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/input_file.h"
#include "rodflow/common/sha256.h"
#include "rodflow/run/frame_observables.h"
#include "rodflow/run/trajectory_header.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/scene/scene.h"

namespace rodflow::run {
namespace {

namespace fs = std::filesystem;

std::string format(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The trajectory being written: a temporary (no checkpoint) or OUTPUT.partial (checkpointed,
// so that a resumed run finds it), renamed over the output by commit().
class TrajectoryOutput {
 public:
  TrajectoryOutput(const fs::path& output, bool checkpointed) : final_(output) {
    if (checkpointed)
      partial_ = in_progress_path(output);
    else
      atomic_.emplace(output);
  }
  const fs::path& writing() const { return atomic_ ? atomic_->temporary_path() : partial_; }
  bool temporary() const { return atomic_.has_value(); }
  schema::TrajectoryWriter& create(const schema::TrajectoryHeader& header) {
    writer_.emplace(writing(), header);
    return *writer_;
  }
  schema::TrajectoryWriter& reopen(std::size_t keep_frames) {
    writer_.emplace(schema::TrajectoryWriter::reopen(writing(), keep_frames));
    return *writer_;
  }
  // Closes the trajectory and renames it over the output.
  void commit() {
    writer_->close();
    writer_.reset();
    if (atomic_) {
      atomic_->commit();
      return;
    }
    std::error_code ec;
    fs::rename(partial_, final_, ec);
    if (ec) throw DataError(final_.string() + ": cannot rename " + partial_.string() + " into place: " + ec.message());
  }

 private:
  fs::path final_, partial_;
  std::optional<AtomicOutput> atomic_;  // declared before writer_: the writer closes first
  std::optional<schema::TrajectoryWriter> writer_;
};

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

// The checkpoint to resume from, when there is one (refused when it belongs to another scene).
std::optional<dem::Checkpoint> checkpoint_to_resume(const SimulateOptions& o, const std::string& scene_hash) {
  if (!o.resume) return std::nullopt;
  const fs::path& ck = *o.checkpoint;
  if (!fs::exists(ck)) {
    if (o.notice) o.notice("notice: no checkpoint " + ck.string() + " yet: starting from scratch");
    return std::nullopt;
  }
  dem::Checkpoint c = dem::read_checkpoint(ck);
  if (c.scene_sha256 != scene_hash)
    throw DataError(ck.string() + ": checkpoint of another scene (scene sha256 " + c.scene_sha256.substr(0, 12) +
                    "...), not of " + o.scene.string() + " (" + scene_hash.substr(0, 12) + "...): refusing to resume");
  return c;
}

// Checks that the trajectory in progress is this run's and holds the frames the checkpoint
// counts; a finished run's output is taken up again when no trajectory is in progress.
void check_resumable(const SimulateOptions& o, const fs::path& partial, const std::string& text,
                     std::size_t keep, std::int64_t step) {
  if (!fs::exists(partial)) {
    if (!fs::exists(o.output))
      throw DataError(o.output.string() + ": cannot resume: the trajectory is missing (neither " + partial.string() +
                      " nor the output exists; checkpoint " + o.checkpoint->string() + ")");
    fs::copy_file(o.output, partial);
  }
  schema::TrajectoryReader r(partial);
  if (r.header().scene.toml != text)
    throw DataError(partial.string() + ": cannot resume: the trajectory was written for another scene than " +
                    o.scene.string());
  if (keep == 0 || r.frames() < keep || r.steps()[keep - 1] != step)
    throw DataError(partial.string() + ": cannot resume: it holds " + std::to_string(r.frames()) +
                    " complete frames, the checkpoint needs " + std::to_string(keep) + " ending at step " +
                    std::to_string(step));
}

SimulateSummary run_scene(const SimulateOptions& o, TrajectoryOutput& out) {
  const std::string text = read_input_file(o.scene);
  const std::string scene_hash = sha256_hex(text);
  const scene::Scene s = scene::resolve(scene::from_toml(text, o.scene.string()));
  const int threads = o.threads ? *o.threads : s.threads;
  if (threads > 0) omp_set_num_threads(threads);
  Stopwatch clock;
  const std::optional<dem::Checkpoint> resume = checkpoint_to_resume(o, scene_hash);

  dem::Run run(s);
  dem::System& sys = run.system();
  sys.set_neighbor_check_every(o.neighbor_check_every);
  const schema::TrajectoryHeader header = make_header(run, {o.scene.string(), text, o.command_line, o.author});
  double e0 = total_energy(sys);
  schema::TrajectoryWriter* writer = nullptr;
  schema::Frame frame;
  frame.resize(header);
  // A guard stopped the run: the frames so far go to the output, for a look at what happened.
  auto stop = [&](const std::string& why) {
    out.commit();
    throw DataError(why + "; trajectory kept up to the last frame in " + o.output.string());
  };
  auto write_frame = [&] {
    fill_frame(run, e0, frame);
    try {
      frame.validate(header, o.output.string() + " frame at t = " + std::to_string(sys.time()));  // NaN guard
    } catch (const DataError& e) {
      stop(e.what());
    }
    writer->append(frame);
  };
  if (resume) {
    run.restore(resume->run);
    e0 = resume->initial_energy;
    const auto keep = static_cast<std::size_t>(resume->frames_written);
    check_resumable(o, out.writing(), text, keep, sys.steps_done());
    writer = &out.reopen(keep);
    char line[512];
    std::snprintf(line, sizeof line, "resuming from %s at t = %.6g (step %lld, %zu frames kept)",
                  o.checkpoint->c_str(), sys.time(), static_cast<long long>(sys.steps_done()), keep);
    if (o.notice) o.notice(line);
  } else {
    writer = &out.create(header);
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
    if (per_body > 1e-3 && o.notice) {
      char line[512];
      std::snprintf(line, sizeof line,
                    "notice: kinetic energy %.3g per body (%.4g in all) at the end of settle_time = %g: "
                    "the deposit is not at rest (grains inserted up to z = %.3g d need sqrt(2 z) = %.3g to fall); "
                    "a longer settle_time gives a settled start",
                    per_body, run.settle_kinetic_energy(), s.settle_time, z_insert, std::sqrt(2 * z_insert));
      o.notice(line);
    }
  };

  const auto every = std::max<std::int64_t>(1, std::llround(s.output_interval / s.dt));
  const double ck_interval = o.checkpoint_interval ? *o.checkpoint_interval : 10 * s.output_interval;
  const auto ck_every = std::max<std::int64_t>(1, std::llround(ck_interval / s.dt));
  std::int64_t next_checkpoint = sys.steps_done() + ck_every;
  SimulateSummary sum;
  auto write_checkpoint = [&] {
    Stopwatch ck_clock;
    dem::Checkpoint c;
    c.scene_toml = text;
    c.scene_sha256 = scene_hash;
    c.frames_written = static_cast<std::int64_t>(writer->frames());
    c.initial_energy = e0;
    c.run = run.state();
    dem::write_checkpoint(*o.checkpoint, c);
    ++sum.checkpoints_written;
    sum.checkpoint_seconds += ck_clock.seconds();
  };
  bool guard_warned = false;
  auto check_guard = [&] {
    const auto& g = sys.skin_guard();
    if (g.events == 0 || guard_warned) return;
    guard_warned = true;
    char line[512];
    std::snprintf(line, sizeof line,
                  "warning: at t = %.6g a sphere had moved %.4g d since the last neighbour-list build, "
                  "more than skin/2 = %.4g d plus the %.3g d one step can explain: contacts may have been missed "
                  "(skin guard; occurrences are counted in the summary)",
                  g.first_time, g.first_displacement, 0.5 * s.skin, g.first_step_bound);
    if (o.notice) o.notice(line);
  };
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
        os << o.scene.string() << ": overlap " << sys.max_overlap() << " d above overlap_limit = " << s.overlap_limit
           << " at t = " << sys.time() << " (step " << sys.steps_done() << ")";
        stop(os.str());
      }
    }
    done += n;
    write_frame();
    check_guard();
    check_settled();
    if (o.checkpoint && done >= next_checkpoint && done < total) {
      write_checkpoint();
      next_checkpoint = done + ck_every;
    }
    if (o.progress) {
      const double rate = (done - start) / std::max(1e-9, run_clock.seconds());
      o.progress({run.stage(), sys.time(), total * s.dt, rate, (total - done) / std::max(rate, 1e-9), sys.max_overlap()});
    }
  }
  sum.frames = writer->frames();
  out.commit();
  const auto& guard = sys.skin_guard();
  sum.output = o.output.string();
  sum.kind = scene::to_string(s.kind);
  sum.bodies = sys.bodies();
  sum.steps = total;
  sum.steps_this_run = total - start;
  sum.time = sys.time();
  if (resume) sum.resumed_from_time = resumed_at;
  sum.settle_kinetic_energy = run.settle_kinetic_energy();
  sum.kinetic_energy = sys.kinetic_energy();
  sum.rotational_energy = sys.rotational_energy();
  sum.max_overlap = sys.max_overlap();
  sum.neighbor_builds = sys.neighbor_builds();
  sum.skin_guard_events = guard.events;
  sum.skin_guard_worst_displacement = guard.worst_displacement;
  sum.wall_seconds = clock.seconds();
  sum.threads = omp_get_max_threads();
  sum.grain_sphere_steps_per_second =
      static_cast<double>(sys.grain_spheres()) * (total - start) / std::max(1e-9, run_clock.seconds());
  return sum;
}

}  // namespace

bool SimulateOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (scene.empty()) return fail("scene: a scene file is needed");
  if (output.empty()) return fail("output: a trajectory file is needed");
  if (resume && !checkpoint) return fail("resume: needs a checkpoint file (--checkpoint FILE)");
  if (checkpoint_interval && !checkpoint) return fail("checkpoint_interval: needs a checkpoint file (--checkpoint FILE)");
  if (checkpoint_interval && !(*checkpoint_interval > 0 && std::isfinite(*checkpoint_interval)))
    return fail("checkpoint_interval must be > 0");
  if (neighbor_check_every < 1) return fail("neighbor_check_every must be >= 1");
  return true;
}

fs::path in_progress_path(const fs::path& output) {
  fs::path p = output;
  p += ".partial";
  return p;
}

SimulateSummary simulate(const SimulateOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw UsageError("simulate: " + why);
  // One writer per trajectory and checkpoint: a second run on either is refused, naming this one.
  const OutputLock output_lock(options.output);
  std::optional<OutputLock> checkpoint_lock;
  if (options.checkpoint) checkpoint_lock.emplace(*options.checkpoint);
  TrajectoryOutput out(options.output, options.checkpoint.has_value());
  try {
    return run_scene(options, out);
  } catch (const UsageError&) {
    throw;
  } catch (const DataError& e) {
    if (!out.temporary()) throw;
    std::string message = e.what();  // name the user's output, not its temporary
    replace_all(message, out.writing().string(), options.output.string());
    throw DataError(message);
  }
}

nlohmann::ordered_json to_json(const SimulateSummary& s) {
  nlohmann::ordered_json j;
  j["output"] = s.output;
  j["kind"] = s.kind;
  j["bodies"] = s.bodies;
  j["steps"] = s.steps;
  j["steps_this_run"] = s.steps_this_run;
  j["frames"] = s.frames;
  j["time"] = s.time;
  j["resumed_from_time"] = s.resumed_from_time ? nlohmann::ordered_json(*s.resumed_from_time) : nullptr;
  j["settle_kinetic_energy"] = s.settle_kinetic_energy;
  j["kinetic_energy"] = s.kinetic_energy;
  j["rotational_energy"] = s.rotational_energy;
  j["max_overlap"] = s.max_overlap;
  j["neighbor_builds"] = s.neighbor_builds;
  j["skin_guard_events"] = s.skin_guard_events;
  j["skin_guard_worst_displacement"] = s.skin_guard_worst_displacement;
  j["checkpoints_written"] = s.checkpoints_written;
  j["checkpoint_seconds"] = s.checkpoint_seconds;
  j["wall_seconds"] = s.wall_seconds;
  j["grain_sphere_steps_per_second"] = s.grain_sphere_steps_per_second;
  j["threads"] = s.threads;
  return j;
}

std::string one_line(const SimulateSummary& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %s, %zu bodies, %lld steps, %zu frames to t = %.4g; KE after settling %.4g; skin guard events %lld",
                s.output.c_str(), s.kind.c_str(), s.bodies, static_cast<long long>(s.steps), s.frames, s.time,
                s.settle_kinetic_energy, static_cast<long long>(s.skin_guard_events));
  std::string line = buf;
  if (s.resumed_from_time) line += "; resumed at t = " + format("%.6g", *s.resumed_from_time);
  if (s.checkpoints_written)
    line += "; " + std::to_string(s.checkpoints_written) + " checkpoints (" + format("%.3g", s.checkpoint_seconds) + " s)";
  line += "; " + format("%.3g", s.wall_seconds) + " s (" + format("%.3g", s.grain_sphere_steps_per_second) +
          " grain-sphere-steps/s)";
  return line;
}

}  // namespace rodflow::run
