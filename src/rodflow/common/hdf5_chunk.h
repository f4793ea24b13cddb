// Rows packed as HDF5's shuffle and deflate filters store them: the chunk of a gzip-compressed
// ExtendibleDataset row (hdf5_io.h), so that rows can be compressed on other threads and
// written with ExtendibleDataset::write_packed_row. The bytes are those HDF5 writes itself (the
// element bytes shuffled, then zlib's compress2 at the dataset's level); reading them back goes
// through the dataset's filters as usual.
#pragma once
#include <cstddef>
#include <vector>

namespace rodflow::hdf5 {

// Packs values elements of element_size bytes at data into out (resized). Thread-safe.
void pack_row(const void* data, std::size_t values, std::size_t element_size, int gzip, std::vector<unsigned char>& out);

}  // namespace rodflow::hdf5
