// The dump frames read on several threads, handed out in order (dump_pipeline.h).
#include "rodflow/io/dump_pipeline.h"

#include <algorithm>
#include <utility>

namespace rodflow::io {

int worker_threads(int threads) {
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

namespace {

// Parses a slot's rows and runs the job on it (none for the frames next() parses itself).
void process(DumpSlot& slot, const DumpPipeline::Job* job, DumpFields fields) {
  try {
    slot.truncated = parse_rows(slot.rows, slot.frame, fields);
    if (slot.truncated.empty() && job && *job) (*job)(slot);
  } catch (...) {
    slot.error = std::current_exception();
  }
}

}  // namespace

DumpPipeline::DumpPipeline(std::vector<std::filesystem::path> files, WarningSink warn, int threads, NextCaller caller)
    : files_(std::move(files)),
      warn_(std::move(warn)),
      threads_(threads > 0 || caller == NextCaller::kWaits ? worker_threads(threads)
                                                           : std::max(1, worker_threads(0) - 1)),
      caller_(caller) {
  // Enough frames in flight for every worker to have one while the reader fills the next ones.
  const std::size_t depth = 2 * static_cast<std::size_t>(threads_) + 3;
  for (std::size_t i = 0; i < depth; ++i) {
    slots_.push_back(std::make_unique<DumpSlot>());
    free_.push_back(slots_.back().get());
  }
  for (int i = 0; i < threads_; ++i) workers_.emplace_back([this] { work(); });
  reader_ = std::thread([this] { read_files(); });
}

DumpPipeline::~DumpPipeline() { stop(); }

void DumpPipeline::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  for_workers_.notify_all(), for_reader_.notify_all(), for_consumer_.notify_all();
  if (reader_.joinable()) reader_.join();
  for (auto& w : workers_)
    if (w.joinable()) w.join();
}

void DumpPipeline::start(Job job, DumpFields fields) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = std::move(job);
    fields_ = fields;
    started_ = true;
  }
  for_workers_.notify_all();
}

DumpSlot* DumpPipeline::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  for_reader_.wait(lock, [&] { return stopping_ || !free_.empty(); });
  if (stopping_) return nullptr;
  DumpSlot* slot = free_.back();
  free_.pop_back();
  slot->warnings.clear();
  slot->dropped = 0;
  slot->error = nullptr;
  slot->job_error = nullptr;
  slot->truncated.clear();
  slot->end = false;
  return slot;
}

void DumpPipeline::publish(DumpSlot* slot) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    slot->state = slot->end || slot->error ? DumpSlot::State::kDone : DumpSlot::State::kRead;
    order_.push_back(slot);
  }
  for_workers_.notify_one(), for_consumer_.notify_one();
}

void DumpPipeline::read_files() {
  std::vector<std::string> pending;  // warnings not attached to a frame yet
  std::size_t dropped = 0;           // likewise, frames dropped
  std::uint64_t bytes_done = 0;      // of the files read to the end
  DumpSlot* slot = nullptr;
  auto attach = [&](DumpSlot* s, std::uint64_t bytes) {
    s->warnings.swap(pending);
    pending.clear();
    s->dropped = std::exchange(dropped, 0);
    s->bytes = bytes;
  };
  try {
    for (const auto& path : files_) {
      DumpReader reader(path, [&pending](const std::string& m) { pending.push_back(m); });
      std::size_t seen_dropped = 0;
      for (;;) {
        if (!slot && !(slot = acquire())) return;  // stopping
        const bool got = reader.next_rows(slot->frame, slot->rows);
        dropped += reader.frames_dropped() - seen_dropped;
        seen_dropped = reader.frames_dropped();
        if (!got) break;
        attach(slot, bytes_done + reader.bytes());
        publish(std::exchange(slot, nullptr));
      }
      bytes_done += reader.bytes();
    }
    if (!slot && !(slot = acquire())) return;
    slot->end = true;
  } catch (...) {
    if (!slot && !(slot = acquire())) return;
    slot->error = std::current_exception();
  }
  attach(slot, bytes_done);
  publish(slot);
}

DumpSlot* DumpPipeline::waiting_frame() const {
  for (DumpSlot* s : order_)
    if (s->state == DumpSlot::State::kRead) return s;
  return nullptr;
}

void DumpPipeline::parse_unlocked(DumpSlot& slot, std::unique_lock<std::mutex>& lock, const Job* job,
                                  DumpFields fields) {
  slot.state = DumpSlot::State::kWorking;
  lock.unlock();
  process(slot, job, fields);
  lock.lock();
  slot.state = DumpSlot::State::kDone;
}

void DumpPipeline::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    DumpSlot* slot = nullptr;
    for_workers_.wait(lock, [&] { return stopping_ || (started_ && (slot = waiting_frame())); });
    if (stopping_) return;
    parse_unlocked(*slot, lock, &job_, fields_);
    for_consumer_.notify_one();
  }
}

DumpSlot* DumpPipeline::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  auto release = [&](DumpSlot* s) {
    s->state = DumpSlot::State::kFree;
    free_.push_back(s);
    for_reader_.notify_one();
  };
  if (held_) release(std::exchange(held_, nullptr));
  auto front_ready = [&] {
    if (order_.empty()) return false;
    const DumpSlot::State s = order_.front()->state;
    return s == DumpSlot::State::kDone || (!started_ && s == DumpSlot::State::kRead);
  };
  for (;;) {
    while (!front_ready()) {
      DumpSlot* own = caller_ == NextCaller::kParses && started_ ? waiting_frame() : nullptr;
      if (own)
        parse_unlocked(*own, lock, &job_, fields_);  // as a worker would
      else
        for_consumer_.wait(lock);
    }
    DumpSlot* slot = order_.front();
    order_.pop_front();
    if (slot->state == DumpSlot::State::kRead) parse_unlocked(*slot, lock, nullptr, DumpFields::kAll);  // before start()
    lock.unlock();
    for (const auto& w : slot->warnings)
      if (warn_) warn_(w);
    dropped_ += slot->dropped;
    bytes_ = slot->bytes;
    lock.lock();
    if (slot->error) {
      const std::exception_ptr error = slot->error;
      order_.push_front(slot);  // stays: a later next() throws again
      slot->warnings.clear();
      slot->dropped = 0;
      std::rethrow_exception(error);
    }
    if (slot->end) {
      order_.push_front(slot);  // a later next() ends again
      slot->warnings.clear();
      slot->dropped = 0;
      return nullptr;
    }
    if (!slot->truncated.empty()) {
      ++dropped_;
      const std::string warning = slot->truncated;
      release(slot);
      lock.unlock();
      if (warn_) warn_(warning);
      lock.lock();
      continue;
    }
    held_ = slot;
    return slot;
  }
}

}  // namespace rodflow::io
