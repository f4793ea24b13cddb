// DumpPipeline: the frames of dump files read on several threads and handed out in file order
// (the import's reading, io/liggghts_import.h).
//
// - One reader thread goes through the files in turn (decompressing them), parses each frame's
//   header and takes its rows as text (DumpReader::next_rows): the sequential part of a dump.
// - A pool of workers parses the rows into numbers (parse_rows) and runs the caller's per-frame
//   job (unit conversion, ClumpBuilder::compute_bodies), several frames at once.
// - next() hands the frames out in reading order, with what reading them produced (warnings,
//   truncated frames dropped, the first error) shown or thrown at the point where a serial read
//   would have shown or thrown it, so that the caller sees the same as from DumpReader::next.
//   The job's own failure is kept in the slot (job_error) for the caller to raise when it uses
//   the frame (the import does not build frames that a repeated timestep replaces).
// Frames before start() are parsed by next() itself, without the job (the import's first frame,
// from which the clump layout is made). With NextCaller::kParses, next() also parses (and runs
// the job on) a frame the workers have not taken yet whenever the frame it needs is not done,
// instead of waiting: for a caller whose own work per frame is less than a worker's (the
// analysis of dumps), so that one worker fewer keeps the cores busy with fewer threads to switch
// between. At most depth frames are in flight (their text and numbers are the memory used).
// Whatever the thread count, next() returns the same frames.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rodflow/io/clump_builder.h"
#include "rodflow/io/dump_reader.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::io {

struct DumpSlot {
  DumpFrame frame;
  FrameRows rows;
  // What the job makes of the frame (the import: its bodies, and what ClumpBuilder::finish needs).
  schema::Frame built;
  ClumpBuilder::FrameWork work;
  std::exception_ptr job_error;

  // Filled by the pipeline.
  std::vector<std::string> warnings;  // from reading up to this frame, shown before it
  std::size_t dropped = 0;            // frames dropped in the header while reading up to it
  std::uint64_t bytes = 0;            // dump text read up to the end of this frame, every file
  std::exception_ptr error;           // reading or parsing failed here
  std::string truncated;              // parse_rows's warning: the frame is cut off
  bool end = false;                   // no frame: the files are done
  enum class State { kFree, kRead, kWorking, kDone } state = State::kFree;
};

// What next() does while the frame it hands out next is not parsed yet.
enum class NextCaller {
  kWaits,   // waits for the workers
  kParses,  // parses a frame that no worker has taken yet, if there is one
};

class DumpPipeline {
 public:
  using Job = std::function<void(DumpSlot&)>;

  // threads: workers (0: the machine's cores, one fewer with NextCaller::kParses, at least one).
  // Reading starts at once.
  DumpPipeline(std::vector<std::filesystem::path> files, WarningSink warn, int threads = 0,
               NextCaller caller = NextCaller::kWaits);
  ~DumpPipeline();  // stop()
  // Stops the threads and waits for them (a job running finishes first); frames in flight are
  // discarded. A caller whose job uses objects that die before the pipeline calls it before they
  // do (when an exception leaves the caller, the workers may still be running the job).
  DumpPipeline(const DumpPipeline&) = delete;
  DumpPipeline& operator=(const DumpPipeline&) = delete;

  // From now on the workers parse the columns `fields` names and run job on each frame they parse
  // (not on those next() handed out).
  void start(Job job, DumpFields fields = DumpFields::kAll);
  void stop();
  // The next complete frame in reading order, or nullptr at the end; valid until the next call.
  // Shows the warnings of reading up to it, drops truncated frames (warned), throws the first
  // reading or parsing error (DataError "FILE:LINE: ...").
  DumpSlot* next();

  std::uint64_t bytes() const { return bytes_; }     // dump text of the frames handed out so far
  std::size_t dropped() const { return dropped_; }   // truncated frames dropped so far
  int threads() const { return threads_; }  // workers

 private:
  void read_files();
  void work();
  DumpSlot* acquire();               // reader: a free slot (waits)
  void publish(DumpSlot* slot);      // reader: hands a slot to the workers
  DumpSlot* waiting_frame() const;   // a published frame no worker has taken, or nullptr (locked)
  // Parses slot (and runs job on it) with the lock released, marked working meanwhile, then done.
  void parse_unlocked(DumpSlot& slot, std::unique_lock<std::mutex>& lock, const Job* job, DumpFields fields);

  std::vector<std::filesystem::path> files_;
  WarningSink warn_;
  int threads_ = 1;
  NextCaller caller_ = NextCaller::kWaits;
  std::vector<std::unique_ptr<DumpSlot>> slots_;
  std::mutex mutex_;
  std::condition_variable for_workers_;   // a frame to parse, start(), stopping
  std::condition_variable for_reader_;    // a free slot, stopping
  std::condition_variable for_consumer_;  // the next frame in order is done
  std::deque<DumpSlot*> order_;  // published, in reading order
  std::vector<DumpSlot*> free_;
  DumpSlot* held_ = nullptr;     // handed out by next(), freed at the next call
  Job job_;
  DumpFields fields_ = DumpFields::kAll;
  bool started_ = false;
  bool stopping_ = false;
  std::uint64_t bytes_ = 0;
  std::size_t dropped_ = 0;
  std::vector<std::thread> workers_;
  std::thread reader_;  // last: started once the rest is built
};

// The number of worker threads for `threads` (0: the machine's cores, at least 1).
int worker_threads(int threads);

}  // namespace rodflow::io
