// Path-addressed HDF5 files for flat result tables (the analysis file): a writer that creates
// groups on demand and writes 1-D / scalar datasets and scalar attributes, and a reader of the
// same. Built on the typed layer (hdf5_io.h); errors are DataError naming the file and the object.
#pragma once
#include <cstdint>
#include <map>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rodflow/common/hdf5_io.h"

namespace rodflow::hdf5 {

class Writer {
 public:
  // Creates (truncates) the file.
  explicit Writer(const std::filesystem::path& path);
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Paths are absolute ("/profiles/z"); parent groups are created as needed.
  void group(const std::string& path);
  void dataset(const std::string& path, const std::vector<double>& values);
  void dataset(const std::string& path, const std::vector<int>& values);
  void dataset(const std::string& path, const std::vector<std::uint8_t>& values);
  void scalar(const std::string& path, double value);
  // Scalar attributes of the group object (created when missing); strings null-padded UTF-8.
  void attribute(const std::string& object, const std::string& name, double value);
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void attribute(const std::string& object, const std::string& name, const char* value) {
    attribute(object, name, std::string(value));
  }
  // A scalar 64-bit integer attribute (a count or an index that must read back as an integer).
  void integer_attribute(const std::string& object, const std::string& name, std::int64_t value);
  // Closes the file (flushing it); the destructor closes without reporting.
  void close();

 private:
  std::string name_;
  Handle file_;
};

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path);

  bool exists(const std::string& path) const;
  bool attribute_exists(const std::string& object, const std::string& name) const;
  // A 1-D or scalar dataset read as doubles.
  std::vector<double> dataset(const std::string& path) const;
  // The same, or nullopt when the dataset is absent; fails when it is not one-dimensional.
  std::optional<std::vector<double>> optional_dataset(const std::string& path) const;
  double scalar(const std::string& path) const;
  double attribute(const std::string& object, const std::string& name) const;
  std::string string_attribute(const std::string& object, const std::string& name) const;
  // Names of the number and string attributes of an object; of the groups below it.
  AttributeNames attribute_names(const std::string& object) const;
  std::vector<std::string> child_groups(const std::string& object) const;
  // Every attribute of object and (to depth levels) of its subgroups, as text keyed
  // "sub.group.name" relative to object (read_attribute_text).
  std::map<std::string, std::string> attributes_as_text(const std::string& object, int depth) const;
  // An attribute as text and number (read_attribute_text); nullopt when absent or unreadable.
  std::optional<AttributeText> attribute_text(const std::string& object, const std::string& name) const;
  const std::string& name() const { return name_; }
  hid_t id() const { return file_.get(); }

 private:
  Handle open_object(const std::string& object) const;
  std::string name_;
  Handle file_;
};

}  // namespace rodflow::hdf5
