// TrajectoryWriter (h5md_file.h): creates or reopens a trajectory file and appends frames, each
// committed (frames_committed) and flushed. A failed HDF5 call closes the file at once, so that
// no HDF5 object outlives the error (a full disk must not leave an open file for the HDF5
// library to flush again when the process exits).
#include <hdf5.h>

#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_chunk.h"
#include "rodflow/common/hdf5_io.h"
#include "rodflow/schema/h5md_file.h"
#include "rodflow/schema/h5md_header.h"
#include "rodflow/schema/h5md_layout.h"
#include "rodflow/schema/h5md_series.h"

namespace rodflow::schema {

using hdf5::Handle;

struct TrajectoryWriter::Impl {
  std::string file;
  Handle file_id;
  Handle module;
  TrajectoryHeader header;
  h5md::Series series;
  std::size_t frames = 0;
  int gzip = 0;  // of the arrays, when this writer created the file
  std::vector<double> edges_buffer = std::vector<double>(9, 0.0);

  // Closes every identifier of the file, the file last; reports nothing (the caller is already
  // handling an error). H5F_CLOSE_STRONG is not needed: every object of the file is held here.
  void abandon() noexcept {
    series = h5md::Series{};
    module.reset();
    file_id.reset();
  }
  // Runs body; on any failure closes the file and rethrows.
  template <class Body>
  void guarded(Body&& body) {
    hdf5::silence_errors();  // frames may be appended by another thread than the creator
    try {
      body();
    } catch (...) {
      abandon();
      throw;
    }
  }
};

TrajectoryWriter::TrajectoryWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& path, const TrajectoryHeader& header,
                                   WriteOptions options)
    : impl_(std::make_unique<Impl>()) {
  header.validate();
  auto& m = *impl_;
  m.file = options.display_name.empty() ? path.string() : options.display_name;
  m.header = header;
  m.gzip = options.gzip_level;
  m.file_id = hdf5::create_file(path, m.file);
  m.guarded([&] {
    h5md::write_header(m.file, m.file_id.get(), header);
    m.series = h5md::create_series(m.file, m.file_id.get(), header, options.gzip_level);
    m.module = hdf5::open_group(m.file, m.file_id.get(), h5md::kModule);
    hdf5::flush(m.file_id.get(), m.file);
  });
}

TrajectoryWriter TrajectoryWriter::reopen(const std::filesystem::path& path, std::size_t keep_frames) {
  auto m = std::make_unique<Impl>();
  m->file = path.string();
  m->file_id = hdf5::check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, m->file,
                           "cannot open for appending");
  m->guarded([&] {
    h5md::check_version(m->file, m->file_id.get());
    m->header = h5md::read_header(m->file, m->file_id.get());
    m->series = h5md::open_series(m->file, m->file_id.get(), m->header);
    const std::size_t committed = h5md::read_frames_committed(m->file, m->file_id.get());
    if (keep_frames > committed)
      throw DataError(m->file + ": cannot keep " + std::to_string(keep_frames) + " frames: only " +
                      std::to_string(committed) + " are complete");
    m->series.require_frames(keep_frames);
    m->frames = keep_frames;
    m->module = hdf5::open_group(m->file, m->file_id.get(), h5md::kModule);
    h5md::write_frames_committed(m->file, m->module.get(), keep_frames);
    hdf5::flush(m->file_id.get(), m->file);
  });
  return TrajectoryWriter(std::move(m));
}

TrajectoryWriter::~TrajectoryWriter() {
  try {
    close();
  } catch (...) {
  }
}
TrajectoryWriter::TrajectoryWriter(TrajectoryWriter&&) noexcept = default;
TrajectoryWriter& TrajectoryWriter::operator=(TrajectoryWriter&&) noexcept = default;

void TrajectoryWriter::append(const Frame& f) { append(f, PackedFrame{}); }

int TrajectoryWriter::gzip_level() const { return impl_ ? impl_->gzip : 0; }

void TrajectoryWriter::pack(const Frame& f, int gzip, PackedFrame& out) {
  out.packed = false;
  if (gzip <= 0) return;
  out.rows.resize(f.image.empty() ? 4 : 5);
  hdf5::pack_row(f.position.data(), f.position.size(), sizeof(double), gzip, out.rows[0]);
  hdf5::pack_row(f.velocity.data(), f.velocity.size(), sizeof(double), gzip, out.rows[1]);
  hdf5::pack_row(f.orientation.data(), f.orientation.size(), sizeof(double), gzip, out.rows[2]);
  hdf5::pack_row(f.angular_velocity.data(), f.angular_velocity.size(), sizeof(double), gzip, out.rows[3]);
  if (!f.image.empty()) hdf5::pack_row(f.image.data(), f.image.size(), sizeof(std::int32_t), gzip, out.rows[4]);
  out.packed = true;
}

void TrajectoryWriter::append(const Frame& f, const PackedFrame& packed) {
  if (!impl_ || !impl_->file_id.valid()) throw DataError("trajectory writer is closed");
  auto& m = *impl_;
  f.validate(m.header, m.file + ": frame " + std::to_string(m.frames));
  const bool usable = packed.packed && m.gzip > 0 && packed.rows.size() == (m.series.image ? 5u : 4u);
  m.guarded([&] {
    const hsize_t k = m.frames;
    m.series.write(k, f, m.edges_buffer, usable ? &packed : nullptr);
    // The frame is complete: commit it, then flush so that a kill from now on keeps it.
    hdf5::flush(m.file_id.get(), m.file);
    m.frames = k + 1;
    h5md::write_frames_committed(m.file, m.module.get(), m.frames);
    hdf5::flush(m.file_id.get(), m.file);
  });
}

std::size_t TrajectoryWriter::frames() const { return impl_ ? impl_->frames : 0; }

void TrajectoryWriter::update_provenance(const Provenance& provenance) {
  if (!impl_ || !impl_->file_id.valid()) throw DataError("trajectory writer is closed");
  auto& m = *impl_;
  m.guarded([&] {
    Handle prov = hdf5::open_group(m.file, m.file_id.get(), h5md::kProvenance);
    h5md::write_provenance(m.file, prov.get(), provenance);
    m.header.provenance = provenance;
    hdf5::flush(m.file_id.get(), m.file);
  });
}

const TrajectoryHeader& TrajectoryWriter::header() const { return impl_->header; }

void TrajectoryWriter::close() {
  if (!impl_ || !impl_->file_id.valid()) return;
  auto& m = *impl_;
  m.series = h5md::Series{};
  m.module.reset();
  const herr_t status = H5Fflush(m.file_id.get(), H5F_SCOPE_GLOBAL);
  const std::string reason = status < 0 ? hdf5::system_error_text() : "";
  m.file_id.reset();
  if (status < 0) throw DataError(m.file + ": flush failed on close" + (reason.empty() ? "" : " (" + reason + ")"));
}

}  // namespace rodflow::schema
