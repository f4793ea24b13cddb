// The import's frames into the trajectory in timestep order (frame_order.h).
#include "rodflow/io/frame_order.h"

#include <algorithm>
#include <utility>

namespace rodflow::io {

FrameOrder::FrameOrder(ClumpBuilder& builder, schema::TrajectoryWriter* writer, AsyncAppender* appender,
                       FrameSink* sink, std::filesystem::path path, std::optional<double> dt, const WarningSink& warn,
                       FrameCounts& counts)
    : builder_(builder), writer_(writer), appender_(appender), sink_(sink), path_(std::move(path)), dt_(dt),
      warn_(warn), counts_(counts) {}

void FrameOrder::push(DumpSlot& slot) {
  const DumpFrame& f = slot.frame;
  ++counts_.frames_parsed;
  if (has_pending_) {
    if (f.step == pending_.step) {
      ++counts_.duplicates;
      if (warn_)
        warn_(f.file + ":" + std::to_string(f.line) + ": warning: timestep " + std::to_string(f.step) +
              " repeats the frame at " + pending_.file + ":" + std::to_string(pending_.line) + ": keeping the later");
    } else if (f.step < pending_.step) {
      rewind(f);
    } else {
      emit();
    }
  }
  pending_.step = f.step;
  pending_.file = f.file;
  pending_.line = f.line;
  std::swap(pending_.built, slot.built);
  std::swap(pending_.work, slot.work);
  pending_.error = slot.job_error;
  has_pending_ = true;
}

void FrameOrder::finish() {
  if (has_pending_) emit();
  has_pending_ = false;
}

// The timestep went back (a restarted run appending to its dump, or files overlapping in
// time): the later frames win, so the frames written from f.step on are dropped and the
// trajectory is reopened after the last earlier frame.
void FrameOrder::rewind(const DumpFrame& f) {
  const auto keep = static_cast<std::size_t>(std::lower_bound(steps_.begin(), steps_.end(), f.step) - steps_.begin());
  const std::size_t replaced = steps_.size() - keep + 1;  // + the pending frame
  if (warn_)
    warn_(f.file + ":" + std::to_string(f.line) + ": warning: timestep " + std::to_string(f.step) +
          " goes back (the previous frame was timestep " + std::to_string(pending_.step) + " at " + pending_.file +
          ":" + std::to_string(pending_.line) + "): the later frames replace the " + std::to_string(replaced) +
          " frames from timestep " + std::to_string(f.step) + " on");
  counts_.duplicates += replaced;
  steps_.resize(keep);
  counts_.frames = keep;
  has_pending_ = false;
  if (writer_) {
    appender_->drain();
    writer_->close();
    *writer_ = schema::TrajectoryWriter::reopen(path_, keep);
  }
  if (sink_) sink_->rewind(keep);
}

void FrameOrder::emit() {
  if (pending_.error) std::rethrow_exception(pending_.error);
  schema::Frame& out = pending_.built;
  builder_.finish(out, pending_.work);
  out.step = pending_.step;
  out.time = dt_ ? static_cast<double>(pending_.step) * *dt_ : static_cast<double>(pending_.step);
  if (sink_) sink_->push(out);
  if (writer_) appender_->push(out);  // out comes back as a recycled buffer
  steps_.push_back(pending_.step);
  if (counts_.frames == 0) counts_.first_step = pending_.step;
  counts_.last_step = pending_.step;
  ++counts_.frames;
}

}  // namespace rodflow::io
