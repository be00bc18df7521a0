// Image-sequence names: parsing, padding, which frames a folder holds, leftover temporaries.
#include <fstream>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "output/atomic_file.h"
#include "output/frame_pattern.h"
#include "scratch_dir.h"

namespace fracaleido::output {
namespace {

using testing::ScratchDir;

std::string usageErrorOf(const std::string& pattern) {
  try {
    FramePattern::parse(pattern);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

void touch(const std::filesystem::path& path) { std::ofstream(path) << "x"; }

TEST(FramePattern, HashesPadToTheirCount) {
  const FramePattern pattern = FramePattern::parse("out/f_####.exr");
  EXPECT_EQ(pattern.pathFor(12), std::filesystem::path("out/f_0012.exr"));
  EXPECT_EQ(pattern.pathFor(0), std::filesystem::path("out/f_0000.exr"));
  EXPECT_EQ(pattern.pathFor(123456), std::filesystem::path("out/f_123456.exr")) << "wider numbers take more digits";
  EXPECT_EQ(pattern.folder(), std::filesystem::path("out"));
  EXPECT_EQ(pattern.text(), "out/f_####.exr");
  EXPECT_EQ(FramePattern::parse("#.png").pathFor(7), std::filesystem::path("./7.png"));
}

TEST(FramePattern, PrintfFormsPadLikePrintf) {
  EXPECT_EQ(FramePattern::parse("out/f_%04d.exr").pathFor(12), std::filesystem::path("out/f_0012.exr"));
  EXPECT_EQ(FramePattern::parse("f.%06d.tif").pathFor(5), std::filesystem::path("./f.000005.tif"));
  EXPECT_EQ(FramePattern::parse("f%d.png").pathFor(5), std::filesystem::path("./f5.png"));
  // A percent sign that is not a frame field is part of the name.
  EXPECT_EQ(FramePattern::parse("50%_##.png").pathFor(3), std::filesystem::path("./50%_03.png"));
}

TEST(FramePattern, BareFileNameLivesInTheCurrentFolder) {
  EXPECT_EQ(FramePattern::parse("f_###.jpg").folder(), std::filesystem::path("."));
}

TEST(FramePattern, RefusesNoFieldOrSeveral) {
  EXPECT_EQ(usageErrorOf("out/f.exr"),
            "fracaleido: error: -o: an image sequence needs a frame number in the file name (#### or %04d), got "
            "'out/f.exr'");
  EXPECT_EQ(usageErrorOf("out/f_##_##.exr"),
            "fracaleido: error: -o: expected one frame number field (#### or %04d) in the file name, got 2 in "
            "'out/f_##_##.exr'");
  EXPECT_EQ(usageErrorOf("f_%04d_####.exr"),
            "fracaleido: error: -o: expected one frame number field (#### or %04d) in the file name, got 2 in "
            "'f_%04d_####.exr'");
  EXPECT_EQ(usageErrorOf("shot_####/f.exr"),
            "fracaleido: error: -o: the frame number (#### or %04d) must be in the file name, not the folder: "
            "'shot_####/f.exr'");
}

TEST(FramePattern, ExistingFramesAreTheFinalFilesOfThisPatternOnly) {
  ScratchDir dir;
  const FramePattern pattern = FramePattern::parse((dir / "f_####.exr").string());
  EXPECT_TRUE(pattern.existingFrames().empty());
  for (const char* name :
       {"f_0012.exr", "f_0003.exr", "f_10000.exr",
        // not frames of this pattern:
        "f_12.exr", "f_00012.exr", "f_0004.png", "g_0005.exr", "f_0006.exr.bak", "f_00a7.exr", "f_0008.tmp-abc123.exr"})
    touch(dir / name);
  std::filesystem::create_directory(dir / "f_0009.exr");  // a folder is not a frame
  EXPECT_EQ(pattern.existingFrames(), (std::vector<int>{3, 12, 10000}));
}

TEST(FramePattern, MissingFolderHoldsNoFrames) {
  ScratchDir dir;
  const FramePattern pattern = FramePattern::parse((dir / "absent" / "f_####.exr").string());
  EXPECT_TRUE(pattern.existingFrames().empty());
  EXPECT_TRUE(pattern.leftoverTemporaries().empty());
}

TEST(FramePattern, LeftoverTemporariesAreThoseAnAtomicFileOfThisPatternWouldMake) {
  ScratchDir dir;
  const FramePattern pattern = FramePattern::parse((dir / "f_####.exr").string());
  // What the writer really names its temporaries.
  const std::filesystem::path real = temporarySibling(pattern.pathFor(8), "k3x9q2");
  touch(real);
  touch(dir / "f_0002.tmp-zz.exr");
  for (const char* name :
       {"f_0002.exr", "g_0002.tmp-zz.exr", "f_0002.tmp-zz.png", "f_2.tmp-zz.exr", "f_0002.tmp-.exr", "notes.tmp-1.txt"})
    touch(dir / name);
  EXPECT_EQ(pattern.leftoverTemporaries(), (std::vector<std::filesystem::path>{dir / "f_0002.tmp-zz.exr", real}));
  EXPECT_EQ(pattern.existingFrames(), (std::vector<int>{2}));
}

TEST(FramePattern, LeftoverTemporariesOfSomeFramesOnly) {
  ScratchDir dir;
  const FramePattern pattern = FramePattern::parse((dir / "f_##.png").string());
  for (int frame : {1, 2, 3}) touch(temporarySibling(pattern.pathFor(frame), "abc"));
  EXPECT_EQ(pattern.leftoverTemporaries({2, 3, 9}),
            (std::vector<std::filesystem::path>{dir / "f_02.tmp-abc.png", dir / "f_03.tmp-abc.png"}));
  EXPECT_EQ(pattern.leftoverTemporaries().size(), 3u);
}

TEST(FramePattern, TemporariesOfAPatternWithDotsInTheName) {
  ScratchDir dir;
  const FramePattern pattern = FramePattern::parse((dir / "shot.%03d.beauty.exr").string());
  const std::filesystem::path real = temporarySibling(pattern.pathFor(4), "q1w2e3");
  EXPECT_EQ(real.filename(), "shot.004.beauty.tmp-q1w2e3.exr");
  touch(real);
  EXPECT_EQ(pattern.leftoverTemporaries(), (std::vector<std::filesystem::path>{real}));
}

}  // namespace
}  // namespace fracaleido::output
