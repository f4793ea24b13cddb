// The LAMMPS `dump custom` export (lammps_export.h). Format reference: the LAMMPS manual,
// "dump" command (ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS xx yy zz / ATOMS columns...),
// with pp for a periodic axis and ff for a fixed one.
#include "rodflow/export/lammps_export.h"

#include <cstdio>

#include "rodflow/common/atomic_output.h"
#include "rodflow/export/sphere_layout.h"
#include "rodflow/export/stream_output.h"

namespace rodflow::exporting {
namespace {

// printf of one line into a string (the dump's numbers: 12 significant digits).
template <class... Args>
std::string line(const char* format, Args... args) {
  char buffer[1024];  // a row is at most 19 numbers of <= 20 characters
  const int n = std::snprintf(buffer, sizeof buffer, format, args...);
  return std::string(buffer, static_cast<std::size_t>(n < 0 ? 0 : n));
}

std::string frame_header(const schema::TrajectoryHeader& header, const schema::Frame& frame, std::size_t atoms,
                         const char* columns) {
  std::string s = line("ITEM: TIMESTEP\n%lld\nITEM: NUMBER OF ATOMS\n%zu\nITEM: BOX BOUNDS",
                       static_cast<long long>(frame.step), atoms);
  for (const auto b : header.boundary) s += b == schema::Boundary::kPeriodic ? " pp" : " ff";
  s += "\n";
  for (int a = 0; a < 3; ++a)
    s += line("%.12g %.12g\n", header.origin[a], header.origin[a] + frame.box_edges[a]);
  return s + "ITEM: ATOMS " + columns + "\n";
}

constexpr const char* kSphereColumns =
    "id mol type x y z vx vy vz quatw quati quatj quatk radius omegax omegay omegaz";
constexpr const char* kBodyColumns =
    "id mol type x y z vx vy vz quatw quati quatj quatk omegax omegay omegaz shapex shapey shapez";

std::string sphere_rows(const schema::Frame& f, const SphereTable& table, const SphereState& state,
                        const schema::TrajectoryHeader& header) {
  std::string s;
  for (std::size_t i = 0; i < table.spheres(); ++i) {
    const std::size_t b = table.body[i];
    const double* x = &state.position[3 * i];
    const double* v = &state.velocity[3 * i];
    const double* q = &f.orientation[4 * b];
    const double* w = &f.angular_velocity[3 * b];
    s += line("%zu %lld %d %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g\n",
              i + 1, static_cast<long long>(header.id[b]), table.species[i] + 1, x[0], x[1], x[2], v[0], v[1], v[2],
              q[0], q[1], q[2], q[3], table.radius[i], w[0], w[1], w[2]);
  }
  return s;
}

std::string body_rows(const schema::Frame& f, const schema::TrajectoryHeader& header) {
  std::string s;
  for (std::size_t b = 0; b < header.bodies(); ++b) {
    const auto& t = header.templates.at(static_cast<std::size_t>(header.species[b]));
    const double* x = &f.position[3 * b];
    const double* v = &f.velocity[3 * b];
    const double* q = &f.orientation[4 * b];
    const double* w = &f.angular_velocity[3 * b];
    const long long id = header.id[b];
    s += line("%lld %lld %d %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g "
              "%.12g\n",
              id, id, header.species[b] + 1, x[0], x[1], x[2], v[0], v[1], v[2], q[0], q[1], q[2], q[3], w[0], w[1],
              w[2], t.aspect_ratio * t.diameter, t.diameter, t.diameter);
  }
  return s;
}

}  // namespace

ExportSummary write_lammps_dump(const ExportJob& job) {
  const auto& header = job.reader.header();
  const bool spheres = job.layout == ExportLayout::kSpheres;
  const SphereTable table = spheres ? sphere_table(header) : SphereTable{};
  AtomicOutput out(job.output);
  StreamOutput stream(out);
  schema::Frame frame;
  SphereState state;
  for (std::size_t i : job.frames) {
    job.reader.read(i, frame);
    if (spheres) {
      place_spheres(table, frame, state);
      stream.text(frame_header(header, frame, table.spheres(), kSphereColumns));
      stream.text(sphere_rows(frame, table, state, header));
    } else {
      stream.text(frame_header(header, frame, header.bodies(), kBodyColumns));
      stream.text(body_rows(frame, header));
    }
  }
  stream.close();
  out.commit();
  return ExportSummary{ExportFormat::kLammps, job.layout, {job.output}, job.frames.size(), header.bodies(),
                       table.spheres()};
}

}  // namespace rodflow::exporting
