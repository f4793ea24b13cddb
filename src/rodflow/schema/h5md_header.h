// The time-independent part of a trajectory file (part of the codec in h5md_file.h): the H5MD
// root and rodflow module, bodies, templates, walls, observables' names, scene and provenance,
// written and read in the layout of h5md_layout.h; the schema version check and the count of
// committed frames.
#pragma once
#include <hdf5.h>

#include <cstddef>
#include <string>

#include "rodflow/schema/h5md_file.h"
#include "rodflow/schema/trajectory.h"

namespace rodflow::schema::h5md {

void write_header(const std::string& file, hid_t file_id, const TrajectoryHeader& header);
// The attributes of /parameters/provenance (replaced when they exist).
void write_provenance(const std::string& file, hid_t provenance_group, const Provenance& provenance);
void write_frames_committed(const std::string& file, hid_t module_group, std::size_t frames);

// Refuses files that are not H5MD, not rodflow trajectories or of another major version.
SchemaVersion check_version(const std::string& file, hid_t file_id);
TrajectoryHeader read_header(const std::string& file, hid_t file_id);
std::size_t read_frames_committed(const std::string& file, hid_t file_id);

}  // namespace rodflow::schema::h5md
