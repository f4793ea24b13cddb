// The import's frames kept in memory (memory_trajectory.h). A frame's record: step, time, box
// edges, then position, velocity, orientation, angular velocity, image (as doubles: int32 values
// are exact), the walls (position, velocity, force) and the observables.
#include "rodflow/io/memory_trajectory.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstring>
#include <new>

namespace rodflow::io {

namespace {
constexpr std::size_t kBlockBytes = std::size_t{64} << 20;
}

// One mapping of kBlockBytes (rounded up to one frame), huge pages asked for.
struct MemoryTrajectory::Block {
  explicit Block(std::size_t bytes) : size(bytes) {
    void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    madvise(p, size, MADV_HUGEPAGE);  // a hint: without it, ordinary pages
    data = static_cast<double*>(p);
  }
  ~Block() { munmap(data, size); }
  std::size_t size;
  double* data;
};

MemoryTrajectory::MemoryTrajectory() = default;
MemoryTrajectory::~MemoryTrajectory() = default;

void MemoryTrajectory::start(const schema::TrajectoryHeader& header) {
  header_ = header;
  const std::size_t n = header.bodies();
  record_values_ = 5 + 13 * n + (header.any_periodic() ? 3 * n : 0) + 9 * header.walls.size() + header.observables.size();
  per_block_ = std::max<std::size_t>(1, kBlockBytes / (record_values_ * sizeof(double)));
  blocks_.clear();
  count_ = 0;
}

double* MemoryTrajectory::record(std::size_t k) const {
  return blocks_[k / per_block_]->data + (k % per_block_) * record_values_;
}

void MemoryTrajectory::push(const schema::Frame& f) {
  if (count_ / per_block_ == blocks_.size())
    blocks_.push_back(std::make_unique<Block>(per_block_ * record_values_ * sizeof(double)));
  double* r = record(count_++);
  *r++ = static_cast<double>(f.step);
  *r++ = f.time;
  for (double e : f.box_edges) *r++ = e;
  for (const auto* v : {&f.position, &f.velocity, &f.orientation, &f.angular_velocity})
    r = std::copy(v->begin(), v->end(), r);
  for (std::int32_t i : f.image) *r++ = static_cast<double>(i);
  for (const auto& w : f.walls)
    for (const auto* a : {&w.position, &w.velocity, &w.force}) r = std::copy(a->begin(), a->end(), r);
  std::copy(f.observables.begin(), f.observables.end(), r);
}

void MemoryTrajectory::rewind(std::size_t keep) { count_ = std::min(count_, keep); }

std::vector<double> MemoryTrajectory::times() const {
  std::vector<double> t(count_);
  for (std::size_t k = 0; k < count_; ++k) t[k] = record(k)[1];
  return t;
}

void MemoryTrajectory::for_each(const std::function<void(const schema::Frame&)>& fn) const {
  schema::Frame f;
  f.resize(header_);
  for (std::size_t k = 0; k < count_; ++k) {
    const double* r = record(k);
    f.step = static_cast<std::int64_t>(*r++);
    f.time = *r++;
    for (double& e : f.box_edges) e = *r++;
    for (auto* v : {&f.position, &f.velocity, &f.orientation, &f.angular_velocity}) {
      std::copy(r, r + v->size(), v->begin());
      r += v->size();
    }
    for (std::int32_t& i : f.image) i = static_cast<std::int32_t>(*r++);
    for (auto& w : f.walls)
      for (auto* a : {&w.position, &w.velocity, &w.force}) {
        std::copy(r, r + 3, a->begin());
        r += 3;
      }
    std::copy(r, r + f.observables.size(), f.observables.begin());
    fn(f);
  }
}

}  // namespace rodflow::io
