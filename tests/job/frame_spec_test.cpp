// --frames SPEC: the forms, sorting and de-duplication, and every message.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "job/frame_spec.h"

namespace fracaleido::job {
namespace {

std::string errorOf(const std::string& spec, int frames = 48) {
  try {
    parseFrameSpec(spec, frames);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FrameSpec, EveryForm) {
  EXPECT_EQ(parseFrameSpec("12", 48), (std::vector<int>{12}));
  EXPECT_EQ(parseFrameSpec("3-6", 48), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(parseFrameSpec("0-20:10", 48), (std::vector<int>{0, 10, 20}));
  EXPECT_EQ(parseFrameSpec("0-25:10", 48), (std::vector<int>{0, 10, 20})) << "the step need not land on the end";
  EXPECT_EQ(parseFrameSpec("9,1,5-6", 48), (std::vector<int>{1, 5, 6, 9})) << "sorted";
  EXPECT_EQ(parseFrameSpec("1-3,2-4, 3", 48), (std::vector<int>{1, 2, 3, 4})) << "each frame once; a space is fine";
  EXPECT_EQ(parseFrameSpec("47", 48), (std::vector<int>{47}));
  EXPECT_EQ(parseFrameSpec("0-0", 1), (std::vector<int>{0}));
}

TEST(FrameSpec, MessagesNameTheFlagAndTheProblem) {
  EXPECT_EQ(errorOf(""),
            "fracaleido: error: --frames: expected frames such as 12, 0-47, 0-239:10 or 1,5,10-20, got nothing");
  EXPECT_EQ(
      errorOf("1,,2"),
      "fracaleido: error: --frames: expected frames such as 12, 0-47, 0-239:10 or 1,5,10-20, got an empty part in "
      "'1,,2'");
  EXPECT_EQ(errorOf("a-5"), "fracaleido: error: --frames: expected a frame number (0 or more), got 'a' in 'a-5'");
  EXPECT_EQ(errorOf("-5"), "fracaleido: error: --frames: expected a frame number (0 or more), got '' in '-5'");
  EXPECT_EQ(errorOf("5-"), "fracaleido: error: --frames: expected a frame number (0 or more), got '' in '5-'");
  EXPECT_EQ(errorOf("10-5"), "fracaleido: error: --frames: the range '10-5' runs backwards (write 5-10)");
  EXPECT_EQ(errorOf("0-10:0"), "fracaleido: error: --frames: a step must be at least 1, got 0 in '0-10:0'");
  EXPECT_EQ(errorOf("5:2"), "fracaleido: error: --frames: a step needs a range (A-B:STEP), got '5:2'");
  EXPECT_EQ(errorOf("40-48"), "fracaleido: error: --frames: frame 48 is past the last frame of the timeline (47)");
  EXPECT_EQ(errorOf("1.5"), "fracaleido: error: --frames: expected a frame number (0 or more), got '1.5' in '1.5'");
}

TEST(FrameSpec, DescribeFramesIsShort) {
  EXPECT_EQ(describeFrames({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(describeFrames({0, 10, 20, 30}), "0-30:10");
  EXPECT_EQ(describeFrames({1, 5, 10, 11, 12}), "1,5,10-12");
  EXPECT_EQ(describeFrames({4, 6}), "4,6");
  EXPECT_EQ(describeFrames({}), "");
  // What describeFrames writes, parseFrameSpec reads back.
  const std::vector<int> frames = {0, 2, 4, 6, 7, 9, 30, 31, 32, 40};
  EXPECT_EQ(parseFrameSpec(describeFrames(frames), 48), frames);
}

}  // namespace
}  // namespace fracaleido::job
