// Frame selection of `rodflow export --frames` (export/frame_selection.h): Python slice
// semantics (defaults, negative indices, clipping, steps), a single index, and the refusals.
#include "rodflow/export/frame_selection.h"

#include <gtest/gtest.h>

#include "rodflow/common/error.h"

namespace rodflow::exporting {
namespace {

using Frames = std::vector<std::size_t>;

Frames select(const std::string& slice, std::size_t frames) {
  return select_frames(parse_frame_slice(slice), frames, "t.h5");
}

TEST(FrameSelection, FollowsPythonSlices) {
  EXPECT_EQ(select("", 4), (Frames{0, 1, 2, 3}));
  EXPECT_EQ(select(":", 3), (Frames{0, 1, 2}));
  EXPECT_EQ(select("0:50:10", 50), (Frames{0, 10, 20, 30, 40}));
  EXPECT_EQ(select("2:", 5), (Frames{2, 3, 4}));
  EXPECT_EQ(select(":2", 5), (Frames{0, 1}));
  EXPECT_EQ(select("::2", 5), (Frames{0, 2, 4}));
  EXPECT_EQ(select("-2:", 5), (Frames{3, 4}));
  EXPECT_EQ(select(":-3", 5), (Frames{0, 1}));
  EXPECT_EQ(select("-100:100", 3), (Frames{0, 1, 2}));  // out-of-range bounds are clipped
  EXPECT_EQ(select("1:4:", 10), (Frames{1, 2, 3}));      // an empty step is 1
}

TEST(FrameSelection, ASingleIndexSelectsOneFrame) {
  EXPECT_EQ(select("3", 5), (Frames{3}));
  EXPECT_EQ(select("-1", 5), (Frames{4}));
  EXPECT_THROW(select("5", 5), UsageError);
  EXPECT_THROW(select("-6", 5), UsageError);
}

TEST(FrameSelection, RefusesBadSlicesNamingThem) {
  for (const char* bad : {"a:b", "1:2:0", "1:2:-1", "1:2:3:4", "1.5:"}) {
    try {
      select(bad, 10);
      ADD_FAILURE() << bad << " accepted";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--frames ") + bad), std::string::npos) << e.what();
    }
  }
  try {
    select("20:", 10);
    ADD_FAILURE() << "an empty selection accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("selects no frame of t.h5 (10 frames)"), std::string::npos) << e.what();
  }
}

TEST(FrameSelection, PrintsTheSliceAsTyped) {
  EXPECT_EQ(to_string(parse_frame_slice("1:9:2")), "1:9:2");
  EXPECT_EQ(to_string(parse_frame_slice(":5")), ":5");
  EXPECT_EQ(to_string(parse_frame_slice("7")), "7");
}

}  // namespace
}  // namespace rodflow::exporting
