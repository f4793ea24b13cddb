// TrajectoryReader (h5md_file.h): opens and checks a trajectory file, reads its header, the
// committed frames' steps and times, and any frame on demand; an H5MD file of another program
// through h5md_foreign.h.
#include <hdf5.h>

#include <algorithm>
#include <optional>

#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_io.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/schema/h5md_foreign.h"
#include "rodflow/schema/h5md_header.h"
#include "rodflow/schema/h5md_layout.h"
#include "rodflow/schema/h5md_series.h"

namespace rodflow::schema {

struct TrajectoryReader::Impl {
  std::string file;
  std::filesystem::path path;
  hdf5::Handle file_id;
  TrajectoryHeader header;
  SchemaVersion version;
  h5md::Series series;
  std::optional<h5md::ForeignSeries> foreign;  // an H5MD file of another program
  std::size_t frames = 0;
  std::vector<double> times;
  std::vector<std::int64_t> steps;
  mutable std::vector<double> edges_buffer = std::vector<double>(9, 0.0);
};

TrajectoryReader::TrajectoryReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.path = path;
  m.file = path.string();
  hdf5::silence_errors();
  if (!std::filesystem::exists(path)) throw DataError(m.file + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw DataError(m.file + ": not an HDF5 file");
  m.file_id = hdf5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, m.file, "cannot open");
  if (hdf5::link_exists(m.file_id.get(), h5md::kH5md) && !hdf5::link_exists(m.file_id.get(), h5md::kModule)) {
    h5md::ForeignFile foreign = h5md::open_foreign(m.file, m.file_id.get());
    m.header = std::move(foreign.header);
    m.foreign = std::move(foreign.series);
    m.frames = foreign.frames;
    m.times = std::move(foreign.times);
    m.steps = std::move(foreign.steps);
    return;
  }
  m.version = h5md::check_version(m.file, m.file_id.get());
  m.header = h5md::read_header(m.file, m.file_id.get());
  m.series = h5md::open_series(m.file, m.file_id.get(), m.header);
  m.frames = std::min<std::size_t>(h5md::read_frames_committed(m.file, m.file_id.get()), m.series.position.extent());
  m.series.require_frames(m.frames);
  m.times = m.series.position.read_times(m.frames);
  m.steps = m.series.position.read_steps(m.frames);
}

TrajectoryReader::~TrajectoryReader() = default;
TrajectoryReader::TrajectoryReader(TrajectoryReader&&) noexcept = default;
TrajectoryReader& TrajectoryReader::operator=(TrajectoryReader&&) noexcept = default;

const TrajectoryHeader& TrajectoryReader::header() const { return impl_->header; }
SchemaVersion TrajectoryReader::version() const { return impl_->version; }
std::size_t TrajectoryReader::frames() const { return impl_->frames; }
const std::vector<double>& TrajectoryReader::times() const { return impl_->times; }
const std::vector<std::int64_t>& TrajectoryReader::steps() const { return impl_->steps; }
const std::filesystem::path& TrajectoryReader::path() const { return impl_->path; }

void TrajectoryReader::read(std::size_t i, Frame& f) const {
  const auto& m = *impl_;
  if (i >= m.frames)
    throw DataError(m.file + ": frame " + std::to_string(i) + " out of range (" + std::to_string(m.frames) + " frames)");
  f.resize(m.header);
  f.step = m.steps[i];
  f.time = m.times[i];
  if (m.foreign)
    m.foreign->read(i, f);
  else
    m.series.read(i, f, m.edges_buffer);
}

Frame TrajectoryReader::read(std::size_t i) const {
  Frame f;
  read(i, f);
  return f;
}

void TrajectoryReader::for_each(std::size_t first, std::size_t last,
                                const std::function<void(const Frame&)>& visit) const {
  last = std::min(last, impl_->frames);
  Frame f;
  for (std::size_t i = first; i < last; ++i) {
    read(i, f);
    visit(f);
  }
}

}  // namespace rodflow::schema
