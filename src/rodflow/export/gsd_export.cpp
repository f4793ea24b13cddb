// The GSD export (gsd_export.h). File layer (GSD specification, "File layer", version 2.0):
//   header (256 bytes): magic 0x65DF65DF65DF65DF, index location, index entries, name list
//     location, name list bytes, schema version, gsd version (0xaaaabbbb = aaaa.bbbb),
//     application[64], schema[64], reserved[80];
//   data chunks: raw little-endian arrays of N x M values;
//   name list: the chunk names, each followed by a 0 byte, then an empty name, padded to a
//     multiple of 64 bytes (the header counts it in 64-byte segments);
//   index: 32-byte entries (frame u64, N u64, location i64, M u32, name id u16, type u8,
//     flags u8) sorted by frame, then by name id.
// Schema `hoomd` 1.4 (GSD documentation, "HOOMD Schema" and "Shape Visualization"): the chunks
// below, float32 per-particle values, step as uint64, the box as (Lx, Ly, Lz, xy, xz, yz).
#include "rodflow/export/gsd_export.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "rodflow/common/atomic_output.h"
#include "rodflow/export/sphere_layout.h"
#include "rodflow/export/stream_output.h"
#include "rodflow/version.h"

namespace rodflow::exporting {
namespace {

static_assert(std::endian::native == std::endian::little, "GSD chunks are written as the host stores them");

constexpr std::uint64_t kMagic = 0x65DF65DF65DF65DFULL;
constexpr std::uint32_t version(std::uint32_t major, std::uint32_t minor) { return major << 16 | minor; }
constexpr std::uint32_t kFileLayerVersion = version(2, 0);
constexpr std::uint32_t kHoomdSchemaVersion = version(1, 4);
constexpr std::size_t kHeaderBytes = 256;
constexpr std::size_t kNameSegment = 64;  // the name list is allocated, and counted, in 64-byte segments

// GSD element types.
enum class GsdType : std::uint8_t { kUint8 = 1, kUint32 = 3, kUint64 = 4, kInt8 = 5, kInt32 = 7, kFloat = 9, kDouble = 10 };

template <class T>
constexpr GsdType gsd_type();
template <> constexpr GsdType gsd_type<std::uint8_t>() { return GsdType::kUint8; }
template <> constexpr GsdType gsd_type<std::uint32_t>() { return GsdType::kUint32; }
template <> constexpr GsdType gsd_type<std::uint64_t>() { return GsdType::kUint64; }
template <> constexpr GsdType gsd_type<std::int8_t>() { return GsdType::kInt8; }
template <> constexpr GsdType gsd_type<std::int32_t>() { return GsdType::kInt32; }
template <> constexpr GsdType gsd_type<float>() { return GsdType::kFloat; }
template <> constexpr GsdType gsd_type<double>() { return GsdType::kDouble; }

struct IndexEntry {
  std::uint64_t frame = 0, n = 0;
  std::int64_t location = 0;
  std::uint32_t m = 0;
  std::uint16_t id = 0;
  GsdType type = GsdType::kUint8;
};

// A GSD file being written: chunks of the current frame go straight to the stream; the name list,
// index and header are written by finish().
class GsdWriter {
 public:
  explicit GsdWriter(StreamOutput& stream) : stream_(stream) { stream_.write(std::string(kHeaderBytes, '\0').data(), kHeaderBytes); }

  template <class T>
  void chunk(const std::string& name, std::uint64_t frame, const std::vector<T>& values, std::uint32_t m) {
    auto [it, added] = ids_.emplace(name, static_cast<std::uint16_t>(ids_.size()));
    if (added) names_.push_back(name);
    index_.push_back({frame, values.size() / m, static_cast<std::int64_t>(stream_.tell()), m, it->second, gsd_type<T>()});
    stream_.write(values.data(), values.size() * sizeof(T));
  }

  void finish(const std::string& application) {
    std::string namelist;
    for (const auto& n : names_) namelist += n + '\0';
    namelist.resize((namelist.size() / kNameSegment + 1) * kNameSegment, '\0');  // ends with an empty name
    const std::uint64_t namelist_location = stream_.tell();
    stream_.text(namelist);
    std::stable_sort(index_.begin(), index_.end(),
                     [](const IndexEntry& a, const IndexEntry& b) { return a.frame != b.frame ? a.frame < b.frame : a.id < b.id; });
    const std::uint64_t index_location = stream_.tell();
    for (const auto& e : index_) {
      unsigned char bytes[32] = {};
      std::memcpy(bytes, &e.frame, 8);
      std::memcpy(bytes + 8, &e.n, 8);
      std::memcpy(bytes + 16, &e.location, 8);
      std::memcpy(bytes + 24, &e.m, 4);
      std::memcpy(bytes + 28, &e.id, 2);
      bytes[30] = static_cast<unsigned char>(e.type);
      stream_.write(bytes, sizeof bytes);
    }
    unsigned char header[kHeaderBytes] = {};
    const std::uint64_t fields[5] = {kMagic, index_location, index_.size(), namelist_location,
                                      namelist.size() / kNameSegment};
    std::memcpy(header, fields, sizeof fields);
    std::memcpy(header + 40, &kHoomdSchemaVersion, 4);
    std::memcpy(header + 44, &kFileLayerVersion, 4);
    std::memcpy(header + 48, application.data(), std::min<std::size_t>(application.size(), 63));
    std::memcpy(header + 112, "hoomd", 5);
    stream_.seek(0);
    stream_.write(header, sizeof header);
  }

 private:
  StreamOutput& stream_;
  std::map<std::string, std::uint16_t> ids_;
  std::vector<std::string> names_;
  std::vector<IndexEntry> index_;
};

// Rows of null-terminated strings, NT x M int8 (particles/types, particles/type_shapes).
std::vector<std::int8_t> string_rows(const std::vector<std::string>& rows, std::uint32_t* width) {
  std::size_t m = 1;
  for (const auto& r : rows) m = std::max(m, r.size() + 1);
  std::vector<std::int8_t> out(rows.size() * m, 0);
  for (std::size_t i = 0; i < rows.size(); ++i) std::memcpy(out.data() + i * m, rows[i].data(), rows[i].size());
  *width = static_cast<std::uint32_t>(m);
  return out;
}

// Type names (one per template: "R2", "R1.5", ...; made unique) and shapes.
std::vector<std::string> type_names(const schema::TrajectoryHeader& header) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < header.templates.size(); ++k) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "R%g", header.templates[k].aspect_ratio);
    std::string name = buffer;
    if (std::find(names.begin(), names.end(), name) != names.end()) name += "_" + std::to_string(k);
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> type_shapes(const schema::TrajectoryHeader& header, bool spheres) {
  std::vector<std::string> shapes;
  for (const auto& t : header.templates) {
    nlohmann::ordered_json j;
    if (spheres) {
      j = {{"type", "Sphere"}, {"diameter", t.diameter}};
    } else {
      j["type"] = "SphereUnion";
      j["centers"] = nlohmann::json::array();
      j["diameters"] = nlohmann::json::array();
      for (std::size_t k = 0; k < t.offsets.size(); ++k) {
        j["centers"].push_back({t.offsets[k], 0.0, 0.0});
        j["diameters"].push_back(2.0 * t.radii[k]);
      }
    }
    shapes.push_back(j.dump());
  }
  return shapes;
}

template <class T>
std::vector<float> to_float(const std::vector<T>& v) {
  return std::vector<float>(v.begin(), v.end());
}

// Positions in HOOMD's centred box: x - (origin + L/2) per axis.
std::vector<float> centred(const std::vector<double>& position, const schema::TrajectoryHeader& header,
                           const schema::Frame& frame) {
  std::vector<float> out(position.size());
  for (std::size_t i = 0; i < position.size(); ++i) {
    const std::size_t a = i % 3;
    out[i] = static_cast<float>(position[i] - header.origin[a] - 0.5 * frame.box_edges[a]);
  }
  return out;
}

// The frame-0 attributes: types, shapes, and per particle typeid, mass, inertia / body, diameter.
void write_attributes(GsdWriter& gsd, const schema::TrajectoryHeader& header, const SphereTable& table, bool spheres) {
  std::uint32_t m = 0;
  const auto types = string_rows(type_names(header), &m);
  gsd.chunk("particles/types", 0, types, m);
  std::vector<std::uint32_t> typeid_;
  if (spheres) {
    for (auto s : table.species) typeid_.push_back(static_cast<std::uint32_t>(s));
  } else {
    for (auto s : header.species) typeid_.push_back(static_cast<std::uint32_t>(s));
  }
  gsd.chunk("particles/typeid", 0, typeid_, 1);
  const auto shapes = string_rows(type_shapes(header, spheres), &m);
  gsd.chunk("particles/type_shapes", 0, shapes, m);
  if (spheres) {
    std::vector<float> diameter, mass;
    std::vector<std::int32_t> body;
    for (std::size_t s = 0; s < table.spheres(); ++s) {
      diameter.push_back(static_cast<float>(2.0 * table.radius[s]));
      body.push_back(static_cast<std::int32_t>(table.body[s]));
      const auto& t = header.templates[static_cast<std::size_t>(table.species[s])];
      mass.push_back(static_cast<float>(header.mass[table.body[s]] / t.spheres));
    }
    gsd.chunk("particles/mass", 0, mass, 1);
    gsd.chunk("particles/diameter", 0, diameter, 1);
    gsd.chunk("particles/body", 0, body, 1);
  } else {
    gsd.chunk("particles/mass", 0, to_float(header.mass), 1);
    gsd.chunk("particles/moment_inertia", 0, to_float(header.inertia), 3);
  }
}

}  // namespace

ExportSummary write_gsd(const ExportJob& job) {
  const auto& header = job.reader.header();
  const bool spheres = job.layout == ExportLayout::kSpheres;
  const SphereTable table = spheres ? sphere_table(header) : SphereTable{};
  const std::size_t particles = spheres ? table.spheres() : header.bodies();
  AtomicOutput out(job.output);
  StreamOutput stream(out);
  GsdWriter gsd(stream);
  schema::Frame frame;
  SphereState state;
  for (std::size_t r = 0; r < job.frames.size(); ++r) {
    job.reader.read(job.frames[r], frame);
    gsd.chunk("configuration/step", r, std::vector<std::uint64_t>{static_cast<std::uint64_t>(frame.step)}, 1);
    if (r == 0) gsd.chunk("configuration/dimensions", 0, std::vector<std::uint8_t>{3}, 1);
    gsd.chunk("configuration/box", r,
              std::vector<float>{static_cast<float>(frame.box_edges[0]), static_cast<float>(frame.box_edges[1]),
                                 static_cast<float>(frame.box_edges[2]), 0.0f, 0.0f, 0.0f},
              1);
    gsd.chunk("particles/N", r, std::vector<std::uint32_t>{static_cast<std::uint32_t>(particles)}, 1);
    if (r == 0) write_attributes(gsd, header, table, spheres);
    std::vector<float> orientation;
    if (spheres) {
      place_spheres(table, frame, state);
      for (std::size_t b : table.body)
        for (int c = 0; c < 4; ++c) orientation.push_back(static_cast<float>(frame.orientation[4 * b + c]));
      gsd.chunk("particles/position", r, centred(state.position, header, frame), 3);
      gsd.chunk("particles/orientation", r, orientation, 4);
      gsd.chunk("particles/velocity", r, to_float(state.velocity), 3);
    } else {
      gsd.chunk("particles/position", r, centred(frame.position, header, frame), 3);
      gsd.chunk("particles/orientation", r, to_float(frame.orientation), 4);
      gsd.chunk("particles/velocity", r, to_float(frame.velocity), 3);
      if (!frame.image.empty()) gsd.chunk("particles/image", r, frame.image, 3);
    }
    gsd.chunk("log/rodflow/time", r, std::vector<double>{frame.time}, 1);
  }
  gsd.finish(std::string("rodflow ") + kVersion);
  stream.close();
  out.commit();
  return ExportSummary{ExportFormat::kGsd, job.layout, {job.output}, job.frames.size(), header.bodies(),
                       table.spheres()};
}

}  // namespace rodflow::exporting
