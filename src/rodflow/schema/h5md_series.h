// The time series of a trajectory file (part of the codec in h5md_file.h): each H5MD element is a
// group {step (T), time (T), value (T, ...)} growing one frame at a time; Series holds every open
// element of one file (clump data, box edges, walls, observables) in the layout of h5md_layout.h.
// Every element is sampled at every frame, so, as H5MD 1.1 asks for image and box/edges and
// allows for the others, the step and time of every element are hard links to those of
// /particles/clumps/position (the clock), written once per frame. Files of schema 1.0 have a
// copy per element: an element opened on such a file keeps writing its own.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/common/hdf5_io.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::schema {
struct PackedFrame;  // h5md_file.h
}

namespace rodflow::schema::h5md {

class TimeSeries {
 public:
  TimeSeries() = default;
  // Creates value (per-frame shape frame_dims, `unit` value_unit unless empty) in group, and
  // step and time (`unit` time_unit) or, with a clock (the absolute path of another element),
  // hard links to the clock's step and time.
  static TimeSeries create(const std::string& file, hid_t group, hid_t type, std::vector<hsize_t> frame_dims, int gzip,
                           const std::string& value_unit, const std::string& time_unit, const std::string& clock = "");
  // Opens an element; fails unless value's frames have the shape frame_dims (the buffers read()
  // fills are sized from the header, not from the file). Its step and time are written only when
  // they are its own, not the clock's.
  static TimeSeries open(const std::string& file, hid_t group, hid_t type, const std::vector<hsize_t>& frame_dims,
                         const std::string& clock = "");
  std::size_t frame_values() const { return value_.row_values(); }
  hsize_t extent() const { return value_.rows(); }
  // Fails unless step, time and value each hold at least `frames` frames.
  void require_frames(std::size_t frames) const;
  void write(hsize_t index, std::int64_t step, double time, const void* data);
  // The same with the value row packed already (hdf5::pack_row).
  void write_packed(hsize_t index, std::int64_t step, double time, const std::vector<unsigned char>& chunk);
  void read(hsize_t index, void* data) const { value_.read_row(index, data); }
  std::vector<double> read_times(std::size_t n) const { return time_.read_first<double>(n); }
  std::vector<std::int64_t> read_steps(std::size_t n) const { return step_.read_first<std::int64_t>(n); }

 private:
  hdf5::ExtendibleDataset step_, time_, value_;
  bool own_clock_ = true;
};

// All open time series of one file.
struct Series {
  TimeSeries edges, position, velocity, orientation, angular_velocity;
  std::optional<TimeSeries> image;
  std::vector<TimeSeries> wall_position, wall_velocity, wall_force;
  std::vector<TimeSeries> observables;

  // Writes frame index of every series; the compressed rows from packed when it holds them.
  void write(hsize_t index, const Frame& frame, std::vector<double>& edges_buffer, const PackedFrame* packed = nullptr);
  void read(hsize_t index, Frame& frame, std::vector<double>& edges_buffer) const;
  // Fails unless every series holds at least `frames` frames (a file whose frames_committed
  // counts frames some series lacks is damaged).
  void require_frames(std::size_t frames) const;
};

Series create_series(const std::string& file, hid_t file_id, const TrajectoryHeader& header, int gzip);
Series open_series(const std::string& file, hid_t file_id, const TrajectoryHeader& header);

}  // namespace rodflow::schema::h5md
