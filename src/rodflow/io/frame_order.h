// FrameOrder: the import's frames into the trajectory in timestep order (io/liggghts_import.h).
// Holds one frame back so that a repeated timestep can replace it (the later is kept, with a
// warning); a timestep going back replaces the frames written from that timestep on (the output
// is reopened there, the sink rewound). A frame is finished (ClumpBuilder::finish, in order) only
// when it is kept, and its job's error is raised only then, as a serial import would.
#pragma once
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/io/async_appender.h"
#include "rodflow/io/clump_builder.h"
#include "rodflow/io/dump_pipeline.h"
#include "rodflow/schema/h5md_file.h"

namespace rodflow::io {

// Receives the import's frames in memory (`rodflow analyze` on dumps), beside or instead of the file.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void start(const schema::TrajectoryHeader& header) = 0;  // before the first frame
  virtual void push(const schema::Frame& frame) = 0;
  virtual void rewind(std::size_t keep) = 0;  // drops the frames from index keep on
};

// A FrameSink handing the frames to functions as they come (`rodflow analyze` on dumps, analysing
// while the rest is read); it records a rewind (frames it handed out were replaced) and stops
// handing frames out from then on.
class CallbackSink : public FrameSink {
 public:
  std::function<void(const schema::TrajectoryHeader&)> on_start;
  std::function<void(const schema::Frame&)> on_frame;
  bool rewound = false;
  std::size_t frames = 0;
  std::int64_t last_step = 0;

  void start(const schema::TrajectoryHeader& header) override {
    if (on_start) on_start(header);
  }
  void push(const schema::Frame& frame) override {
    ++frames;
    last_step = frame.step;
    if (on_frame && !rewound) on_frame(frame);
  }
  void rewind(std::size_t) override { rewound = true; }
};

// What FrameOrder counts, for the import's summary.
struct FrameCounts {
  std::size_t frames = 0;         // kept
  std::size_t frames_parsed = 0;  // taken
  std::size_t duplicates = 0;     // replaced by a later frame
  std::int64_t first_step = 0, last_step = 0;
};

class FrameOrder {
 public:
  // writer (null: none) is fed through appender, on its thread; sink (null: none) directly.
  FrameOrder(ClumpBuilder& builder, schema::TrajectoryWriter* writer, AsyncAppender* appender, FrameSink* sink,
             std::filesystem::path path, std::optional<double> dt, const WarningSink& warn, FrameCounts& counts);

  // Takes the next frame (its built data is swapped out of the slot); the previous one is kept
  // unless this one repeats its timestep.
  void push(DumpSlot& slot);
  void finish();

 private:
  struct Pending {
    std::int64_t step = 0;
    std::string file;
    std::int64_t line = 0;
    schema::Frame built;
    ClumpBuilder::FrameWork work;
    std::exception_ptr error;
  };
  void rewind(const DumpFrame& f);
  void emit();

  ClumpBuilder& builder_;
  schema::TrajectoryWriter* writer_;
  AsyncAppender* appender_;
  FrameSink* sink_;
  std::filesystem::path path_;
  std::optional<double> dt_;
  const WarningSink& warn_;
  FrameCounts& counts_;
  std::vector<std::int64_t> steps_;  // of the frames kept
  Pending pending_;
  bool has_pending_ = false;
};

}  // namespace rodflow::io
