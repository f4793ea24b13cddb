// The analysis file's columns and values, one list per group of the file (analysis_file.h):
// the writer, the reader and the CSV export all go through these lists, so that a column
// added here is written, read back and exported alike. Internal to analysis_file*.cpp.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rodflow/analysis/case_result.h"

namespace rodflow::analysis::file_columns {

using Column = std::pair<std::string, const std::vector<double>*>;

struct ProfileColumns {
  std::vector<Column> doubles;
  std::vector<std::pair<std::string, const std::vector<int>*>> ints;
  std::vector<std::pair<std::string, const std::vector<std::uint8_t>*>> flags;  // uint8 0/1
};

// The drift test's columns (drift_test.h): optional when reading (files written before it).
std::vector<Column> drift_columns(const Profiles& p);
ProfileColumns profile_columns(const Profiles& p);
std::vector<Column> orientation_columns(const OrientationResult& o);
std::vector<Column> transient_columns(const Transient& t);
std::vector<Column> transverse_columns(const TransverseProfile& t);
std::vector<std::pair<std::string, double>> zone_values(const ZoneResult& z);
std::vector<std::pair<std::string, double>> global_values(const GlobalResult& g);

}  // namespace rodflow::analysis::file_columns
