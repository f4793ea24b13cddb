#include "rodflow/io/liggghts_import.h"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <iomanip>
#include <memory>
#include <numeric>
#include <sstream>

#include "rodflow/common/atomic_output.h"
#include "rodflow/common/clock.h"
#include "rodflow/common/error.h"
#include "rodflow/common/sha256.h"
#include "rodflow/geometry/clump_template.h"
#include "rodflow/io/async_appender.h"
#include "rodflow/io/dump_pipeline.h"
#include "rodflow/io/scene_hints.h"
#include "rodflow/version.h"

namespace rodflow::io {
namespace fs = std::filesystem;
namespace {

std::string fmt(double x, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << x;
  return s.str();
}

std::vector<schema::InputFile> hash_inputs(const std::vector<fs::path>& inputs) {
  std::vector<schema::InputFile> out;
  for (const auto& p : inputs) {
    std::error_code ec;
    const auto bytes = fs::file_size(p, ec);
    out.push_back({p.string(), sha256_file(p), ec ? 0 : static_cast<std::uint64_t>(bytes)});
  }
  return out;
}

bool is_grain(const DumpFrame& f, std::size_t r, const ClumpOptions& options) {
  return std::find(options.grain_types.begin(), options.grain_types.end(), f.type[r]) != options.grain_types.end() &&
         !(f.has_mol && f.mol[r] == -1);
}

// The grain spheres must have d = 1 once in reduced units (the frame is converted already for
// an SI dump). A dump far from it is most likely in SI units: the message says how to read it.
void check_sphere_diameter(const DumpFrame& f, const ClumpOptions& clumps, const ImportOptions& options) {
  if (!f.has_radius) return;
  for (std::size_t r = 0; r < f.atoms(); ++r) {
    if (!is_grain(f, r, clumps) || std::abs(f.radius[r] - 0.5) <= 1e-6) continue;
    if (options.units == DumpUnits::kSi)
      throw DataError(f.where(r) + ": grain sphere diameter " + fmt(2 * f.radius[r] * *options.diameter) +
                      " m is not --diameter " + fmt(*options.diameter) + " m (rodflow's unit of length d)");
    const double d = 2 * f.radius[r];
    throw DataError(f.where(r) + ": grain sphere diameter " + fmt(d) +
                    " is far from 1: rodflow reads reduced units (d = 1, " +
                    "docs/conventions.md); a dump of LIGGGHTS `units si` imports with --units si --diameter " + fmt(d) +
                    " [--gravity 9.81]");
  }
}

// The mass of one sphere, kg, for an SI dump: from --density, else from the grains' mass column
// (the clump's mass on each of its spheres, LIGGGHTS's Monte Carlo value for clumps), else 0.
double si_sphere_mass(const DumpFrame& f, const ClumpOptions& clumps, const ImportOptions& options,
                      const geometry::ClumpTemplate& clump, std::vector<std::string>& notes) {
  const double d = *options.diameter;
  if (options.density) {
    notes.push_back("units: m = rho pi d^3 / 6 = " + fmt(sphere_mass(d, *options.density), 7) + " kg from --density " +
                    fmt(*options.density) + " kg/m^3");
    return sphere_mass(d, *options.density);
  }
  if (f.has_mass) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t r = 0; r < f.atoms(); ++r)
      if (is_grain(f, r, clumps)) sum += f.mass[r], ++n;
    if (n > 0 && sum > 0) {
      const double m = sum / n / clump.mass;
      notes.push_back("units: m = " + fmt(m, 7) + " kg from the dump's mass column (" + fmt(sum / n, 7) +
                      " kg per body over the template's " + fmt(clump.mass, 7) + " m" +
                      (clump.spheres > 1 ? "; LIGGGHTS's Monte Carlo clump mass: within ~5e-4 relative)" : ")"));
      return m;
    }
  }
  if (f.has_force)
    throw DataError(f.file + ":" + std::to_string(f.atoms_line) +
                    ": the dump has forces (fx fy fz, N) but neither a mass column nor --density: give --density "
                    "(kg/m^3) so that forces convert to rodflow's unit m g");
  notes.push_back("units: the sphere mass in kg is not known (no --density, no mass column, no forces to convert)");
  return 0.0;
}

// The clump template: R from the scene, else from the measured sphere spacing.
geometry::ClumpTemplate choose_template(const ClumpLayout& layout, const DumpFrame& first, const SceneHints& hints,
                                        std::vector<std::string>& notes) {
  const int n = layout.spheres_per_body;
  try {
    if (n == 1) {
      if (hints.aspect_ratio && *hints.aspect_ratio != 1.0)
        throw DataError(first.file + ": the scene says aspect_ratio " + fmt(*hints.aspect_ratio) +
                        " but the dump's bodies are single spheres");
      return geometry::make_clump_template(1.0);
    }
    if (hints.aspect_ratio) {
      notes.push_back("template: R = " + fmt(*hints.aspect_ratio) + " from the scene file, " + std::to_string(n) +
                      " spheres per clump");
      return geometry::make_clump_template(*hints.aspect_ratio, n);
    }
    const double s = mean_sphere_spacing(layout, first);
    const double measured = 1.0 + (n - 1) * s;
    const double R = std::round(measured * 1000.0) / 1000.0;
    notes.push_back("template: R = " + fmt(R) + " from the first frame's mean sphere spacing " + fmt(s, 7) +
                    " (R = 1 + (n-1) s = " + fmt(measured, 7) + " for n = " + std::to_string(n) +
                    " spheres, rounded to 0.001)");
    return geometry::make_clump_template(R, n);
  } catch (const UsageError& e) {
    throw DataError(first.file + ":" + std::to_string(first.atoms_line) + ": no valid clump template: " + e.what());
  }
}

schema::TrajectoryHeader make_header(const ClumpLayout& layout, const geometry::ClumpTemplate& clump,
                                     const DumpFrame& first, const SceneHints& hints, const std::optional<double>& dt,
                                     const ImportOptions& options, const schema::PhysicalScale& scale) {
  schema::TrajectoryHeader h;
  h.author = options.author;
  h.scale = scale;
  h.time_is_step = !dt;
  for (int a = 0; a < 3; ++a)
    h.boundary[a] = first.periodic(a) ? schema::Boundary::kPeriodic : schema::Boundary::kNone;
  h.origin = first.lo;
  h.id = layout.body_id;
  h.species.assign(layout.bodies(), 0);
  h.mass.assign(layout.bodies(), clump.mass);
  h.inertia.reserve(3 * layout.bodies());
  for (std::size_t b = 0; b < layout.bodies(); ++b) h.inertia.insert(h.inertia.end(), clump.inertia.begin(), clump.inertia.end());
  h.templates = {clump};
  h.walls = describe_walls(layout, first);
  h.observables = {"kinetic_energy", "rotational_energy"};
  auto& sc = h.scene;
  sc.numbers["aspect_ratio"] = clump.aspect_ratio;
  sc.numbers["spheres_per_clump"] = clump.spheres;
  sc.numbers["sidewalls"] = first.periodic(1) ? 0.0 : 1.0;
  sc.numbers["lx"] = first.length(0);
  sc.numbers["ly"] = first.length(1);
  if (dt) sc.numbers["dt"] = *dt;
  sc.strings["importer"] = "liggghts";
  sc.strings["membership"] = layout.membership;
  sc.toml = hints.toml;
  h.provenance.source = "liggghts import";
  h.provenance.code_version = kVersion;
  h.provenance.created = utc_timestamp();
  return h;
}

std::vector<std::string> static_notes(const ClumpLayout& layout, const DumpFrame& first,
                                      const schema::TrajectoryHeader& h, const std::optional<double>& dt,
                                      const ImportOptions& options, const SiScale& si) {
  std::vector<std::string> notes;
  if (options.units == DumpUnits::kSi)
    notes.push_back("units: an SI dump (--units si) converted to reduced units: 1 d = " + fmt(si.diameter, 10) +
                    " m (--diameter), g = " + fmt(si.gravity, 10) + " m/s^2, 1 sqrt(d/g) = " + fmt(si.time(), 10) +
                    " s, 1 sqrt(g d) = " + fmt(si.velocity(), 10) + " m/s" +
                    (si.mass > 0 ? ", 1 m = " + fmt(si.mass, 10) + " kg, 1 m g = " + fmt(si.force(), 10) + " N" : "") +
                    (dt && options.dt ? "; --dt " + fmt(*options.dt, 10) + " s" : ""));
  notes.push_back("membership: " + layout.membership + "; " + std::to_string(layout.bodies()) + " bodies");
  notes.push_back("centre of mass = mean of the sphere centres (equal spheres, symmetric template); velocity = mean "
                  "of the sphere velocities (the rotational parts cancel); axis = last minus first sphere by atom id; "
                  "angular velocity = the omega column");
  notes.push_back("mass and inertia: the template's exact union values (mass " + fmt(h.templates[0].mass, 7) + ")");
  for (int a = 0; a < 3; ++a) {
    if (!first.periodic(a) || first.unwrapped[a]) continue;
    const char axis = "xyz"[a];
    if (first.has_image[a])
      notes.push_back(std::string("periodic ") + axis + ": unwrapped with the image flags i" + axis);
    else
      notes.push_back(std::string("periodic ") + axis + " without i" + axis + ": spheres unwrapped by minimum image within "
                      "a clump, centres followed between frames by minimum image (valid while a body moves less than "
                      "half the box between frames)");
  }
  for (std::size_t w = 0; w < layout.walls.size(); ++w)
    notes.push_back("wall " + layout.walls[w].name + ": " + std::to_string(layout.walls[w].atom_ids.size()) +
                    " spheres of type " + std::to_string(layout.walls[w].type));
  if (layout.ignored_atoms) notes.push_back(std::to_string(layout.ignored_atoms) + " atoms of other types ignored");
  if (!first.has_velocity) notes.push_back("the dump has no vx vy vz: velocities are zero");
  if (!first.has_omega) notes.push_back("the dump has no omegax..z: angular velocities are zero");
  notes.push_back(dt ? "time = step * dt, dt = " + fmt(*dt, 10) + " sqrt(d/g)" : "no dt given: time = step");
  return notes;
}

std::vector<std::string> final_notes(std::vector<std::string> notes, const ImportSummary& s) {
  if (s.spheres_per_clump > 1)
    notes.push_back("rigidity: worst sphere-spacing deviation " + fmt(s.worst_rigidity, 3) + " d (tolerance " +
                    fmt(s.rigidity_tolerance, 3) + " d, from the 6-digit %g of the dump)");
  notes.push_back("omega: the spheres of a body agree within " + fmt(s.worst_omega_disagreement, 3));
  if (s.mass_column)
    notes.push_back("LIGGGHTS mass column: " + fmt(*s.mass_column, 7) + " per clump (its Monte Carlo estimate); the "
                    "trajectory uses the exact union mass " + fmt(s.template_mass, 7));
  if (s.duplicates) notes.push_back(std::to_string(s.duplicates) + " repeated timesteps: the later frame kept");
  if (s.dropped) notes.push_back(std::to_string(s.dropped) + " truncated frames dropped");
  return notes;
}

}  // namespace

bool ImportOptions::IsValid(std::string* why) const {
  auto no = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (inputs.empty()) return no("no dump files given");
  if (dt && !(*dt > 0.0 && std::isfinite(*dt))) return no("--dt must be a positive number");
  if (threads < 0) return no("--threads must be 0 (the machine's cores) or more");
  if (fields != DumpFields::kAll && !output.empty()) return no("a trajectory is written with every column of the dumps");
  auto positive = [](const std::optional<double>& v) { return v && *v > 0.0 && std::isfinite(*v); };
  if (units == DumpUnits::kSi) {
    if (!diameter) return no("--units si needs --diameter D: the grain sphere diameter in metres");
    if (!positive(diameter)) return no("--diameter must be a positive number (metres)");
    if (gravity && !positive(gravity)) return no("--gravity must be a positive number (m/s^2)");
    if (density && !positive(density)) return no("--density must be a positive number (kg/m^3)");
  } else if (diameter || gravity || density) {
    return no("--diameter, --gravity and --density describe an SI dump: give them with --units si");
  }
  return clumps.IsValid(why);
}

std::vector<fs::path> match_files(const fs::path& pattern) {
  std::vector<fs::path> out;
  const fs::path dir = pattern.has_parent_path() ? pattern.parent_path() : fs::path(".");
  const std::string name = pattern.filename().string();
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (fnmatch(name.c_str(), n.c_str(), FNM_PERIOD) == 0 && it->is_regular_file(ec))
      out.push_back(pattern.has_parent_path() ? it->path() : fs::path(n));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> expand_inputs(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> out;
  for (const fs::path& p : inputs) {
    std::error_code ec;
    if (fs::exists(p, ec) || p.filename().string().find_first_of("*?[") == std::string::npos) {
      out.push_back(p);
      continue;
    }
    const std::vector<fs::path> matched = match_files(p);
    if (matched.empty()) throw DataError(p.string() + ": no file matches this pattern");
    out.insert(out.end(), matched.begin(), matched.end());
  }
  return out;
}

std::vector<fs::path> order_by_first_timestep(const std::vector<fs::path>& inputs) {
  std::vector<std::pair<std::int64_t, std::size_t>> keys;
  for (std::size_t i = 0; i < inputs.size(); ++i) keys.push_back({read_first_timestep(inputs[i]), i});
  std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<fs::path> out;
  for (const auto& k : keys) out.push_back(inputs[k.second]);
  return out;
}

std::string ImportSummary::one_line() const {
  std::ostringstream s;
  s << "imported " << frames << " frames x " << bodies;
  if (spheres_per_clump > 1)
    s << " clumps (R = " << aspect_ratio << ", " << spheres_per_clump << " spheres per clump, " << membership << ")";
  else
    s << " bodies (single spheres, " << membership << ")";
  if (!walls.empty()) {
    s << ", walls";
    for (const auto& w : walls) s << " " << w;
  }
  if (units == DumpUnits::kSi) s << "; from SI units with d = " << scale.length_m << " m";
  s.precision(2);
  if (spheres_per_clump > 1) s << "; worst rigidity deviation " << std::scientific << worst_rigidity << " d";
  s << std::fixed << std::setprecision(1) << "; " << text_bytes / 1e6 << " MB of dump text in " << std::setprecision(2) << seconds
    << " s (" << std::setprecision(0) << megabytes_per_second() << " MB/s)";
  return s.str();
}

WarningSink warnings_or_stderr(const WarningSink& warn) {
  return warn ? warn : WarningSink([](const std::string& m) { std::fprintf(stderr, "%s\n", m.c_str()); });
}

ImportSummary import_liggghts(const ImportOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw UsageError(why);
  const Stopwatch clock;
  const WarningSink warn = warnings_or_stderr(options.warn);
  const SceneHints hints = options.scene ? read_scene_hints(*options.scene) : SceneHints{};
  const bool si = options.units == DumpUnits::kSi;
  SiScale scale;
  if (si) {
    scale.diameter = *options.diameter;
    scale.gravity = options.gravity.value_or(kStandardGravity);
  }
  // --dt is in the dump's units (seconds for SI); a scene's [run] dt is reduced, as scenes are.
  const std::optional<double> dt =
      options.dt ? std::optional<double>(si ? *options.dt / scale.time() : *options.dt) : hints.dt;
  ClumpOptions clump_options = options.clumps;
  if (clump_options.spheres_per_clump == 0 && hints.aspect_ratio)
    clump_options.spheres_per_clump = hints.spheres_per_clump.value_or(0) > 0
                                          ? *hints.spheres_per_clump
                                          : geometry::default_sphere_count(*hints.aspect_ratio);

  const std::vector<fs::path> files = order_by_first_timestep(options.inputs);
  const bool write = !options.output.empty();
  std::future<std::vector<schema::InputFile>> hashes;  // hashed alongside the parsing
  if (write) hashes = std::async(std::launch::async, hash_inputs, options.inputs);

  // Without a trajectory to write, this thread's own work per frame is small (a sink's analysis,
  // FrameOrder): it parses frames too while it waits, beside one worker fewer.
  DumpPipeline source(files, warn, options.threads, write ? NextCaller::kWaits : NextCaller::kParses);
  DumpSlot* slot = source.next();
  if (!slot) throw DataError(files.front().string() + ": no complete frame in the dump file(s)");
  DumpFrame& frame = slot->frame;
  if (si) kinematics_to_reduced(frame, scale);  // forces and masses once the mass is known
  check_sphere_diameter(frame, clump_options, options);
  ClumpLayout layout = make_layout(frame, clump_options);
  std::vector<std::string> notes;
  const geometry::ClumpTemplate clump = choose_template(layout, frame, hints, notes);
  std::vector<std::string> mass_notes;
  schema::PhysicalScale physical;
  if (si) {
    scale.mass = si_sphere_mass(frame, clump_options, options, clump, mass_notes);
    if (scale.mass > 0) dynamics_to_reduced(frame, scale);
    physical = {scale.diameter, scale.time(), scale.mass};
  }
  schema::TrajectoryHeader header = make_header(layout, clump, frame, hints, dt, options, physical);
  for (auto& n : static_notes(layout, frame, header, dt, options, scale)) notes.push_back(std::move(n));
  for (auto& n : mass_notes) notes.push_back(std::move(n));
  header.provenance.command_line = options.command_line;
  header.provenance.notes = notes;
  if (!dt) warn("notice: no --dt (nor [run] dt in a scene file): time = step");

  ImportSummary summary;
  summary.bodies = layout.bodies();
  summary.spheres_per_clump = layout.spheres_per_body;
  summary.aspect_ratio = clump.aspect_ratio;
  summary.template_mass = clump.mass;
  summary.membership = layout.membership;
  summary.rigidity_tolerance = clump_options.rigidity_tolerance;
  summary.units = options.units;
  summary.scale = physical;
  for (const auto& w : header.walls) summary.walls.push_back(w.name);

  std::optional<AtomicOutput> output;
  std::optional<schema::TrajectoryWriter> writer;
  if (write) {
    output.emplace(options.output);
    schema::WriteOptions write_options = options.write;
    write_options.display_name = options.output.string();  // errors name the user's file
    writer.emplace(output->temporary_path(), header, write_options);
  }
  ClumpBuilder builder(std::move(layout), clump, clump_options);
  if (options.sink) options.sink->start(header);
  // Every frame after the first: parsed, converted and its bodies built on the workers.
  auto build = [&builder, &header](DumpSlot& s) {
    if (s.built.position.size() != 3 * header.bodies()) s.built.resize(header);
    try {
      builder.compute_bodies(s.frame, s.built, s.work);
    } catch (...) {
      s.job_error = std::current_exception();
    }
  };
  build(*slot);
  source.start([&build, si, scale](DumpSlot& s) {
    if (si) {
      kinematics_to_reduced(s.frame, scale);
      if (scale.mass > 0) dynamics_to_reduced(s.frame, scale);
    }
    build(s);
  }, options.fields);
  // The workers use build and builder: stopped before those die, also when an error (a full disk,
  // a bad frame) leaves this function while they run.
  struct StopWorkers {
    DumpPipeline& pipeline;
    ~StopWorkers() { pipeline.stop(); }
  } stop_workers{source};
  FrameCounts counts;
  {
    std::optional<AsyncAppender> appender;
    // The trajectory's compression on as many threads as parse the frames (they wait on each other).
    if (writer) appender.emplace(*writer, header, 2, source.threads());
    FrameOrder order(builder, writer ? &*writer : nullptr, appender ? &*appender : nullptr, options.sink,
                     write ? output->temporary_path() : fs::path(), dt, warn, counts);
    do {
      order.push(*slot);
      if (options.progress) options.progress(counts.frames_parsed, source.bytes());
    } while ((slot = source.next()));
    order.finish();
    if (appender) appender->drain();
  }
  summary.frames = counts.frames;
  summary.frames_parsed = counts.frames_parsed;
  summary.duplicates = counts.duplicates;
  summary.first_step = counts.first_step;
  summary.last_step = counts.last_step;
  summary.worst_rigidity = builder.worst_rigidity_deviation();
  summary.worst_omega_disagreement = builder.worst_omega_disagreement();
  summary.mass_column = builder.mass_column();
  summary.dropped = source.dropped();
  summary.text_bytes = source.bytes();
  summary.notes = final_notes(notes, summary);
  if (write) {
    schema::Provenance provenance = header.provenance;
    provenance.inputs = hashes.get();
    provenance.notes = summary.notes;
    writer->update_provenance(provenance);
    writer->close();
    output->commit();
    for (const auto& in : provenance.inputs) summary.file_bytes += in.bytes;
  }
  summary.seconds = clock.seconds();
  return summary;
}

}  // namespace rodflow::io
