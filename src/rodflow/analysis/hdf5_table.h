// The analysis module's names for the path-addressed HDF5 writer and reader, which live in the
// common HDF5 layer (common/hdf5_file.h).
#pragma once
#include "rodflow/common/hdf5_file.h"

namespace rodflow::analysis {

using Hdf5Writer = hdf5::Writer;
using Hdf5Reader = hdf5::Reader;

}  // namespace rodflow::analysis
