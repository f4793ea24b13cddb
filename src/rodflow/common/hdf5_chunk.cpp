// Rows packed as HDF5's shuffle and deflate filters store them (hdf5_chunk.h).
#include "rodflow/common/hdf5_chunk.h"

#include <zlib.h>
#ifdef RODFLOW_HAVE_LIBDEFLATE
#include <libdeflate.h>
#endif

#include <string>

#include "rodflow/common/error.h"

namespace rodflow::hdf5 {

void pack_row(const void* data, std::size_t values, std::size_t element_size, int gzip, std::vector<unsigned char>& out) {
  const std::size_t bytes = values * element_size;
  // H5Z_filter_shuffle: byte k of every element, for k = 0 .. element_size - 1.
  thread_local std::vector<unsigned char> shuffled;
  shuffled.resize(bytes);
  const auto* in = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < element_size; ++k) {
    unsigned char* dst = shuffled.data() + k * values;
    for (std::size_t i = 0; i < values; ++i) dst[i] = in[i * element_size + k];
  }
#ifdef RODFLOW_HAVE_LIBDEFLATE
  // A zlib stream, as H5Z_filter_deflate makes, by libdeflate at the same level.
  struct Compressor {
    libdeflate_compressor* c = nullptr;
    int level = -1;
    ~Compressor() { libdeflate_free_compressor(c); }
  };
  thread_local Compressor compressor;
  if (compressor.level != gzip) {
    libdeflate_free_compressor(compressor.c);
    compressor.c = libdeflate_alloc_compressor(gzip);
    compressor.level = compressor.c ? gzip : -1;
    if (!compressor.c) throw Error("libdeflate: no compressor for level " + std::to_string(gzip));
  }
  out.resize(libdeflate_zlib_compress_bound(compressor.c, bytes));
  const std::size_t size = libdeflate_zlib_compress(compressor.c, shuffled.data(), bytes, out.data(), out.size());
  if (size == 0) throw Error("deflate failed on a trajectory row (libdeflate)");
  out.resize(size);
#else
  // H5Z_filter_deflate: compress2 at the dataset's level.
  uLongf size = compressBound(static_cast<uLong>(bytes));
  out.resize(size);
  const int status = compress2(out.data(), &size, shuffled.data(), static_cast<uLong>(bytes), gzip);
  if (status != Z_OK) throw Error("deflate failed on a trajectory row (zlib status " + std::to_string(status) + ")");
  out.resize(size);
#endif
}

}  // namespace rodflow::hdf5
