#include "output/video_writer.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "scratch_dir.h"
#include "video_test_support.h"

namespace fracaleido::output {
namespace {

using testing::ScratchDir;

constexpr int kWidth = 64;
constexpr int kHeight = 36;
constexpr int kFrames = 12;

VideoOptions smallVideo() {
  VideoOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.fps = 24;
  options.preset = std::nullopt;
  options.comment = "Fracaleido test; timeline 0123456789abcdef";
  return options;
}

void writeVideo(const std::filesystem::path& path, const VideoOptions& options, int frames = kFrames) {
  VideoWriter writer(path, options);
  for (int i = 0; i < frames; ++i) writer.pushFrame(testing::gradientFrame(options.width, options.height, i));
  writer.finish();
}

// ---- ffprobe: codec, size, frame count, rate and colour tags per container -------------------

struct ContainerCase {
  const char* file;
  std::optional<VideoCodec> codec;
  std::map<std::string, std::string> expected;
};

class VideoProbeTest : public ::testing::TestWithParam<ContainerCase> {};

TEST_P(VideoProbeTest, FfprobeSeesTheRightStream) {
  ScratchDir dir;
  VideoOptions options = smallVideo();
  options.codec = GetParam().codec;
  writeVideo(dir / GetParam().file, options);
  EXPECT_EQ(dir.names(), std::vector<std::string>{GetParam().file});  // no temporary left

  std::map<std::string, std::string> seen = testing::probe(dir / GetParam().file);
  EXPECT_EQ(seen.count("error"), 0u) << seen.at("error");
  std::map<std::string, std::string> expected = {{"width", "64"},
                                                 {"height", "36"},
                                                 {"r_frame_rate", "24/1"},
                                                 {"nb_read_frames", "12"},
                                                 {"color_primaries", "bt709"},
                                                 {"color_transfer", "bt709"}};
  for (const auto& [key, value] : GetParam().expected) expected[key] = value;
  for (const auto& [key, value] : expected) {
    ASSERT_TRUE(seen.count(key)) << key << " missing from ffprobe's output";
    EXPECT_EQ(seen.at(key), value) << key;
  }
  const std::string comment = seen.count("TAG:comment") ? seen.at("TAG:comment") : seen["TAG:COMMENT"];  // Matroska
  EXPECT_EQ(comment, "Fracaleido test; timeline 0123456789abcdef");
}

INSTANTIATE_TEST_SUITE_P(Containers, VideoProbeTest,
                         ::testing::Values(ContainerCase{"film.mp4",
                                                         std::nullopt,
                                                         {{"codec_name", "h264"},
                                                          {"profile", "High"},
                                                          {"pix_fmt", "yuv420p"},
                                                          {"color_range", "tv"},
                                                          {"color_space", "bt709"},
                                                          {"format_name", "mov,mp4,m4a,3gp,3g2,mj2"}}},
                                           ContainerCase{"master.mov",
                                                         std::nullopt,
                                                         {{"codec_name", "prores"},
                                                          {"codec_tag_string", "apch"},
                                                          {"profile", "HQ"},
                                                          {"pix_fmt", "yuv422p10le"},
                                                          {"color_range", "tv"},
                                                          {"color_space", "bt709"}}},
                                           ContainerCase{"master4444.mov",
                                                         VideoCodec::ProRes4444,
                                                         {{"codec_name", "prores"},
                                                          {"codec_tag_string", "ap4h"},
                                                          {"profile", "4444"},
                                                          {"color_range", "tv"},
                                                          {"color_space", "bt709"}}},
                                           ContainerCase{"archive.mkv",
                                                         std::nullopt,
                                                         {{"codec_name", "ffv1"},
                                                          {"pix_fmt", "gbrp16le"},
                                                          {"color_range", "pc"},
                                                          {"color_space", "gbr"},
                                                          {"format_name", "matroska,webm"}}}),
                         [](const ::testing::TestParamInfo<ContainerCase>& param) {
                           std::string name = param.param.file;
                           for (char& c : name)
                             if (c == '.') c = '_';
                           return name;
                         });

TEST(VideoWriter, SrgbFramesAreTaggedWithTheSrgbTransfer) {
  ScratchDir dir;
  VideoOptions options = smallVideo();
  options.encoding = DisplayEncoding::Srgb;
  writeVideo(dir / "srgb.mp4", options, 2);
  EXPECT_EQ(testing::probe(dir / "srgb.mp4")["color_transfer"], "iec61966-2-1");
}

TEST(VideoWriter, NtscRatesAreExactFractions) {
  ScratchDir dir;
  VideoOptions options = smallVideo();
  options.fps = 29.97;
  writeVideo(dir / "ntsc.mp4", options, 3);
  EXPECT_EQ(testing::probe(dir / "ntsc.mp4")["r_frame_rate"], "30000/1001");
}

// ---- FFV1 is lossless at 16 bits -------------------------------------------------------------

TEST(VideoWriter, Ffv1KeepsEvery16BitCode) {
  ScratchDir dir;
  writeVideo(dir / "lossless.mkv", smallVideo(), 3);
  int index = 0;
  const int decoded = testing::decodeFrames(dir / "lossless.mkv", [&](const AVFrame& frame) {
    ASSERT_EQ(frame.format, AV_PIX_FMT_GBRP16LE);
    const DisplayFrame source = testing::gradientFrame(kWidth, kHeight, index++);
    int mismatches = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        // Planar G, B, R.
        const int planeOf[3] = {2, 0, 1};
        for (int c = 0; c < 3; ++c) {
          const auto* row = reinterpret_cast<const uint16_t*>(frame.data[planeOf[c]] + y * frame.linesize[planeOf[c]]);
          const auto expected = static_cast<uint16_t>(source.rgb[size_t((y * kWidth + x) * 3 + c)] * 65535.0f + 0.5f);
          mismatches += row[x] != expected;
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << "frame " << index - 1;
  });
  EXPECT_EQ(decoded, 3);
}

// ---- Options refused before any work -----------------------------------------------------------

std::string refusal(const std::filesystem::path& path, const VideoOptions& options) {
  try {
    checkVideoOptions(path, options);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CheckVideoOptions, NamesTheFlagAndWhatWouldWork) {
  VideoOptions options = smallVideo();
  EXPECT_EQ(refusal("film.mp4", options), "accepted");
  EXPECT_EQ(refusal("film.avi", options),
            "fracaleido: error: -o: unsupported video extension '.avi' (expected .mp4, .mov or .mkv)");
  options.codec = VideoCodec::Ffv1;
  EXPECT_EQ(refusal("film.mp4", options), "fracaleido: error: --codec: ffv1 does not go in .mp4 (.mp4 takes h264)");
  options.codec = VideoCodec::H264;
  EXPECT_EQ(refusal("film.mkv", options), "accepted");
  options.codec = std::nullopt;
  options.crf = 20;
  EXPECT_EQ(refusal("film.mov", options), "fracaleido: error: --crf: is for H.264, not prores_hq");
  options.crf = 52;
  EXPECT_EQ(refusal("film.mp4", options), "fracaleido: error: --crf: must be between 0 (lossless) and 51, got 52");
  options.crf = std::nullopt;
  options.preset = "veryslwo";
  EXPECT_EQ(refusal("film.mp4", options),
            "fracaleido: error: --preset: unknown x264 preset 'veryslwo' (did you mean 'veryslow'?) (expected "
            "ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, veryslow, placebo)");
  options.preset = std::nullopt;
  options.width = 65;
  EXPECT_EQ(refusal("film.mp4", options),
            "fracaleido: error: -o: H.264 (4:2:0) needs an even width and height, got 65x36");
  EXPECT_EQ(refusal("film.mov", options), "fracaleido: error: -o: ProRes 422 needs an even width, got 65x36");
  options.codec = VideoCodec::ProRes4444;
  EXPECT_EQ(refusal("film.mov", options), "accepted");
  options.fps = 0;
  EXPECT_EQ(refusal("film.mkv", smallVideo()), "accepted");
  EXPECT_EQ(refusal("film.mov", options), "fracaleido: error: --fps: must be above 0 and at most 1000, got 0");
}

TEST(ParseVideoCodec, KnowsTheFourNamesAndSuggests) {
  EXPECT_EQ(parseVideoCodec("h264"), VideoCodec::H264);
  EXPECT_EQ(parseVideoCodec("prores_hq"), VideoCodec::ProRes422Hq);
  EXPECT_EQ(parseVideoCodec("prores_4444"), VideoCodec::ProRes4444);
  EXPECT_EQ(parseVideoCodec("ffv1"), VideoCodec::Ffv1);
  try {
    parseVideoCodec("h246");
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "fracaleido: error: --codec: unknown codec 'h246' (did you mean 'h264'?) (expected h264, prores_hq, "
                 "prores_4444, ffv1)");
  }
}

// ---- Nothing half-written under the final name ------------------------------------------------

TEST(VideoWriter, WritesUnderATemporaryNameUntilFinished) {
  ScratchDir dir;
  VideoWriter writer(dir / "film.mp4", smallVideo());
  writer.pushFrame(testing::gradientFrame(kWidth, kHeight, 0));
  const std::vector<std::string> during = dir.names();
  ASSERT_EQ(during.size(), 1u);
  EXPECT_EQ(during[0].rfind("film.tmp-", 0), 0u) << during[0];
  EXPECT_EQ(during[0].substr(during[0].size() - 4), ".mp4");
  writer.finish();
  EXPECT_EQ(dir.names(), std::vector<std::string>{"film.mp4"});
  EXPECT_EQ(writer.framesPushed(), 1);
}

TEST(VideoWriter, AnAbandonedEncodeLeavesNothing) {
  ScratchDir dir;
  {
    VideoWriter writer(dir / "film.mov", smallVideo());
    for (int i = 0; i < 5; ++i) writer.pushFrame(testing::gradientFrame(kWidth, kHeight, i));
  }  // no finish(): a failed render, say
  EXPECT_TRUE(dir.names().empty());
}

TEST(VideoWriter, AFrameOfTheWrongSizeIsAnInternalErrorAndLeavesNothing) {
  ScratchDir dir;
  {
    VideoWriter writer(dir / "film.mp4", smallVideo());
    writer.pushFrame(testing::gradientFrame(kWidth, kHeight, 0));
    EXPECT_THROW(writer.pushFrame(testing::gradientFrame(32, 18, 1)), InternalError);
  }
  EXPECT_TRUE(dir.names().empty());
}

TEST(VideoWriter, AMissingFolderIsAFailure) {
  ScratchDir dir;
  EXPECT_THROW(VideoWriter(dir / "missing" / "film.mp4", smallVideo()), Failure);
  EXPECT_TRUE(dir.names().empty());
}

}  // namespace
}  // namespace fracaleido::output
