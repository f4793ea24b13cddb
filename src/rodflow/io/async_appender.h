// AsyncAppender: appends trajectory frames on a background thread, so that parsing the next
// dump frame overlaps compressing and writing the previous one (the import's two big costs).
// With packers > 0 the compression itself runs on that many more threads, several frames at
// once (TrajectoryWriter::pack), and the writer thread only writes the packed rows in order: the
// file holds the same values (common/hdf5_chunk.h: compressed by libdeflate when built with it).
// Only the background thread touches the writer while frames are queued; drain() waits until
// it is idle, after which the caller may use the writer directly (reopen, update, close).
// An exception thrown by the writer is rethrown by the next push() or drain().
#pragma once
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "rodflow/schema/h5md_file.h"

namespace rodflow::io {

class AsyncAppender {
 public:
  // depth: frames that may wait in the queue (at least 2 per packer).
  AsyncAppender(schema::TrajectoryWriter& writer, const schema::TrajectoryHeader& header, std::size_t depth = 2,
                int packers = 0);
  ~AsyncAppender();  // stops the threads; frames still queued are discarded
  AsyncAppender(const AsyncAppender&) = delete;
  AsyncAppender& operator=(const AsyncAppender&) = delete;

  // Queues frame for appending and hands back in frame a recycled buffer of the same shape
  // (its contents are stale: the caller overwrites every value).
  void push(schema::Frame& frame);
  // Waits until every queued frame is written.
  void drain();

 private:
  struct Entry {
    schema::Frame frame;
    schema::PackedFrame packed;
    enum class State { kQueued, kPacking, kPacked } state = State::kQueued;
  };
  void run();
  void pack();
  void rethrow_locked();

  schema::TrajectoryWriter& writer_;
  std::size_t depth_;
  int packers_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Entry*> queue_;
  std::vector<std::unique_ptr<Entry>> entries_;
  std::vector<Entry*> spare_;
  bool busy_ = false;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> pack_threads_;
  std::thread thread_;  // last: started once the rest is built
};

}  // namespace rodflow::io
