// `render` as a farm node uses it: chunks, start/end, SIGTERM, and straight-to-video output.
#include <gtest/gtest.h>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

const std::string kShot = std::string(FRACALEIDO_TEST_DATA) + "/farm/fixtures/farm-24.yaml";
const std::string kLongShot = std::string(FRACALEIDO_SOURCE_DIR) + "/timelines/devils-hedron-flythrough.yaml";

std::vector<std::string> fileNames(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(RenderFarmFlags, ChunkIndexAndSizeRenderThatChunkOnly) {
  TempDir dir;
  const CommandResult result =
      runFracaleido("render " + kShot + " -o '" + (dir / "f_####.png").string() + "' --chunk-index 1 --chunk-size 6");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(fileNames(dir.path()), (std::vector<std::string>{"f_0006.png", "f_0007.png", "f_0008.png", "f_0009.png",
                                                             "f_0010.png", "f_0011.png"}));
  // The last chunk is clamped to the timeline: 24 frames in chunks of 10 -> 20..23.
  TempDir last;
  ASSERT_EQ(
      runFracaleido("render " + kShot + " -o '" + (last / "f_####.png").string() + "' --chunk-index 2 --chunk-size 10")
          .exitCode,
      0);
  EXPECT_EQ(fileNames(last.path()).size(), 4u);
}

TEST(RenderFarmFlags, BadChunksAndMixedSelectionsAreRefused) {
  TempDir dir;
  const std::string out = " -o '" + (dir / "f_####.png").string() + "'";
  struct Case {
    std::string flags, message;
  };
  const Case cases[] = {
      {"--chunk-index 4 --chunk-size 6",
       "fracaleido: error: --chunk-index: chunk 4 starts at frame 24, past the last frame (23)\n"},
      {"--chunk-index 1", "fracaleido: error: --chunk-index: give --chunk-index and --chunk-size together\n"},
      {"--chunk-index 0 --chunk-size 0", "fracaleido: error: --chunk-size: must be at least 1, got 0\n"},
      {"--frames 1 --chunk-index 0 --chunk-size 2",
       "fracaleido: error: --frames: give one of --frames, --chunk-index/--chunk-size or --start/--end\n"},
      {"--start 30", "fracaleido: error: --start: must be a frame of the timeline (0-23), got 30\n"},
      {"--start 5 --end 4", "fracaleido: error: --end: must not be before --start (5), got 4\n"},
  };
  for (const Case& c : cases) {
    const CommandResult result = runFracaleido("render " + kShot + out + " " + c.flags);
    EXPECT_EQ(result.exitCode, 2) << c.flags;
    EXPECT_EQ(result.err, c.message) << c.flags;
  }
  EXPECT_EQ(fileCount(dir.path()), 0u);
}

TEST(RenderFarmFlags, EndPastTheTimelineIsClampedWithANote) {
  TempDir dir;
  const CommandResult result =
      runFracaleido("render " + kShot + " -o '" + (dir / "f_####.png").string() + "' --start 20 --end 80");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err, "--end 80 is past the last frame; rendering to frame 23\n");
  EXPECT_EQ(fileNames(dir.path()), (std::vector<std::string>{"f_0020.png", "f_0021.png", "f_0022.png", "f_0023.png"}));
}

TEST(RenderFarmFlags, SigtermStopsAfterTheFrameInFlightAndDiesByTheSignal) {
  TempDir dir;
  const std::string pattern = (dir / "f_####.png").string();
  // Start a long render, wait for its first frame, then SIGTERM it; report its exit status.
  const std::string script = "sh -c '" + std::string(FRACALEIDO_BINARY) + " render " + kLongShot + " -o \"" + pattern +
                             "\" --resolution 64x36 > /dev/null 2>&1 & pid=$!; "
                             "while [ ! -e " +
                             (dir / "f_0000.png").string() +
                             " ]; do sleep 0.01; done; "
                             "kill -TERM $pid; wait $pid; echo $?'";
  FILE* pipe = ::popen(script.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[64] = {};
  ASSERT_NE(std::fgets(line, sizeof line, pipe), nullptr);
  ::pclose(pipe);
  EXPECT_EQ(std::string(line), "143\n") << "128 + SIGTERM: killed by the signal, not a failure exit";
  const std::vector<std::string> names = fileNames(dir.path());
  EXPECT_GE(names.size(), 1u);
  EXPECT_LT(names.size(), 240u) << "it stopped early";
  for (const std::string& name : names) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
  // Frames are consecutive from 0: each finished frame was written, none half-way.
  for (size_t i = 0; i < names.size(); ++i) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "f_%04zu.png", i);
    EXPECT_EQ(names[i], expected);
  }
  // --resume then completes the set from where it stopped.
  const CommandResult resumed =
      runFracaleido("render " + kLongShot + " -o '" + pattern + "' --resolution 64x36 --frames 0-239:40 --resume");
  EXPECT_EQ(resumed.exitCode, 0) << resumed.err;
}

TEST(RenderFarmFlags, RenderStraightToVideo) {
  TempDir dir;
  const std::string video = (dir / "shot.mp4").string();
  const CommandResult result = runFracaleido("render " + kShot + " -o " + video);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(fileNames(dir.path()), std::vector<std::string>{"shot.mp4"});
  FILE* probe = ::popen(("ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,width,height,nb_frames,"
                         "r_frame_rate,color_transfer -of csv=p=0 " +
                         video)
                            .c_str(),
                        "r");
  ASSERT_NE(probe, nullptr);
  char line[256] = {};
  ASSERT_NE(std::fgets(line, sizeof line, probe), nullptr);
  ::pclose(probe);
  EXPECT_EQ(std::string(line), "h264,64,36,bt709,24/1,24\n");  // ffprobe prints in its own field order
  // An existing video is not replaced without --overwrite.
  const CommandResult again = runFracaleido("render " + kShot + " -o " + video);
  EXPECT_EQ(again.exitCode, 2);
  EXPECT_EQ(again.err, "fracaleido: error: -o: '" + video + "' already exists: give --overwrite to replace it\n");
  EXPECT_EQ(runFracaleido("render " + kShot + " -o " + video + " --overwrite").exitCode, 0);
}

}  // namespace fracaleido::testing
