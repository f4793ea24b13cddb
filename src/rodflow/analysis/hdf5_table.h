// A small HDF5 writer and reader for the analysis file (DESIGN.md §8 "Analysis file"): groups,
// 1-D datasets of doubles or int32, scalar datasets, and scalar double / string attributes.
// The trajectory schema's helpers are private to schema/h5md_file.cpp; this one is for flat
// result tables only. Errors are DataError naming the file and the object.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rodflow::analysis {

class Hdf5Writer {
 public:
  // Creates (truncates) the file.
  explicit Hdf5Writer(const std::filesystem::path& path);
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  // Paths are absolute ("/profiles/z"); parent groups are created as needed.
  void group(const std::string& path);
  void dataset(const std::string& path, const std::vector<double>& values);
  void dataset(const std::string& path, const std::vector<int>& values);
  void scalar(const std::string& path, double value);
  void attribute(const std::string& object, const std::string& name, double value);
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void close();

 private:
  long long file_ = -1;
  std::string name_;
};

class Hdf5Reader {
 public:
  explicit Hdf5Reader(const std::filesystem::path& path);
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  bool exists(const std::string& path) const;
  // A 1-D or scalar dataset read as doubles.
  std::vector<double> dataset(const std::string& path) const;
  double scalar(const std::string& path) const;
  double attribute(const std::string& object, const std::string& name) const;
  std::string string_attribute(const std::string& object, const std::string& name) const;

 private:
  long long file_ = -1;
  std::string name_;
};

}  // namespace rodflow::analysis
