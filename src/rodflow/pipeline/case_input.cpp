// The per-case analysis of a trajectory file or of LIGGGHTS dumps (see case_input.h).
#include "rodflow/pipeline/case_input.h"

#include <cstdint>
#include <future>
#include <span>
#include <string>
#include <vector>

#include "rodflow/io/dump_pipeline.h"
#include "rodflow/io/dump_tail.h"
#include "rodflow/io/frame_order.h"
#include "rodflow/io/memory_trajectory.h"
#include "rodflow/io/scene_hints.h"

namespace rodflow::pipeline {
namespace {

void apply_scene(const std::filesystem::path& scene, schema::TrajectoryHeader& header) {
  if (!scene.empty()) io::apply_scene_file(scene, header.scene);
}

// Frames handed over one at a time (valid only during the call), copied and accumulated kBatch at
// a time on `threads` threads (CaseAnalysis::accumulate: the same result as one at a time).
class FrameBatch {
 public:
  static constexpr std::size_t kBatch = 32;
  FrameBatch(analysis::CaseAnalysis& analysis, int threads) : analysis_(analysis), threads_(threads) {}
  void push(const schema::Frame& f) {
    if (frames_.size() == used_) frames_.emplace_back();
    frames_[used_++] = f;
    if (used_ == kBatch) flush();
  }
  void flush() {
    std::vector<const schema::Frame*> batch(used_);
    for (std::size_t i = 0; i < used_; ++i) batch[i] = &frames_[i];
    analysis_.accumulate(batch, threads_);
    used_ = 0;
  }

 private:
  analysis::CaseAnalysis& analysis_;
  int threads_;
  std::vector<schema::Frame> frames_;
  std::size_t used_ = 0;
};

// The streamed attempt stops at the first frame when the end of the files gave no last timestep.
struct NoLastTimestep {};

// Streamed: each frame analysed as the import finishes it, up to the last timestep, on the
// thread that takes the frames in order while the import's workers parse the next ones. The last
// timestep (`last`, read from the end of the files on another thread while the import reads the
// first frame) is needed once the first frame is in; without one the attempt stops there, before
// any warning is shown (held until then: the import from memory shows them). Empty when a
// timestep goes back during the read (or the frames do not end at the last timestep).
std::optional<CaseOutcome> streamed(io::ImportOptions dumps, std::future<std::optional<std::int64_t>>& last,
                                    const std::filesystem::path& scene, const analysis::AnalysisOptions& options) {
  CaseOutcome out;
  std::optional<analysis::CaseAnalysis> a;
  std::optional<std::int64_t> last_step;
  const io::WarningSink show = io::warnings_or_stderr(dumps.warn);
  std::vector<std::string> held;
  dumps.warn = [&](const std::string& m) {
    if (last_step) show(m); else held.push_back(m);
  };
  io::CallbackSink sink;
  sink.on_start = [&](const schema::TrajectoryHeader& h) {
    last_step = last.get();
    if (!last_step) throw NoLastTimestep{};
    for (const std::string& m : held) show(m);
    out.header = h;
    const double t_end = h.time_is_step ? static_cast<double>(*last_step) : static_cast<double>(*last_step) * h.scene.numbers.at("dt");
    apply_scene(scene, out.header);
    const double times[1] = {t_end};  // infer_case_setup needs the last time only
    a.emplace(out.header, std::span<const double>(times, 1), options);
  };
  sink.on_frame = [&](const schema::Frame& f) { a->accumulate(f); };
  dumps.sink = &sink;
  try {
    (void)io::import_liggghts(dumps);
  } catch (const NoLastTimestep&) {
    throw;  // the import from memory shows the warnings
  } catch (...) {
    if (!last_step) for (const std::string& m : held) show(m);  // the import failed before its first frame
    throw;
  }
  if (sink.rewound || sink.frames == 0 || sink.last_step != *last_step) return std::nullopt;
  out.result = a->reduce();
  return out;
}

}  // namespace

CaseOutcome analyze_case(const CaseInput& input, const analysis::AnalysisOptions& options) {
  CaseOutcome out;
  if (input.dumps) {
    io::ImportOptions dumps = *input.dumps;
    // Without a trajectory to write, what the analysis reads: the bodies and the walls' motion.
    if (dumps.output.empty()) dumps.fields = io::DumpFields::kBodies;
    std::future<std::optional<std::int64_t>> last =
        std::async(std::launch::async, [files = io::order_by_first_timestep(dumps.inputs)] { return io::last_timestep_hint(files); });
    try {
      if (std::optional<CaseOutcome> s = streamed(dumps, last, input.scene, options)) return std::move(*s);
      // From memory. The streamed attempt has written the trajectory and shown the warnings.
      dumps.output.clear();
      dumps.fields = io::DumpFields::kBodies;
      dumps.warn = [](const std::string&) {};
    } catch (const NoLastTimestep&) {  // from memory, as given
    }
    io::MemoryTrajectory memory;
    dumps.sink = &memory;
    (void)io::import_liggghts(dumps);
    out.header = memory.header();
    apply_scene(input.scene, out.header);
    analysis::CaseAnalysis a(out.header, memory.times(), options);
    FrameBatch batch(a, io::worker_threads(dumps.threads));
    memory.for_each([&](const schema::Frame& f) { batch.push(f); });
    batch.flush();
    out.result = a.reduce();
    return out;
  }
  schema::TrajectoryReader reader(input.trajectory.string());
  out.header = reader.header();
  apply_scene(input.scene, out.header);
  analysis::CaseAnalysis a(out.header, reader.times(), options);
  FrameBatch batch(a, io::worker_threads(0));
  reader.for_each(0, reader.frames(), [&](const schema::Frame& f) { batch.push(f); });
  batch.flush();
  out.result = a.reduce();
  return out;
}

}  // namespace rodflow::pipeline
