// Checkpoint files of `rodflow simulate` (issue 3: checkpoint/restart): the complete state of a
// Run (System::State, Run::State) with the scene it belongs to, so that a run killed at any
// moment and resumed from its last checkpoint writes a trajectory bit-identical to the
// uninterrupted run.
//
// HDF5 layout, version 1 (readers refuse any other version):
//   /                attributes format = "rodflow-checkpoint", version = 1, code_version
//   /scene/toml      the scene file text (bytes), /scene/sha256 its SHA-256 (hex)
//   /run/*           frames_written (trajectory frames written when the state was taken),
//                    initial_energy (E0 of the energy ledger), next_change, stage, settle_ke
//   /system/<name>   one 1-D dataset per System::State member (System::State::visit), with an
//                    attribute `components` (3 for a Vec3, 4 for a quaternion, ...)
//   /state_sha256    SHA-256 over the names and bytes of every /run and /system value, in visit
//                    order: a checkpoint damaged after it was written is refused.
// Written atomically (common/atomic_output.h): a run killed while writing leaves the previous
// checkpoint intact.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

#include "minimal_dem/preparation.h"

namespace rodflow::dem {

inline constexpr int kCheckpointVersion = 2;  // 2: no scratch velocities (w_half, v_pred, w_pred); the list's build count

struct Checkpoint {
  std::string scene_toml;     // the scene file's text
  std::string scene_sha256;   // its SHA-256 (hex)
  std::int64_t frames_written = 0;
  double initial_energy = 0;  // E0 of the energy ledger (tools/simulate.cpp)
  Run::State run;
};

// Writes c to path atomically (temporary name, then rename). Throws DataError.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c);
// Reads and checks a checkpoint (format, version, hash of the state). Throws DataError naming
// the file and what is wrong.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace rodflow::dem
