// The typed HDF5 layer (common/hdf5_io.h, common/hdf5_file.h): every element type round-trips
// exactly through attributes, datasets and extendible datasets; both string layouts read back;
// enum datasets (h5py booleans) read as their integers; groups, hard links and attribute
// listings; failures are DataErrors naming the file.
#include "rodflow/common/hdf5_io.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "rodflow/common/error.h"
#include "rodflow/common/hdf5_file.h"
#include "test_util.h"

namespace rodflow::hdf5 {
namespace {

template <class T>
void expect_round_trip(const std::string& file, hid_t loc, const std::string& name, std::vector<T> values) {
  write_attribute<T>(file, loc, name, values);
  EXPECT_EQ(read_attribute<T>(file, loc, name), values) << name;
  write_dataset<T>(file, loc, name, values);
  EXPECT_EQ(read_dataset<T>(file, loc, name), values) << name;
}

TEST(Hdf5Io, TypedValuesRoundTripExactly) {
  test::TempDir dir;
  const std::string file = (dir / "t.h5").string();
  Handle f = create_file(file, file);
  expect_round_trip<double>(file, f.get(), "d", {0.1, -1e300, std::numeric_limits<double>::denorm_min()});
  expect_round_trip<std::int32_t>(file, f.get(), "i", {-7, 0, std::numeric_limits<std::int32_t>::max()});
  expect_round_trip<std::int64_t>(file, f.get(), "l", {std::numeric_limits<std::int64_t>::min(), 3});
  expect_round_trip<std::uint64_t>(file, f.get(), "u", {std::numeric_limits<std::uint64_t>::max()});
  expect_round_trip<std::uint8_t>(file, f.get(), "b", {0, 1, 255});
  write_scalar_attribute(file, f.get(), "s", 2.5);
  EXPECT_EQ(read_scalar_attribute<double>(file, f.get(), "s"), 2.5);
  write_attribute<double>(file, f.get(), "empty", {});
  EXPECT_TRUE(read_attribute<double>(file, f.get(), "empty").empty());
  write_string_attribute(file, f.get(), "nt", "null terminated");
  write_string_attribute(file, f.get(), "np", "padded", StringLayout::kNullPaddedUtf8);
  write_string_list_attribute(file, f.get(), "list", {"a", "", "ccc"});
  EXPECT_EQ(read_string_attribute(file, f.get(), "nt"), "null terminated");
  EXPECT_EQ(read_string_attribute(file, f.get(), "np"), "padded");
  EXPECT_EQ(read_string_list_attribute(file, f.get(), "list"), (std::vector<std::string>{"a", "", "ccc"}));
  const AttributeNames names = attribute_names(f.get());
  EXPECT_EQ(names.strings, (std::vector<std::string>{"list", "np", "nt"}));
  EXPECT_EQ(names.numbers.size(), 7u);  // b d empty i l s u
  EXPECT_THROW(read_attribute<double>(file, f.get(), "absent"), DataError);
}

TEST(Hdf5Io, ExtendibleDatasetGrowsRowByRow) {
  test::TempDir dir;
  const std::string file = (dir / "t.h5").string();
  {
    Handle f = create_file(file, file);
    auto d = ExtendibleDataset::create(file, f.get(), "rows", H5T_NATIVE_DOUBLE, {2, 3}, 1);
    for (int r = 0; r < 4; ++r) {
      std::vector<double> row(6);
      for (int i = 0; i < 6; ++i) row[i] = 10.0 * r + i;
      d.write_row(r, row.data());
    }
    auto s = ExtendibleDataset::create(file, f.get(), "scalar", H5T_NATIVE_INT64, {}, 0);
    for (std::int64_t r = 0; r < 3; ++r) s.write_row(r, &r);
  }
  Handle f = open_file(file, false, file);
  const auto d = ExtendibleDataset::open(file, f.get(), "rows", H5T_NATIVE_DOUBLE);
  EXPECT_EQ(d.rows(), 4u);
  EXPECT_EQ(d.row_values(), 6u);
  std::vector<double> row(6);
  d.read_row(2, row.data());
  EXPECT_EQ(row, (std::vector<double>{20, 21, 22, 23, 24, 25}));
  const auto s = ExtendibleDataset::open(file, f.get(), "scalar", H5T_NATIVE_INT64);
  EXPECT_EQ(s.read_first<std::int64_t>(3), (std::vector<std::int64_t>{0, 1, 2}));
}

TEST(Hdf5Io, EnumDatasetsReadAsIntegers) {
  // h5py stores booleans as an enum over int8 {FALSE = 0, TRUE = 1}.
  test::TempDir dir;
  const std::string file = (dir / "t.h5").string();
  Handle f = create_file(file, file);
  Handle type(H5Tenum_create(H5T_NATIVE_INT8), H5Tclose);
  const std::int8_t no = 0, yes = 1;
  H5Tenum_insert(type.get(), "FALSE", &no);
  H5Tenum_insert(type.get(), "TRUE", &yes);
  const hsize_t dims[1] = {3};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle set(H5Dcreate2(f.get(), "flags", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  const std::int8_t values[3] = {1, 0, 1};
  ASSERT_GE(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values), 0);
  EXPECT_EQ(read_dataset<double>(file, f.get(), "flags"), (std::vector<double>{1, 0, 1}));
}

TEST(Hdf5Io, GroupsLinksAndPathReader) {
  test::TempDir dir;
  const auto path = dir / "t.h5";
  {
    Writer w(path);
    w.dataset("/a/b/x", std::vector<double>{1, 2});
    w.attribute("/a", "note", "text");
    w.attribute("/a/b", "n", 3.0);
    w.scalar("/a/c/y", 4.0);
    w.close();
  }
  {
    Handle f = open_file(path, true, path.string());
    hard_link(path.string(), f.get(), "/a/b/x", "/z/x_again");
  }
  Reader r(path);
  EXPECT_TRUE(r.exists("/a/b/x"));
  EXPECT_FALSE(r.exists("/a/missing/x"));
  EXPECT_EQ(r.dataset("/z/x_again"), (std::vector<double>{1, 2}));
  EXPECT_EQ(r.scalar("/a/c/y"), 4.0);
  EXPECT_EQ(r.string_attribute("/a", "note"), "text");
  EXPECT_EQ(r.child_groups("/a"), (std::vector<std::string>{"b", "c"}));
  const auto text = r.attributes_as_text("/a", 1);
  EXPECT_EQ(text.at("note"), "text");
  EXPECT_EQ(text.at("b.n"), "3");
  EXPECT_FALSE(r.optional_dataset("/a/none").has_value());
  try {
    r.dataset("/a/none");
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": missing dataset /a/none");
  }
  EXPECT_THROW(Reader(dir / "absent.h5"), DataError);
}

}  // namespace
}  // namespace rodflow::hdf5
