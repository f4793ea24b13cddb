// Rows packed as HDF5's shuffle and deflate filters store them: the chunk of a gzip-compressed
// ExtendibleDataset row (hdf5_io.h), so that rows can be compressed on other threads and
// written with ExtendibleDataset::write_packed_row: the element bytes shuffled (as
// H5Z_filter_shuffle), then a zlib stream at the dataset's level (as H5Z_filter_deflate), made by
// libdeflate when rodflow is built with it (several times faster than zlib; the same values,
// compressed bytes of about the same size) else by zlib's compress2 (the bytes HDF5 itself
// writes). Reading goes through the dataset's filters as usual.
#pragma once
#include <cstddef>
#include <vector>

namespace rodflow::hdf5 {

// Packs values elements of element_size bytes at data into out (resized). Thread-safe.
void pack_row(const void* data, std::size_t values, std::size_t element_size, int gzip, std::vector<unsigned char>& out);

}  // namespace rodflow::hdf5
