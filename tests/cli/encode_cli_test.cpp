// `fracaleido encode`: an existing sequence (as a farm leaves it) into a video. The sequences
// are written here with OpenImageIO, so no device is needed; ffprobe and libav's decoders are
// the clients of the result.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../audio/test_tones.h"
#include "../output/video_test_support.h"
#include "audio/audio_file.h"
#include "run_command.h"

namespace fracaleido::testing {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 36;
const std::string kNoOcio = "env -u OCIO";
const std::string kStudio = std::string(FRACALEIDO_TEST_DATA) + "/color/fixtures/studio_acescg.ocio";

// For /bin/sh (no paths with quotes in these tests).
std::string shellQuoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// A flat scene-linear frame as our EXRs hold it: premultiplied RGBA plus the colour-space tag.
void writeExr(const std::filesystem::path& path, float linear, float alpha = 1.0f,
              const std::string& colorSpace = "lin_rec709", int width = kWidth, double fps = 0) {
  OIIO::ImageSpec spec(width, kHeight, 4, OIIO::TypeDesc::HALF);
  spec.channelnames = {"R", "G", "B", "A"};
  spec.alpha_channel = 3;
  if (!colorSpace.empty()) spec.attribute("fracaleido:colorSpace", colorSpace);
  if (fps > 0) spec.attribute("fracaleido:fps", OIIO::TypeDesc::DOUBLE, &fps);
  std::vector<float> rgba;
  for (size_t i = 0; i < spec.image_pixels(); ++i)
    rgba.insert(rgba.end(), {linear * alpha, linear * alpha, linear * alpha, alpha});
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out && out->open(path.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, rgba.data()) &&
              out->close());
}

// A flat display-referred 8-bit PNG, tagged as our PNGs are.
void writePng(const std::filesystem::path& path, uint8_t code, const std::string& fps = "") {
  OIIO::ImageSpec spec(kWidth, kHeight, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("fracaleido:colorSpace", "sRGB - Display");
  if (!fps.empty()) spec.attribute("fracaleido:fps", fps);
  const std::vector<uint8_t> pixels(spec.image_pixels() * 3, code);
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out && out->open(path.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) &&
              out->close());
}

// Frame i of `frames` as a 16-bit code, from FFV1's planar G B R (lossless: exactly what was encoded).
std::vector<int> greenCodes(const std::filesystem::path& video) {
  std::vector<int> codes;
  output::testing::decodeFrames(video, [&](const AVFrame& frame) {
    EXPECT_EQ(frame.format, AV_PIX_FMT_GBRP16LE);
    codes.push_back(reinterpret_cast<const uint16_t*>(frame.data[0])[kWidth / 2]);
  });
  return codes;
}

TEST(Encode, ExrSequenceToH264ThroughTheRec1886Display) {
  TempDir dir;
  for (int i = 0; i < 8; ++i)
    writeExr(dir / ("f_" + std::string(i < 10 ? "000" : "00") + std::to_string(i) + ".exr"), 0.18f);
  const CommandResult result = runFracaleido(
      "encode " + shellQuoted(dir / "f_####.exr") + " -o " + shellQuoted(dir / "film.mp4") + " --fps 24", kNoOcio);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(
      result.out.starts_with("wrote " + (dir / "film.mp4").string() + " (8 frames 0-7, 64x36, h264, 24 fps) in "))
      << result.out;
  std::map<std::string, std::string> seen = output::testing::probe(dir / "film.mp4");
  EXPECT_EQ(seen["codec_name"], "h264");
  EXPECT_EQ(seen["nb_read_frames"], "8");
  EXPECT_EQ(seen["r_frame_rate"], "24/1");
  EXPECT_EQ(seen["color_transfer"], "bt709");
  EXPECT_EQ(seen["color_space"], "bt709");
  EXPECT_EQ(seen["color_range"], "tv");
  EXPECT_EQ(seen["TAG:comment"], "Fracaleido 0.1.0; encoded from " + (dir / "f_####.exr").string());
}

TEST(Encode, ExrFramesGoThroughTheDisplayTransformOnce) {
  TempDir dir;
  writeExr(dir / "f_0000.exr", 0.18f);
  writeExr(dir / "f_0001.exr", 0.5f, 0.5f);  // half coverage over black: 0.25 of light
  ASSERT_EQ(runFracaleido("encode " + shellQuoted(dir / "f_%04d.exr") + " -o " + shellQuoted(dir / "a.mkv"), kNoOcio)
                .exitCode,
            0);
  const std::vector<int> rec1886 = greenCodes(dir / "a.mkv");
  ASSERT_EQ(rec1886.size(), 2u);
  // Rec.1886 / Standard is the inverse of gamma 2.4; the EXR's half precision costs a few codes.
  EXPECT_NEAR(rec1886[0], std::pow(0.18f, 1 / 2.4f) * 65535, 40);
  EXPECT_NEAR(rec1886[1], std::pow(0.25f, 1 / 2.4f) * 65535, 40);

  const CommandResult srgb = runFracaleido(
      "encode " + shellQuoted(dir / "f_%04d.exr") + " -o " + shellQuoted(dir / "b.mkv") + " --display sRGB", kNoOcio);
  ASSERT_EQ(srgb.exitCode, 0) << srgb.err;
  EXPECT_NEAR(greenCodes(dir / "b.mkv")[0], 0.461356 * 65535, 40);
  EXPECT_EQ(output::testing::probe(dir / "b.mkv")["color_transfer"], "iec61966-2-1");
}

TEST(Encode, PngFramesAreTakenAsTheyAre) {
  TempDir dir;
  for (int i = 0; i < 3; ++i) writePng(dir / ("p_00" + std::to_string(i) + ".png"), static_cast<uint8_t>(100 + i));
  ASSERT_EQ(
      runFracaleido("encode " + shellQuoted(dir / "p_###.png") + " -o " + shellQuoted(dir / "p.mkv"), kNoOcio).exitCode,
      0);
  EXPECT_EQ(greenCodes(dir / "p.mkv"), (std::vector<int>{100 * 257, 101 * 257, 102 * 257}));  // v/255 as 16 bits
  EXPECT_EQ(output::testing::probe(dir / "p.mkv")["color_transfer"], "iec61966-2-1");         // they say sRGB - Display

  const CommandResult display = runFracaleido(
      "encode " + shellQuoted(dir / "p_###.png") + " -o " + shellQuoted(dir / "q.mp4") + " --display Rec.1886",
      kNoOcio);
  EXPECT_EQ(display.exitCode, 2);
  EXPECT_EQ(
      display.err,
      "fracaleido: error: --display: is for EXR frames; PNG, TIFF and JPEG frames are already display-referred\n");
}

TEST(Encode, AStudioConfigReadsFramesInTheirOwnWorkingSpace) {
  TempDir dir;
  writeExr(dir / "f_0000.exr", 0.18f, 1.0f, "ACEScg");
  writeExr(dir / "f_0001.exr", 0.18f, 1.0f, "ACEScg");
  const CommandResult studio = runFracaleido("encode " + shellQuoted(dir / "f_####.exr") + " -o " +
                                                 shellQuoted(dir / "a.mov") + " --ocio " + shellQuoted(kStudio),
                                             kNoOcio);
  ASSERT_EQ(studio.exitCode, 0) << studio.err;
  EXPECT_EQ(output::testing::probe(dir / "a.mov")["codec_name"], "prores");

  writeExr(dir / "g_0000.exr", 0.18f, 1.0f, "ACEScct");
  const CommandResult unknown =
      runFracaleido("encode " + shellQuoted(dir / "g_####.exr") + " -o " + shellQuoted(dir / "g.mov"), kNoOcio);
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_EQ(unknown.err, (dir / "g_0000.exr").string() +
                             ": error: fracaleido:colorSpace: colour space 'ACEScct' is not in the built-in config "
                             "(use the config the frames were rendered with: --ocio FILE)\n");
}

// Our frames carry their timeline's frame rate (EXR as a double, PNG as text): encode plays
// them at it, --fps overrides it, and frames without it play at 30.
TEST(Encode, TheFramesOwnRateUnlessFpsSaysOtherwise) {
  TempDir dir;
  for (int i = 0; i < 3; ++i) {
    writeExr(dir / ("e_000" + std::to_string(i) + ".exr"), 0.18f, 1.0f, "lin_rec709", kWidth, 24);
    writePng(dir / ("p_000" + std::to_string(i) + ".png"), 128, "12.5");
    writePng(dir / ("n_000" + std::to_string(i) + ".png"), 128);
  }
  const auto encodedRate = [&](const std::string& pattern, const std::string& name, const std::string& flags) {
    const CommandResult result =
        runFracaleido("encode " + shellQuoted(dir / pattern) + " -o " + shellQuoted(dir / name) + flags, kNoOcio);
    EXPECT_EQ(result.exitCode, 0) << result.err;
    return output::testing::probe(dir / name)["r_frame_rate"];
  };
  EXPECT_EQ(encodedRate("e_####.exr", "e.mp4", ""), "24/1");
  EXPECT_EQ(encodedRate("p_####.png", "p.mp4", ""), "25/2");
  EXPECT_EQ(encodedRate("n_####.png", "n.mp4", ""), "30/1");
  EXPECT_EQ(encodedRate("e_####.exr", "f.mp4", " --fps 30"), "30/1");
}

// As render refuses to replace a video, encode does: --overwrite replaces it.
TEST(Encode, AnExistingVideoIsReplacedOnlyWithOverwrite) {
  TempDir dir;
  writePng(dir / "f_0000.png", 128);
  {
    std::ofstream mine(dir / "film.mp4");
    mine << "mine";
  }
  const std::string command = "encode " + shellQuoted(dir / "f_####.png") + " -o " + shellQuoted(dir / "film.mp4");
  const CommandResult refused = runFracaleido(command, kNoOcio);
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_EQ(refused.err, "fracaleido: error: -o: '" + (dir / "film.mp4").string() +
                             "' already exists: give --overwrite to replace it\n");
  EXPECT_EQ(readWholeFile(dir / "film.mp4"), "mine");
  const CommandResult replaced = runFracaleido(command + " --overwrite", kNoOcio);
  EXPECT_EQ(replaced.exitCode, 0) << replaced.err;
  EXPECT_EQ(output::testing::probe(dir / "film.mp4")["nb_read_frames"], "1");
}

TEST(Encode, BadSequencesExitTwoAndWriteNothing) {
  TempDir dir;
  writeExr(dir / "f_0000.exr", 0.1f);
  writeExr(dir / "f_0001.exr", 0.1f);
  writeExr(dir / "f_0003.exr", 0.1f);
  writeExr(dir / "s_0000.exr", 0.1f);
  writeExr(dir / "s_0001.exr", 0.1f, 1.0f, "lin_rec709", 32);
  const std::string out = " -o " + shellQuoted(dir / "film.mp4");
  struct Case {
    std::string arguments, message;
  };
  const Case cases[] = {
      {shellQuoted(dir / "f_####.exr") + out,
       "fracaleido: error: encode: frame 2 is missing: " + (dir / "f_0002.exr").string() +
           " does not exist (the sequence has 3 frames from 0 to 3)\n"},
      {shellQuoted(dir / "s_####.exr") + out,
       (dir / "s_0001.exr").string() + ": error: is 32x36, but the sequence's first frame is 64x36\n"},
      {shellQuoted(dir / "none_####.exr") + out,
       "fracaleido: error: encode: no frames match '" + (dir / "none_####.exr").string() + "'\n"},
      {shellQuoted(dir / "s_####.exr") + " -o " + shellQuoted(dir / "film.gif"),
       "fracaleido: error: -o: unsupported video extension '.gif' (expected .mp4, .mov or .mkv)\n"},
      {shellQuoted(dir / "s_0000.exr") + out, ""},                      // no frame field: FramePattern's message
      {shellQuoted(dir / "f_000#.exr") + out + " --codec prores", ""},  // did you mean: checked below
  };
  for (const Case& c : cases) {
    const CommandResult result = runFracaleido("encode " + c.arguments, kNoOcio);
    EXPECT_EQ(result.exitCode, 2) << c.arguments << ": " << result.err;
    if (!c.message.empty()) {
      EXPECT_EQ(result.err, c.message) << c.arguments;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "film.mp4"));
  }
  EXPECT_EQ(fileCount(dir.path()), 5u);
  const CommandResult codec =
      runFracaleido("encode " + shellQuoted(dir / "f_000#.exr") + out + " --codec prores", kNoOcio);
  EXPECT_EQ(codec.err,
            "fracaleido: error: --codec: unknown codec 'prores' (did you mean 'prores_hq' or 'prores_4444'?) "
            "(expected h264, prores_hq, prores_4444, ffv1)\n");
}

// ---- --audio: a soundtrack under the frames -----------------------------------------------------

// A 4 s stereo song at 48 kHz with one 1 kHz burst at 1.0 s.
std::filesystem::path writeSong(const TempDir& dir) {
  const std::vector<float> mono = toneBursts(48000, 4.0, {{1.0, 0.1, 1000}});
  std::vector<float> stereo;
  for (const float s : mono) stereo.insert(stereo.end(), {s, s});
  writeWav(dir / "song.wav", 48000, 2, stereo);
  return dir / "song.wav";
}

// When the first sound is heard, in seconds from the video's start (-1: never).
double firstSound(const std::filesystem::path& video) {
  const audio::AudioClip clip = audio::decodeAudioFile(video);
  const std::vector<float> mono = clip.mono();
  for (size_t i = 0; i < mono.size(); ++i)
    if (std::abs(mono[i]) > 0.1f) return static_cast<double>(i) / clip.sampleRate;
  return -1;
}

// ffprobe's view of the first audio stream, as key -> value.
std::map<std::string, std::string> probeAudio(const std::filesystem::path& file) {
  const std::string command =
      "ffprobe -v error -select_streams a:0 -show_entries stream=codec_name,sample_rate,channels,duration "
      "-of default=noprint_wrappers=1 " +
      shellQuoted(file);
  std::map<std::string, std::string> entries;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return entries;
  char line[256];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string text(line);
    if (!text.empty() && text.back() == '\n') text.pop_back();
    const size_t equals = text.find('=');
    if (equals != std::string::npos) entries[text.substr(0, equals)] = text.substr(equals + 1);
  }
  ::pclose(pipe);
  return entries;
}

// Frames 24-47 at 24 fps are timeline time 1.0-2.0 s; with the audio starting 0.5 s after time
// 0, the first frame is the song's 0.5 s and its burst at 1.0 s is heard 0.5 s into the video.
// A negative offset skips into the song: from frame 0 with -0.25 s, the burst is at 0.75 s.
TEST(Encode, AudioUnderTheFramesKeepsTheirTime) {
  TempDir dir;
  const std::filesystem::path song = writeSong(dir);
  for (int i = 0; i < 24; ++i) {
    writePng(dir / ("f_00" + std::to_string(24 + i) + ".png"), 128);
    writePng(dir / ("g_00" + std::string(i < 10 ? "0" : "") + std::to_string(i) + ".png"), 128);
  }
  const CommandResult mp4 =
      runFracaleido("encode " + shellQuoted(dir / "f_####.png") + " -o " + shellQuoted(dir / "film.mp4") +
                        " --fps 24 --audio " + shellQuoted(song) + " --audio-offset 0.5s",
                    kNoOcio);
  ASSERT_EQ(mp4.exitCode, 0) << mp4.err;
  std::map<std::string, std::string> sound = probeAudio(dir / "film.mp4");
  EXPECT_EQ(sound["codec_name"], "aac");
  EXPECT_EQ(sound["sample_rate"], "48000");
  EXPECT_EQ(sound["channels"], "2");
  EXPECT_NEAR(std::stod(sound["duration"]), 1.0, 1 / 24.0);
  EXPECT_EQ(output::testing::probe(dir / "film.mp4")["nb_read_frames"], "24");
  EXPECT_NEAR(firstSound(dir / "film.mp4"), 0.5, 0.002);  // a frame is 0.042 s

  const CommandResult mov =
      runFracaleido("encode " + shellQuoted(dir / "g_####.png") + " -o " + shellQuoted(dir / "film.mov") +
                        " --fps 24 --audio " + shellQuoted(song) + " --audio-offset=-0.25s",
                    kNoOcio);
  ASSERT_EQ(mov.exitCode, 0) << mov.err;
  sound = probeAudio(dir / "film.mov");
  EXPECT_EQ(sound["codec_name"], "pcm_s24le");
  EXPECT_EQ(sound["channels"], "2");
  EXPECT_NEAR(std::stod(sound["duration"]), 1.0, 1 / 24.0);
  EXPECT_NEAR(firstSound(dir / "film.mov"), 0.75, 0.002);
}

TEST(Encode, AudioMistakesExitTwoAndWriteNothing) {
  TempDir dir;
  writePng(dir / "f_0000.png", 128);
  writePng(dir / "f_0001.png", 128);
  const std::filesystem::path song = writeSong(dir);
  const std::string frames = "encode " + shellQuoted(dir / "f_####.png");
  const std::string toVideo = frames + " -o " + shellQuoted(dir / "film.mp4");
  struct Case {
    std::string arguments, message;
  };
  const Case cases[] = {
      {toVideo + " --audio " + shellQuoted(dir / "song.flac"),
       "fracaleido: error: --audio: " + (dir / "song.flac").string() + ": cannot open: No such file or directory\n"},
      {toVideo + " --audio " + shellQuoted(dir / "f_0000.png"), ""},  // an image, no audio in it
      {frames + " -o " + shellQuoted(dir / "still.png") + " --audio " + shellQuoted(song),
       "fracaleido: error: --audio: is for a video output (.mp4, .mov or .mkv), not '" + (dir / "still.png").string() +
           "'\n"},
      {toVideo + " --audio-offset 1s",
       "fracaleido: error: --audio-offset: needs --audio: it says when the soundtrack starts\n"},
      {toVideo + " --audio " + shellQuoted(song) + " --audio-offset soon",
       "fracaleido: error: --audio-offset: expected seconds such as 1.5s or -2s, got 'soon'\n"},
  };
  for (const Case& c : cases) {
    const CommandResult result = runFracaleido(c.arguments, kNoOcio);
    EXPECT_EQ(result.exitCode, 2) << c.arguments << ": " << result.err;
    if (!c.message.empty()) {
      EXPECT_EQ(result.err, c.message) << c.arguments;
    }
    EXPECT_EQ(fileCount(dir.path()), 3u) << c.arguments;  // the two frames and the song: nothing written
  }
}

}  // namespace
}  // namespace fracaleido::testing
