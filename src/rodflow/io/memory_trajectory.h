// MemoryTrajectory: the import's header and frames kept in memory (a FrameSink), for
// `rodflow analyze` on LIGGGHTS dumps: the analysis needs every frame time before its first frame
// (the window), so the frames are held, as the numbers a trajectory file would store (about a
// third of the dump text: 13 doubles and 3 ints per body and frame).
#pragma once
#include <vector>

#include "rodflow/io/frame_order.h"

namespace rodflow::io {

class MemoryTrajectory : public FrameSink {
 public:
  void start(const schema::TrajectoryHeader& header) override { header_ = header; }
  void push(const schema::Frame& frame) override { frames_.push_back(frame); }
  void rewind(std::size_t keep) override { frames_.resize(keep); }

  const schema::TrajectoryHeader& header() const { return header_; }
  schema::TrajectoryHeader& header() { return header_; }
  const std::vector<schema::Frame>& frames() const { return frames_; }
  std::vector<double> times() const;

 private:
  schema::TrajectoryHeader header_;
  std::vector<schema::Frame> frames_;
};

}  // namespace rodflow::io
