// Frames appended on background threads (async_appender.h).
#include "rodflow/io/async_appender.h"

#include <algorithm>
#include <utility>

namespace rodflow::io {

AsyncAppender::AsyncAppender(schema::TrajectoryWriter& writer, const schema::TrajectoryHeader& header, std::size_t depth,
                             int packers)
    : writer_(writer), packers_(writer.gzip_level() > 0 ? std::max(packers, 0) : 0) {
  depth_ = std::max<std::size_t>({depth, 1, 2 * static_cast<std::size_t>(packers_)});
  for (std::size_t i = 0; i < depth_ + 1; ++i) {
    entries_.push_back(std::make_unique<Entry>());
    entries_.back()->frame.resize(header);
    spare_.push_back(entries_.back().get());
  }
  for (int i = 0; i < packers_; ++i) pack_threads_.emplace_back([this] { pack(); });
  thread_ = std::thread([this] { run(); });
}

AsyncAppender::~AsyncAppender() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  thread_.join();
  for (auto& t : pack_threads_) t.join();
}

void AsyncAppender::rethrow_locked() {
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void AsyncAppender::push(schema::Frame& frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || (queue_.size() < depth_ && !spare_.empty()); });
  rethrow_locked();
  Entry* e = spare_.back();
  spare_.pop_back();
  std::swap(e->frame, frame);
  e->packed.packed = false;
  e->state = packers_ > 0 ? Entry::State::kQueued : Entry::State::kPacked;
  queue_.push_back(e);
  lock.unlock();
  changed_.notify_all();
}

void AsyncAppender::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || (queue_.empty() && !busy_); });
  rethrow_locked();
}

// A packer: compresses the next queued frame (several packers: several frames at once).
void AsyncAppender::pack() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    Entry* e = nullptr;
    changed_.wait(lock, [&] {
      if (stopping_) return true;
      for (Entry* q : queue_)
        if (q->state == Entry::State::kQueued) {
          e = q;
          return true;
        }
      return false;
    });
    if (stopping_) return;
    e->state = Entry::State::kPacking;
    const int gzip = writer_.gzip_level();  // 0 once reopened (a rewind): append compresses
    lock.unlock();
    try {
      schema::TrajectoryWriter::pack(e->frame, gzip, e->packed);
    } catch (...) {
      e->packed.packed = false;  // append compresses it and reports what fails
    }
    lock.lock();
    e->state = Entry::State::kPacked;
    changed_.notify_all();
  }
}

void AsyncAppender::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || (!queue_.empty() && queue_.front()->state == Entry::State::kPacked); });
    if (stopping_) return;
    Entry* e = queue_.front();
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr error;
    try {
      writer_.append(e->frame, e->packed);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (error) {
      error_ = error;
      for (Entry* q : queue_)
        if (q->state != Entry::State::kPacking) spare_.push_back(q);  // a packer still holds the others
      queue_.clear();
    }
    spare_.push_back(e);
    changed_.notify_all();
  }
}

}  // namespace rodflow::io
