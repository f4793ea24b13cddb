// H5MD files written by other programs (no /h5md/modules/rodflow), read as rodflow trajectories
// where they carry what rodflow needs (docs/trajectory-schema.md, "H5MD files of other
// programs"); part of the codec in h5md_file.h.
//
// The particle group is /particles/clumps, else the file's only group. Needed: its `position`
// (T, N, 3) and a `box` of dimension 3; the bodies' sphere layout, /templates/<k> as rodflow
// writes it (with `species` when there are several); and `orientation` unless every template
// is a single sphere, either quaternions (T, N, 4; w, x, y, z, body to space, as in H5MD
// proposal 0104) or unit rod axes (T, N, 3; turned into the minimal rotation from body x). Any
// `unit` attribute must be rodflow's reduced unit (reduced_units.h). Optional: velocity and
// angular_velocity (zero when absent), image (zero), box/edges (time-dependent (T, 3) or
// (T, 3, 3), or fixed (3) or (3, 3)), id (1..N), mass and inertia (the template's). step and
// time: explicit, or H5MD's fixed mode (scalar increment and offset); without time, time = step.
// Every element must be sampled at position's steps. Walls and observables are not read.
//
// A file that lacks something is refused with one DataError line naming the file, its creator
// and every missing or unusable element.
#pragma once
#include <hdf5.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/common/hdf5_io.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::schema::h5md {

// The per-frame datasets of such a file.
class ForeignSeries {
 public:
  // Reads frame i into f (sized for the header).
  void read(std::size_t i, Frame& f) const;

 private:
  friend struct ForeignOpener;
  std::string file_;
  hdf5::ExtendibleDataset position_;
  std::optional<hdf5::ExtendibleDataset> velocity_, orientation_, angular_velocity_, image_, edges_;
  std::array<double, 3> fixed_edges_{};  // when edges_ is absent
  mutable std::vector<double> buffer_;
};

struct ForeignFile {
  TrajectoryHeader header;
  ForeignSeries series;
  std::size_t frames = 0;
  std::vector<double> times;
  std::vector<std::int64_t> steps;
};

// Opens an H5MD file without the rodflow module. Throws DataError (one line) when it lacks what
// rodflow needs.
ForeignFile open_foreign(const std::string& file, hid_t file_id);

}  // namespace rodflow::schema::h5md
