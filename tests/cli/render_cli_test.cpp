// `fracaleido render` and `fracaleido eval` as a user meets them, `validate`'s path warnings,
// and a 48-frame 320x180 fly-through rendered to a sequence.
#include <chrono>
#include <cstdio>
#include <regex>
#include <sstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "run_command.h"

namespace fracaleido::testing {
namespace {

const std::string kFixtures = std::string(FRACALEIDO_TEST_DATA) + "/cli/fixtures/";
const std::string kTiny = kFixtures + "tiny.yaml";
const std::string kAnimated = kFixtures + "tiny_animated.yaml";

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool mentionsAnError(const std::string& stderrText) { return stderrText.find("rror") != std::string::npos; }

}  // namespace

TEST(EvalCli, PrintsTheValuesAtATimeAsJson) {
  const CommandResult result = runFracaleido("eval " + kAnimated + " --time 0.5");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(result.out.starts_with("{\n  \"time\": 0.5,\n  \"frame\": 12,\n")) << result.out;
  // Linear roll 0 -> 90 over 2 s; the position's catmull_rom with two keys is smooth:
  // u = 0.25, smoothstep 0.15625 of the way from [0, 0, 3.2] to [0.8, 0, 3].
  EXPECT_NE(
      result.out.find("\"camera\": {\"position\": [0.125, 0, 3.16875], \"look_at\": [0, 0, 0], \"up\": [0, 1, 0], "
                      "\"fov\": 60, \"roll\": 22.5, \"aperture\": 0, \"focus_distance\": 3.17"),
      std::string::npos)
      << result.out;
  const CommandResult byFrame = runFracaleido("eval " + kAnimated + " --frame 12");
  EXPECT_EQ(byFrame.out, result.out) << "frame 12 shows 0.5 s";
}

TEST(EvalCli, FramesGiveAnArrayOfTheSameObjects) {
  const CommandResult many = runFracaleido("eval " + kAnimated + " --frames 11-12");
  ASSERT_EQ(many.exitCode, 0) << many.err;
  const std::string twelve = runFracaleido("eval " + kAnimated + " --frame 12").out;
  const std::string eleven = runFracaleido("eval " + kAnimated + " --frame 11").out;
  EXPECT_EQ(many.out, "[\n" + eleven.substr(0, eleven.size() - 1) + ",\n" + twelve + "]\n");
}

TEST(EvalCli, BadFlagsExitTwo) {
  const CommandResult neither = runFracaleido("eval " + kAnimated);
  EXPECT_EQ(neither.exitCode, 2);
  EXPECT_EQ(neither.err, "fracaleido: error: eval: give exactly one of --time, --frame or --frames\n");
  const CommandResult late = runFracaleido("eval " + kAnimated + " --frame 48");
  EXPECT_EQ(late.exitCode, 2);
  EXPECT_EQ(late.err, "fracaleido: error: --frame: frame 48 is past the last frame of the timeline (47)\n");
  const CommandResult typo = runFracaleido("eval " + kFixtures + "typo.yaml --time 0");
  EXPECT_EQ(typo.exitCode, 2);
  EXPECT_TRUE(typo.out.empty());
}

TEST(RenderCli, WritesASequenceWithOneLinePerFinishedFrame) {
  TempDir dir;
  const std::string pattern = (dir / "f_####.png").string();
  const CommandResult result = runFracaleido("render " + kAnimated + " -o " + pattern + " --frames 0-2");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_FALSE(mentionsAnError(result.err)) << result.err;
  const std::vector<std::string> lines = linesOf(result.out);
  ASSERT_EQ(lines.size(), 5u) << result.out;
  EXPECT_EQ(lines[0], "rendering 3 frames (0-2) of " + pattern + " at 64x36");
  const std::regex frameLine(R"(frame (\d+) done \((\d+)/3\) render (\d+\.\d{3}) s, (\d+\.\d\d) frames/s)");
  for (int i = 0; i < 3; ++i) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(lines[static_cast<size_t>(i) + 1], m, frameLine)) << lines[static_cast<size_t>(i) + 1];
    EXPECT_EQ(std::stoi(m[1]), i);
    EXPECT_EQ(std::stoi(m[2]), i + 1);
    EXPECT_GT(std::stod(m[3]), 0.0);  // the frame's GPU time: a 64x36 frame takes some
    EXPECT_LT(std::stod(m[3]), 5.0);
    EXPECT_GT(std::stod(m[4]), 0.0);
  }
  EXPECT_TRUE(lines[4].starts_with("wrote 3 frames in ")) << lines[4];
  EXPECT_EQ(fileCount(dir.path()), 3u);
  for (const char* name : {"f_0000.png", "f_0001.png", "f_0002.png"}) EXPECT_TRUE(std::filesystem::exists(dir / name));
}

TEST(RenderCli, FramesAlreadyThereAreRefusedUnlessResumeOrOverwrite) {
  TempDir dir;
  const std::string pattern = (dir / "f_%02d.exr").string();
  ASSERT_EQ(runFracaleido("render " + kAnimated + " -o " + pattern + " --frames 0,1").exitCode, 0);
  const CommandResult refused = runFracaleido("render " + kAnimated + " -o " + pattern + " --frames 0-3");
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_EQ(refused.err,
            "fracaleido: error: -o: '" + dir.path().string() + "' already holds 2 frames of '" + pattern +
                "' (0,1): give --resume to render only the missing frames, or --overwrite to replace them\n");
  EXPECT_EQ(fileCount(dir.path()), 2u);
  const CommandResult resumed = runFracaleido("render " + kAnimated + " -o " + pattern + " --frames 0-3 --resume");
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(linesOf(resumed.out)[0], "rendering 2 frames (2,3) of " + pattern + " at 64x36, 2 already there");
  EXPECT_EQ(fileCount(dir.path()), 4u);
}

TEST(RenderCli, BadFlagsExitTwoAndWriteNothing) {
  TempDir dir;
  const std::string out = " -o " + (dir / "f_####.png").string();
  struct Case {
    std::string arguments, message;
  };
  const Case cases[] = {
      {out + " --resume --overwrite", "fracaleido: error: --resume: give --resume or --overwrite, not both\n"},
      {out + " --frames 40-50", "fracaleido: error: --frames: frame 50 is past the last frame of the timeline (47)\n"},
      {out + " --frames 5-2", "fracaleido: error: --frames: the range '5-2' runs backwards (write 2-5)\n"},
      {out + " --fps 0", "fracaleido: error: --fps 0: output.fps: must be greater than 0 and at most 1000, got 0\n"},
      {" -o " + (dir / "f.png").string(),
       "fracaleido: error: -o: an image sequence needs a frame number in the file name (#### or %04d), got '" +
           (dir / "f.png").string() + "'\n"},
      {" -o " + (dir / "f_##.gif").string(),
       "fracaleido: error: -o: unsupported output extension '.gif' (expected .exr, .png, .tif or .jpg)\n"},
      {" -o " + (dir / "uneven.mp4").string() + " --frames 1,5,10-20",
       "fracaleido: error: --frames: a video needs evenly spaced frames, got 1,5,10-20: give one step (0-47:4) or "
       "render an image sequence\n"},
      {" -o " + (dir / "missing" / "f_##.png").string(),
       "fracaleido: error: -o: the folder '" + (dir / "missing").string() + "' does not exist\n"},
  };
  for (const Case& c : cases) {
    const CommandResult result = runFracaleido("render " + kAnimated + c.arguments);
    EXPECT_EQ(result.exitCode, 2) << c.arguments;
    EXPECT_EQ(result.err, c.message) << c.arguments;
  }
  EXPECT_EQ(fileCount(dir.path()), 0u);
}

// --fps is output.fps for the run: the 2 s timeline at 12 fps is 24 frames, and they say so.
TEST(RenderCli, FpsSetsTheFrameRateAndTheDurationKeepsItsSeconds) {
  TempDir dir;
  const CommandResult result =
      runFracaleido("render " + kAnimated + " -o " + (dir / "f_####.exr").string() + " --fps 12 --frames 23");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(result.out.starts_with("rendering 1 frame (23) of ")) << result.out;
  const auto in = OIIO::ImageInput::open((dir / "f_0023.exr").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_float_attribute("fracaleido:fps"), 12.0f);
  EXPECT_NEAR(in->spec().get_float_attribute("fracaleido:timeSeconds"), 23.0 / 12, 1e-6);
  const CommandResult past =
      runFracaleido("render " + kAnimated + " -o " + (dir / "g_####.exr").string() + " --fps 12 --frames 24");
  EXPECT_EQ(past.err, "fracaleido: error: --frames: frame 24 is past the last frame of the timeline (23)\n");
}

// A stepped preview keeps the timeline's duration: every 4th frame of 48 at 24 fps is 12 frames
// at 6 fps, 2 s, and stderr says so.
TEST(RenderCli, AVideoOfEveryKthFramePlaysAtTheTimelinesSpeed) {
  TempDir dir;
  const std::filesystem::path film = dir / "preview.mp4";
  const CommandResult result = runFracaleido("render " + kAnimated + " -o " + film.string() + " --frames 0-47:4");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err, film.string() +
                            ": every 4th frame, encoded at 6 fps so that the video lasts as long as the timeline at "
                            "24 fps\n");
  FILE* pipe = popen(("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                      "stream=r_frame_rate,nb_read_frames -of default=noprint_wrappers=1 '" +
                      film.string() + "'")
                         .c_str(),
                     "r");
  ASSERT_NE(pipe, nullptr);
  std::string probed;
  for (char buffer[256]; fgets(buffer, sizeof buffer, pipe);) probed += buffer;
  pclose(pipe);
  EXPECT_EQ(probed, "r_frame_rate=6/1\nnb_read_frames=12\n");
}

// FRACALEIDO_TIMINGS=1 (tools/bench/overlap reads it): one JSON line of the job's timings; the
// output's CPU time is counted whether the frames are written alongside or inline.
TEST(RenderCli, TimingsLineForBenchmarks) {
  for (const std::string inlineFlag : {"0", "1"}) {
    TempDir dir;
    const CommandResult result =
        runFracaleido("render " + kAnimated + " -o '" + (dir / "f_####.exr").string() + "' --frames 0-2",
                      "FRACALEIDO_TIMINGS=1 FRACALEIDO_WRITE_INLINE=" + inlineFlag);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const size_t at = result.out.find("timings {\"frames\": 3, \"render_s\": ");
    ASSERT_NE(at, std::string::npos) << result.out;
    const auto number = [&](const std::string& key) {
      const size_t k = result.out.find("\"" + key + "\": ", at);
      return k == std::string::npos ? -1.0 : std::stod(result.out.substr(k + key.size() + 4));
    };
    EXPECT_GT(number("render_s"), 0) << inlineFlag;
    EXPECT_GT(number("output_cpu_s"), 0) << inlineFlag << ": three EXR frames cost some CPU";
    EXPECT_LT(number("output_cpu_s"), number("total_s")) << inlineFlag;
    EXPECT_GE(number("frames_s"), number("render_s")) << inlineFlag;
    EXPECT_NE(result.out.find(std::string("\"write_inline\": ") + (inlineFlag == "1" ? "true}" : "false}")),
              std::string::npos);
  }
}

TEST(ValidateCli, WarnsWhereTheCameraFliesIntoTheFractalAndStillSucceeds) {
  const std::string timeline = kFixtures + "into_the_wall.yaml";
  const CommandResult result = runFracaleido("validate " + timeline);
  EXPECT_EQ(result.exitCode, 0);
  EXPECT_EQ(result.out, timeline + ": ok (21 frames, 2.1 s, 4 operators)\n");
  const std::vector<std::string> warnings = linesOf(result.err);
  ASSERT_EQ(warnings.size(), 2u) << result.err;
  EXPECT_EQ(warnings[0], timeline +
                             ":13:73: warning: camera.position: the camera enters the fractal from 1.513 s to 1.564 s "
                             "(frame 15), closest at 1.538 s: 0.000344 from the surface, less than one pixel's cone "
                             "width at the look_at distance (0.00642); the nearest position key is keys[1] at 2 s");
  // The shipped timelines fly clear of their fractals.
  for (const char* shipped : {"devils-hedron-flythrough", "moonflake-orbit", "sphere-fold-morph"}) {
    const CommandResult clean =
        runFracaleido("validate " + std::string(FRACALEIDO_SOURCE_DIR) + "/timelines/" + shipped + ".yaml");
    EXPECT_EQ(clean.exitCode, 0) << shipped;
    EXPECT_EQ(clean.err, "") << shipped;
  }
}

// The issue's acceptance test: a 48-frame 320x180 sequence of the fly-through, spread over the
// whole flight (every 5th frame of 240), each frame a picture of the fractal.
TEST(RenderCli, FlyThroughOf48FramesAt320x180) {
  TempDir dir;
  const std::string timeline = std::string(FRACALEIDO_SOURCE_DIR) + "/timelines/devils-hedron-flythrough.yaml";
  const auto start = std::chrono::steady_clock::now();
  const CommandResult result = runFracaleido("render " + timeline + " -o " + (dir / "f_####.exr").string() +
                                             " --frames 0-235:5 --resolution 320x180");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_FALSE(mentionsAnError(result.err)) << result.err;
  RecordProperty("seconds", std::to_string(seconds));
  std::printf("48 frames of 320x180 in %.1f s\n", seconds);
  ASSERT_EQ(fileCount(dir.path()), 48u);
  std::vector<float> first, last;
  for (int frame = 0; frame <= 235; frame += 5) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%04d.exr", frame);
    auto input = OIIO::ImageInput::open((dir / name).string());
    ASSERT_TRUE(input) << name;
    const OIIO::ImageSpec spec = input->spec();
    ASSERT_EQ(spec.width, 320);
    ASSERT_EQ(spec.height, 180);
    const int alpha = spec.channelindex("A");
    std::vector<float> a(spec.image_pixels());
    input->read_image(0, 0, alpha, alpha + 1, OIIO::TypeDesc::FLOAT, a.data());
    const size_t hits = static_cast<size_t>(std::count(a.begin(), a.end(), 1.0f));
    EXPECT_GT(hits, a.size() / 10) << name << ": the fractal fills part of every frame";
    if (frame == 0) first = a;
    if (frame == 235) last = a;
  }
  EXPECT_NE(first, last) << "the camera moves";
}

}  // namespace fracaleido::testing

namespace fracaleido::testing {
namespace {

size_t filesUnder(const std::filesystem::path& folder) {
  if (!std::filesystem::exists(folder)) return 0;
  size_t count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) count += entry.is_regular_file();
  return count;
}

}  // namespace

// lavapipe compiles a variant of a shader for the uniform-block values it specialises on
// (shaders/frame_blocks.glsl); the camera must not be one of them, or every frame of a camera
// move compiles the march shader again. Counted in Mesa's shader cache: the frames after the
// first add no entries. (With the camera in the uniform block, frames 20, 40 and 60 added six.)
TEST(RenderCli, ACameraMoveCompilesNoShaderAfterTheFirstFrame) {
  TempDir dir;
  const std::string timeline = std::string(FRACALEIDO_SOURCE_DIR) + "/timelines/devils-hedron-flythrough.yaml";
  const std::string environment =
      "MESA_SHADER_CACHE_DIR=" + (dir / "mesa").string() + " FRACALEIDO_CACHE_DIR=" + (dir / "spirv").string();
  const std::string output = " -o " + (dir / "f_####.png").string() + " --resolution 48x27 --overwrite";
  const CommandResult first = runFracaleido("render " + timeline + output + " --frames 0", environment);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  const size_t afterFirst = filesUnder(dir / "mesa");
  ASSERT_GT(afterFirst, 0u) << "Mesa's shader cache is off: this test cannot see compiles";
  const CommandResult more = runFracaleido("render " + timeline + output + " --frames 0-60:20", environment);
  ASSERT_EQ(more.exitCode, 0) << more.err;
  EXPECT_EQ(filesUnder(dir / "mesa"), afterFirst);
}

}  // namespace fracaleido::testing
