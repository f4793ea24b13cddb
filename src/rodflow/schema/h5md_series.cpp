// Time series of a trajectory file (h5md_series.h): chunked extendible step/time/value datasets,
// created and opened in the layout of h5md_layout.h, written and read one frame at a time.
#include "rodflow/schema/h5md_series.h"

#include "rodflow/schema/h5md_header.h"
#include "rodflow/schema/h5md_layout.h"
#include "rodflow/schema/reduced_units.h"

namespace rodflow::schema::h5md {

using hdf5::Handle;

namespace {
const std::string kClock = std::string(kClumps) + "/" + kPosition;  // the element whose step/time all share
}  // namespace

TimeSeries TimeSeries::create(const std::string& file, hid_t group, hid_t type, std::vector<hsize_t> frame_dims,
                              int gzip, const std::string& value_unit, const std::string& time_unit,
                              const std::string& clock) {
  TimeSeries ts;
  if (clock.empty()) {
    ts.step_ = hdf5::ExtendibleDataset::create(file, group, kStep, H5T_NATIVE_INT64, {}, 0);
    ts.time_ = hdf5::ExtendibleDataset::create(file, group, kTime, H5T_NATIVE_DOUBLE, {}, 0);
    write_dataset_unit(file, group, kTime, time_unit);
  } else {
    hdf5::hard_link(file, group, clock + "/" + kStep, kStep);
    hdf5::hard_link(file, group, clock + "/" + kTime, kTime);
    ts.own_clock_ = false;
  }
  ts.value_ = hdf5::ExtendibleDataset::create(file, group, kValue, type, std::move(frame_dims), gzip);
  write_dataset_unit(file, group, kValue, value_unit);
  return ts;
}

namespace {
std::string shape_text(const std::vector<hsize_t>& dims) {
  std::string out = "(T";
  for (hsize_t d : dims) out += ", " + std::to_string(d);
  return out + ")";
}
}  // namespace

TimeSeries TimeSeries::open(const std::string& file, hid_t group, hid_t type, const std::vector<hsize_t>& frame_dims,
                            const std::string& clock) {
  TimeSeries ts;
  ts.own_clock_ = clock.empty() || !hdf5::same_object(group, kStep, clock + "/" + kStep) ||
                  !hdf5::same_object(group, kTime, clock + "/" + kTime);
  if (ts.own_clock_) {
    ts.step_ = hdf5::ExtendibleDataset::open(file, group, kStep, H5T_NATIVE_INT64);
    ts.time_ = hdf5::ExtendibleDataset::open(file, group, kTime, H5T_NATIVE_DOUBLE);
  }
  ts.value_ = hdf5::ExtendibleDataset::open(file, group, kValue, type);
  if (ts.own_clock_)
    for (const auto* d : {&ts.step_, &ts.time_})
      if (!d->row_dims().empty())
        hdf5::fail(file, d->name() + " has shape " + shape_text(d->row_dims()) + ", expected (T)");
  if (ts.value_.row_dims() != frame_dims)
    hdf5::fail(file, ts.value_.name() + " has shape " + shape_text(ts.value_.row_dims()) + ", expected " +
                         shape_text(frame_dims));
  return ts;
}

void TimeSeries::require_frames(std::size_t frames) const {
  for (const auto* d : {&step_, &time_, &value_})
    if ((d == &value_ || own_clock_) && d->rows() < frames)
      hdf5::fail(d->file(), d->name() + " holds " + std::to_string(d->rows()) + " frames; frames_committed is " +
                                  std::to_string(frames));
}

void TimeSeries::write(hsize_t index, std::int64_t step, double time, const void* data) {
  if (own_clock_) {
    step_.write_row(index, &step);
    time_.write_row(index, &time);
  }
  value_.write_row(index, data);
}

void TimeSeries::write_packed(hsize_t index, std::int64_t step, double time, const std::vector<unsigned char>& chunk) {
  if (own_clock_) {
    step_.write_row(index, &step);
    time_.write_row(index, &time);
  }
  value_.write_packed_row(index, chunk);
}

void Series::write(hsize_t k, const Frame& f, std::vector<double>& edges_buffer, const PackedFrame* packed) {
  for (int i = 0; i < 3; ++i) edges_buffer[4 * i] = f.box_edges[i];
  edges.write(k, f.step, f.time, edges_buffer.data());
  std::size_t row = 0;
  auto put = [&](TimeSeries& ts, const void* data) {
    if (packed && packed->packed)
      ts.write_packed(k, f.step, f.time, packed->rows[row++]);
    else
      ts.write(k, f.step, f.time, data);
  };
  put(position, f.position.data());
  put(velocity, f.velocity.data());
  put(orientation, f.orientation.data());
  put(angular_velocity, f.angular_velocity.data());
  if (image) put(*image, f.image.data());
  for (std::size_t w = 0; w < f.walls.size(); ++w) {
    wall_position[w].write(k, f.step, f.time, f.walls[w].position.data());
    wall_velocity[w].write(k, f.step, f.time, f.walls[w].velocity.data());
    wall_force[w].write(k, f.step, f.time, f.walls[w].force.data());
  }
  for (std::size_t o = 0; o < f.observables.size(); ++o) observables[o].write(k, f.step, f.time, &f.observables[o]);
}

void Series::read(hsize_t i, Frame& f, std::vector<double>& edges_buffer) const {
  edges.read(i, edges_buffer.data());
  for (int a = 0; a < 3; ++a) f.box_edges[a] = edges_buffer[4 * a];
  position.read(i, f.position.data());
  velocity.read(i, f.velocity.data());
  orientation.read(i, f.orientation.data());
  angular_velocity.read(i, f.angular_velocity.data());
  if (image) image->read(i, f.image.data());
  for (std::size_t w = 0; w < f.walls.size(); ++w) {
    wall_position[w].read(i, f.walls[w].position.data());
    wall_velocity[w].read(i, f.walls[w].velocity.data());
    wall_force[w].read(i, f.walls[w].force.data());
  }
  for (std::size_t o = 0; o < f.observables.size(); ++o) observables[o].read(i, &f.observables[o]);
}

Series create_series(const std::string& file, hid_t file_id, const TrajectoryHeader& h, int gzip) {
  Series s;
  const hsize_t n = h.bodies();
  const std::string time_unit = h.time_is_step ? units::kNone : units::kTime;
  Handle clumps = hdf5::open_group(file, file_id, kClumps);
  auto element = [&](const char* name, hid_t type, hsize_t k, const char* unit, const std::string& clock) {
    Handle g = hdf5::create_group(file, clumps.get(), name);
    return TimeSeries::create(file, g.get(), type, {n, k}, gzip, unit, time_unit, clock);
  };
  s.position = element(kPosition, H5T_NATIVE_DOUBLE, 3, units::kLength, "");
  s.velocity = element(kVelocity, H5T_NATIVE_DOUBLE, 3, units::kVelocity, kClock);
  s.orientation = element(kOrientation, H5T_NATIVE_DOUBLE, 4, units::kNone, kClock);
  s.angular_velocity = element(kAngularVelocity, H5T_NATIVE_DOUBLE, 3, units::kAngularVelocity, kClock);
  if (h.any_periodic()) s.image = element(kImage, H5T_NATIVE_INT32, 3, units::kNone, kClock);
  {
    Handle edges = hdf5::create_group(file, clumps.get(), kBoxEdges);
    s.edges = TimeSeries::create(file, edges.get(), H5T_NATIVE_DOUBLE, {3, 3}, 0, units::kLength, time_unit, kClock);
  }
  for (const auto& w : h.walls) {
    Handle g = hdf5::open_group(file, file_id, std::string(kWalls) + "/" + w.name);
    Handle p = hdf5::create_group(file, g.get(), kPosition), v = hdf5::create_group(file, g.get(), kVelocity),
           f = hdf5::create_group(file, g.get(), kForce);
    s.wall_position.push_back(
        TimeSeries::create(file, p.get(), H5T_NATIVE_DOUBLE, {3}, 0, units::kLength, time_unit, kClock));
    s.wall_velocity.push_back(
        TimeSeries::create(file, v.get(), H5T_NATIVE_DOUBLE, {3}, 0, units::kVelocity, time_unit, kClock));
    s.wall_force.push_back(
        TimeSeries::create(file, f.get(), H5T_NATIVE_DOUBLE, {3}, 0, units::kForce, time_unit, kClock));
  }
  for (const auto& name : h.observables) {
    Handle g = hdf5::create_group(file, file_id, std::string(kObservables) + "/" + name);
    s.observables.push_back(
        TimeSeries::create(file, g.get(), H5T_NATIVE_DOUBLE, {}, 0, units::observable_unit(name), time_unit, kClock));
  }
  return s;
}

Series open_series(const std::string& file, hid_t file_id, const TrajectoryHeader& h) {
  Series s;
  const hsize_t n = h.bodies();
  Handle clumps = hdf5::open_group(file, file_id, kClumps);
  Handle edges = hdf5::open_group(file, clumps.get(), kBoxEdges);
  s.edges = TimeSeries::open(file, edges.get(), H5T_NATIVE_DOUBLE, {3, 3}, kClock);
  auto element = [&](const char* name, hid_t type, hsize_t k, const std::string& clock) {
    Handle g = hdf5::open_group(file, clumps.get(), name);
    return TimeSeries::open(file, g.get(), type, {n, k}, clock);
  };
  s.position = element(kPosition, H5T_NATIVE_DOUBLE, 3, "");
  s.velocity = element(kVelocity, H5T_NATIVE_DOUBLE, 3, kClock);
  s.orientation = element(kOrientation, H5T_NATIVE_DOUBLE, 4, kClock);
  s.angular_velocity = element(kAngularVelocity, H5T_NATIVE_DOUBLE, 3, kClock);
  if (h.any_periodic()) s.image = element(kImage, H5T_NATIVE_INT32, 3, kClock);
  for (const auto& w : h.walls) {
    Handle g = hdf5::open_group(file, file_id, std::string(kWalls) + "/" + w.name);
    Handle p = hdf5::open_group(file, g.get(), kPosition), v = hdf5::open_group(file, g.get(), kVelocity),
           f = hdf5::open_group(file, g.get(), kForce);
    s.wall_position.push_back(TimeSeries::open(file, p.get(), H5T_NATIVE_DOUBLE, {3}, kClock));
    s.wall_velocity.push_back(TimeSeries::open(file, v.get(), H5T_NATIVE_DOUBLE, {3}, kClock));
    s.wall_force.push_back(TimeSeries::open(file, f.get(), H5T_NATIVE_DOUBLE, {3}, kClock));
  }
  for (const auto& name : h.observables) {
    Handle g = hdf5::open_group(file, file_id, std::string(kObservables) + "/" + name);
    s.observables.push_back(TimeSeries::open(file, g.get(), H5T_NATIVE_DOUBLE, {}, kClock));
  }
  return s;
}

void Series::require_frames(std::size_t frames) const {
  for (const auto* t : {&edges, &position, &velocity, &orientation, &angular_velocity}) t->require_frames(frames);
  if (image) image->require_frames(frames);
  for (const auto* list : {&wall_position, &wall_velocity, &wall_force, &observables})
    for (const auto& t : *list) t.require_frames(frames);
}

}  // namespace rodflow::schema::h5md
