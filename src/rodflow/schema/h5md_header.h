// The time-independent part of a trajectory file (part of the codec in h5md_file.h): the H5MD
// root (author, creator), the rodflow and units modules, bodies, templates, walls, observables'
// names, scene and provenance, written and read in the layout of h5md_layout.h; the schema
// version check, the count of committed frames, and the `unit` attributes (reduced_units.h).
#pragma once
#include <hdf5.h>

#include <cstddef>
#include <string>
#include <vector>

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

// The `unit` attribute of an object (none for an empty unit), of a dataset below loc; read_unit
// gives "" when the dataset or its attribute is missing.
void write_unit(const std::string& file, hid_t obj, const std::string& unit);
void write_dataset_unit(const std::string& file, hid_t loc, const std::string& dataset, const std::string& unit);
std::string read_unit(const std::string& file, hid_t loc, const std::string& dataset);
// The box group's `dimension` (scalar, or a one-element array as rodflow wrote it before schema
// 1.1); 0 when absent.
int read_dimension(const std::string& file, hid_t box);
// /templates/0, 1, ... in order.
std::vector<geometry::ClumpTemplate> read_templates(const std::string& file, hid_t file_id);

}  // namespace rodflow::schema::h5md
