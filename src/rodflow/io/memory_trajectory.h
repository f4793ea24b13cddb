// MemoryTrajectory: the import's header and frames kept in memory (a FrameSink), for
// `rodflow analyze` on LIGGGHTS dumps: the analysis needs every frame time before its first frame
// (the window), so the frames are held, as the numbers a trajectory file would store (about a
// third of the dump text: 13 doubles and 3 ints per body and frame). They are packed one after
// the other into large blocks asked for transparent huge pages: memory touched for the first
// time costs a page fault per page, dear on a virtual machine, and every frame is new memory.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "rodflow/io/frame_order.h"

namespace rodflow::io {

class MemoryTrajectory : public FrameSink {
 public:
  MemoryTrajectory();
  ~MemoryTrajectory() override;
  MemoryTrajectory(const MemoryTrajectory&) = delete;
  MemoryTrajectory& operator=(const MemoryTrajectory&) = delete;

  void start(const schema::TrajectoryHeader& header) override;
  void push(const schema::Frame& frame) override;
  void rewind(std::size_t keep) override;

  const schema::TrajectoryHeader& header() const { return header_; }
  std::size_t frames() const { return count_; }
  std::vector<double> times() const;
  // Calls fn with every frame in order (one buffer, refilled: valid during the call).
  void for_each(const std::function<void(const schema::Frame&)>& fn) const;

 private:
  struct Block;
  double* record(std::size_t k) const;

  schema::TrajectoryHeader header_;
  std::size_t record_values_ = 0;  // doubles per frame
  std::size_t per_block_ = 0;      // frames per block
  std::vector<std::unique_ptr<Block>> blocks_;
  std::size_t count_ = 0;
};

}  // namespace rodflow::io
