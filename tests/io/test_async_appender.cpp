// AsyncAppender: frames appended on the background thread read back in order and unchanged
// (also compressed on packer threads, read back through HDF5's own filters), and a
// writer error comes back to the caller.
#include "rodflow/io/async_appender.h"

#include <cmath>

#include "rodflow/common/error.h"
#include "test_util.h"

namespace rodflow::io {
namespace {

schema::TrajectoryHeader small_header() {
  schema::TrajectoryHeader h;
  h.id = {1, 2, 3};
  h.species = {0, 0, 0};
  h.mass = {1, 1, 1};
  h.inertia.assign(9, 0.1);
  h.templates = {geometry::make_clump_template(1.0)};
  h.observables = {"kinetic_energy"};
  return h;
}

TEST(AsyncAppender, FramesArriveInOrder) {
  test::TempDir dir;
  const auto h = small_header();
  {
    schema::TrajectoryWriter writer(dir / "t.h5", h);
    AsyncAppender appender(writer, h);
    schema::Frame f;
    f.resize(h);
    for (int k = 0; k < 50; ++k) {
      f.step = k;
      f.time = 0.5 * k;
      f.box_edges = {1, 1, 1};
      for (std::size_t i = 0; i < f.position.size(); ++i) f.position[i] = k + 0.01 * static_cast<double>(i);
      f.observables[0] = -k;
      appender.push(f);  // f comes back as another buffer: every value is set again above
    }
    appender.drain();
    EXPECT_EQ(writer.frames(), 50u);
  }
  schema::TrajectoryReader r(dir / "t.h5");
  ASSERT_EQ(r.frames(), 50u);
  for (int k = 0; k < 50; ++k) {
    const schema::Frame f = r.read(k);
    EXPECT_EQ(f.step, k);
    EXPECT_EQ(f.position[4], k + 0.04);
    EXPECT_EQ(f.observables[0], -k);
  }
}

TEST(AsyncAppender, PackersWriteTheValuesOfTheWritersOwnCompression) {
  test::TempDir dir;
  const auto h = small_header();
  for (int packers : {0, 3}) {
    schema::WriteOptions w;
    w.gzip_level = 1;
    schema::TrajectoryWriter writer(dir / ("t" + std::to_string(packers) + ".h5"), h, w);
    AsyncAppender appender(writer, h, 2, packers);
    schema::Frame f;
    f.resize(h);
    for (int k = 0; k < 40; ++k) {
      f.step = k;
      f.time = 0.5 * k;
      f.box_edges = {1, 1, 1};
      for (std::size_t i = 0; i < f.position.size(); ++i) f.position[i] = std::sin(k + 0.3 * static_cast<double>(i));
      for (std::size_t i = 0; i < f.velocity.size(); ++i) f.velocity[i] = k * 0.001 * static_cast<double>(i);
      f.observables[0] = -k;
      appender.push(f);
    }
    appender.drain();
  }
  schema::TrajectoryReader a(dir / "t0.h5"), b(dir / "t3.h5");
  ASSERT_EQ(b.frames(), 40u);
  for (std::size_t k = 0; k < 40; ++k) {
    const schema::Frame x = a.read(k), y = b.read(k);
    EXPECT_EQ(x.position, y.position);
    EXPECT_EQ(x.velocity, y.velocity);
    EXPECT_EQ(x.orientation, y.orientation);
  }
  // Compressed both times: the packed rows are no larger than a tenth more than HDF5's own.
  EXPECT_LT(static_cast<double>(std::filesystem::file_size(dir / "t3.h5")),
            1.1 * static_cast<double>(std::filesystem::file_size(dir / "t0.h5")));
}

TEST(AsyncAppender, WriterErrorsReachTheCaller) {
  test::TempDir dir;
  const auto h = small_header();
  schema::TrajectoryWriter writer(dir / "t.h5", h);
  AsyncAppender appender(writer, h);
  schema::Frame f;
  f.resize(h);
  f.position[0] = std::nan("");  // the writer refuses non-finite values
  appender.push(f);
  EXPECT_THROW(appender.drain(), DataError);
}

}  // namespace
}  // namespace rodflow::io
