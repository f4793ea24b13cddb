// The import's frames kept in memory (memory_trajectory.h).
#include "rodflow/io/memory_trajectory.h"

namespace rodflow::io {

std::vector<double> MemoryTrajectory::times() const {
  std::vector<double> t;
  t.reserve(frames_.size());
  for (const auto& f : frames_) t.push_back(f.time);
  return t;
}

}  // namespace rodflow::io
