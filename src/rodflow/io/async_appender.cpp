#include "rodflow/io/async_appender.h"

#include <algorithm>
#include <utility>

namespace rodflow::io {

AsyncAppender::AsyncAppender(schema::TrajectoryWriter& writer, const schema::TrajectoryHeader& header, std::size_t depth)
    : writer_(writer), depth_(std::max<std::size_t>(depth, 1)) {
  spare_.resize(depth_ + 1);
  for (auto& f : spare_) f.resize(header);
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
}

void AsyncAppender::rethrow_locked() {
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void AsyncAppender::push(schema::Frame& frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || (queue_.size() < depth_ && !spare_.empty()); });
  rethrow_locked();
  queue_.push_back(std::move(frame));
  frame = std::move(spare_.back());
  spare_.pop_back();
  lock.unlock();
  changed_.notify_all();
}

void AsyncAppender::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || (queue_.empty() && !busy_); });
  rethrow_locked();
}

void AsyncAppender::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    schema::Frame frame = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr error;
    try {
      writer_.append(frame);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (error) {
      error_ = error;
      queue_.clear();
    }
    spare_.push_back(std::move(frame));
    changed_.notify_all();
  }
}

}  // namespace rodflow::io
