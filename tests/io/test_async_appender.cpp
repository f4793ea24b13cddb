// AsyncAppender: frames appended on the background thread read back in order and unchanged,
// and a writer error comes back to the caller.
#include "rodflow/io/async_appender.h"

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
