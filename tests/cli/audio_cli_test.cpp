// `fracaleido audio` and `fracaleido bake-audio` end to end, on audio made here: the plot shows
// each drive's envelope where its burst is; the baked timeline evaluates and renders exactly as
// the driven one, needs no audio file, and refuses a changed one.
#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../audio/test_tones.h"
#include "audio/audio_file.h"
#include "run_command.h"

namespace fracaleido::testing {
namespace {

constexpr int kRate = 22050;

// 24 fps, 2 s: a bass burst at 0.5 s drives the scale, a high one at 1.25 s the rotation.
const std::string kTimeline = R"(version: 1
output: {resolution: [64, 36], fps: 24, duration: 2s}
render: {samples: 1}
audio: {file: song.wav}
fractal:
  iterations: 12
  scale: {value: 2, audio: {band: [60, 250], gain: 0.4, attack: 0s, release: 0.1s}}
  operators:
    - box_fold: {limit: 1}
    - rotation: {axis: [0, 0, 1], angle: {keys: [{time: 0s, value: 0}, {time: 2s, value: 30}], audio: {onset: [2000, 8000], gain: 20, release: 0.2s}}}
    - sphere_fold: {min_radius2: 0.25, fixed_radius2: 1}
camera: {position: [0, 0, 5]}
)";

class AudioCli : public ::testing::Test {
 protected:
  void SetUp() override {
    writeWav(dir_ / "song.wav", kRate, 1, toneBursts(kRate, 2.0, {{0.5, 0.3, 110, 0.5}, {1.25, 0.2, 4000, 0.5}}));
    std::ofstream(dir_ / "t.yaml") << kTimeline;
  }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  TempDir dir_;
};

TEST_F(AudioCli, ThePlotShowsEachEnvelopeAtItsBurst) {
  const CommandResult r = runFracaleido("audio " + at("t.yaml") + " -o " + at("env.png") + " --width 960");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, at("env.png") + ": 2 drives, frames 0-47\n");
  OIIO::ImageBuf plot(at("env.png"));
  ASSERT_TRUE(plot.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << plot.geterror();
  // Title 28, waveform 70 + 8, two lanes of 110 + 8, the axis 24.
  ASSERT_EQ(plot.spec().width, 960);
  ASSERT_EQ(plot.spec().height, 28 + 78 + 2 * 118 + 24);
  // The scale lane (its curve is light blue: little red, much blue): the highest curve pixel in
  // the column of a frame, as a fraction of the lane's plot height.
  const auto height = [&](int laneTop, int frame, bool blue) {
    const int x = 12 + static_cast<int>(std::lround(frame / 48.0 * (960 - 24)));
    const int top = laneTop + 20, bottom = laneTop + 106;
    for (int y = top; y <= bottom; ++y) {
      float p[3];
      plot.getpixel(x, y, p, 3);
      const bool curve = blue ? (p[2] > 0.8f && p[0] < 0.5f) : (p[0] > 0.8f && p[1] < 0.6f && p[2] < 0.5f);
      if (curve) return static_cast<double>(bottom - y) / (bottom - top);
    }
    return -1.0;
  };
  const int scaleLane = 28 + 78, angleLane = scaleLane + 118;
  EXPECT_NEAR(height(scaleLane, 5, true), 0.0, 0.05);   // before the burst
  EXPECT_NEAR(height(scaleLane, 15, true), 1.0, 0.05);  // on it (0.5-0.8 s)
  EXPECT_NEAR(height(angleLane, 20, false), 0.0, 0.05);
  EXPECT_GT(height(angleLane, 30, false), 0.8);  // the onset at 1.25 s, frame 30
}

TEST_F(AudioCli, TheBakedTimelineEvaluatesAndRendersAsTheDrivenOne) {
  const CommandResult bake = runFracaleido("bake-audio " + at("t.yaml") + " -o " + at("baked.yaml"));
  ASSERT_EQ(bake.exitCode, 0) << bake.err;
  EXPECT_EQ(bake.out, at("baked.yaml") + ": 2 drives baked, 48 keys each\n");
  const std::string baked = readWholeFile(dir_ / "baked.yaml");
  EXPECT_NE(baked.find("sha256: "), std::string::npos);
  EXPECT_EQ(baked.find("band:"), std::string::npos);  // no drive is left

  // Every frame's values, to the last digit of eval's JSON.
  const CommandResult driven = runFracaleido("eval " + at("t.yaml") + " --frames 0-47");
  const CommandResult fromKeys = runFracaleido("eval " + at("baked.yaml") + " --frames 0-47");
  ASSERT_EQ(driven.exitCode, 0) << driven.err;
  ASSERT_EQ(fromKeys.exitCode, 0) << fromKeys.err;
  EXPECT_EQ(fromKeys.out, driven.out);
  // The drive did move it: 2 + 0.4 on the burst's plateau (float: 2.4 or 2.3999...).
  EXPECT_TRUE(driven.out.find("\"scale\": 2.4") != std::string::npos ||
              driven.out.find("\"scale\": 2.3999") != std::string::npos);

  // The frame of the onset, rendered from both: the same pixels.
  for (const char* name : {"t", "baked"}) {
    const CommandResult still =
        runFracaleido("still " + at(std::string(name) + ".yaml") + " --frame 31 -o " + at(std::string(name) + ".exr"));
    ASSERT_EQ(still.exitCode, 0) << still.err;
  }
  OIIO::ImageBuf a(at("t.exr")), b(at("baked.exr"));
  ASSERT_TRUE(a.read(0, 0, true, OIIO::TypeDesc::FLOAT) && b.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  std::vector<float> pa(a.spec().image_pixels() * 4), pb(pa.size());
  a.get_pixels(OIIO::ROI(0, 64, 0, 36, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, pa.data());
  b.get_pixels(OIIO::ROI(0, 64, 0, 36, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, pb.data());
  EXPECT_EQ(pa, pb);

  // On a node without the audio the baked timeline still reads; a changed file is refused.
  std::filesystem::rename(dir_ / "song.wav", dir_ / "away.wav");
  EXPECT_EQ(runFracaleido("validate " + at("baked.yaml")).exitCode, 0);
  const CommandResult drivenAway = runFracaleido("validate " + at("t.yaml"));
  EXPECT_EQ(drivenAway.exitCode, 2);
  EXPECT_EQ(drivenAway.err,
            at("t.yaml") + ":4:15: error: audio.file: song.wav: cannot open: No such file or directory\n");
  writeWav(dir_ / "song.wav", kRate, 1, toneBursts(kRate, 2.0, {{0.6, 0.3, 110, 0.5}}));
  const CommandResult changed = runFracaleido("validate " + at("baked.yaml"));
  EXPECT_EQ(changed.exitCode, 2);
  EXPECT_NE(changed.err.find("error: audio.sha256: song.wav has changed since this timeline was baked"),
            std::string::npos)
      << changed.err;
}

// The sync a user checks by ear: the audio sample of the bass burst plays with the frame where
// the scale jumps. Frames 6-41 of a timeline whose audio starts 0.25 s in.
TEST_F(AudioCli, TheVideoCarriesTheSoundtrackInSyncWithTheDrivenFrames) {
  std::string text = kTimeline;
  text.replace(text.find("audio: {file: song.wav}"), 23, "audio: {file: song.wav, offset: 0.25s}");
  std::ofstream(dir_ / "offset.yaml") << text;
  const CommandResult render = runFracaleido("render " + at("offset.yaml") + " --frames 6-41 -o " + at("film.mp4"));
  ASSERT_EQ(render.exitCode, 0) << render.err;

  // ffprobe: an AAC stream as long as the 36 frames (1.5 s), starting with the video.
  const CommandResult probe = [&] {
    CommandResult r;
    const std::string out = at("probe.txt");
    r.exitCode = std::system(("ffprobe -v error -select_streams a -show_entries stream=codec_name,start_time,duration "
                              "-of default=nw=1 " +
                              at("film.mp4") + " > " + out)
                                 .c_str());
    r.out = readWholeFile(out);
    return r;
  }();
  ASSERT_EQ(probe.exitCode, 0);
  EXPECT_NE(probe.out.find("codec_name=aac"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("start_time=0.000000"), std::string::npos) << probe.out;
  const size_t d = probe.out.find("duration=");
  ASSERT_NE(d, std::string::npos) << probe.out;
  EXPECT_NEAR(std::stod(probe.out.substr(d + 9)), 1.5, 1.0 / 24);

  // The frame where the drive lifts the scale (eval, in the timeline's frame numbers).
  int jump = -1;
  for (int f = 6; f <= 41 && jump < 0; ++f) {
    const CommandResult eval = runFracaleido("eval " + at("offset.yaml") + " --frame " + std::to_string(f));
    ASSERT_EQ(eval.exitCode, 0) << eval.err;
    const size_t at = eval.out.find("\"scale\": ");
    if (std::stod(eval.out.substr(at + 9)) > 2.2) jump = f;
  }
  ASSERT_GE(jump, 0);
  EXPECT_NEAR(jump, 18, 1);  // the burst at audio 0.5 s is timeline 0.75 s
  // In the video, that frame is shown at (jump - 6) / 24 s; the burst's first loud sample must
  // play within a frame of it.
  const audio::AudioClip heard = audio::decodeAudioFile(dir_ / "film.mp4");
  const std::vector<float> mono = heard.mono();
  size_t first = 0;
  while (first < mono.size() && std::abs(mono[first]) < 0.1f) ++first;
  ASSERT_LT(first, mono.size());
  const double burstInVideo = static_cast<double>(first) / heard.sampleRate;
  EXPECT_NEAR(burstInVideo, 0.5, 0.005);
  EXPECT_NEAR((jump - 6) / 24.0, burstInVideo, 1.0 / 24);
}

// Every kind of value a drive can move, with bases that are not exact in float, a --set, and a
// camera on a constant-speed path: the baked file gives eval's very digits at every frame.
TEST_F(AudioCli, EveryKindOfValueBakesToTheSameDigits) {
  std::ofstream(dir_ / "kinds.yaml") << R"(version: 1
output: {resolution: [64, 36], fps: 24, duration: 2s}
audio: {file: song.wav, offset: 0.1s}
fractal:
  iterations: {value: 11, audio: {band: [60, 250], gain: 3.4}}
  scale: {value: 2.1, audio: {band: [60, 250], gain: 0.3}}
  offset: {value: [-1.1, -0.9, -1.3], audio: {onset: [2000, 8000], gain: [0.07, 0, -0.03], release: 0.3s}}
  operators: [{box_fold: {limit: 1}}]
camera:
  position: {keys: [{time: 0s, value: [0, 0.3, 4.1]}, {time: 1s, value: [1.7, 0.2, 3.3]}, {time: 2s, value: [0.4, 1.1, 3.7]}],
             audio: {band: [60, 250], gain: [0, 0.11, 0]}}
  path: {speed: constant}
  fov: {value: 52.7, audio: {band: [2000, 8000], gain: 9.3}}
lights:
  - {direction: [-1, 1, -1]}
  - {direction: {value: [0.3, -1, 0.2], audio: {band: [60, 250], gain: [0.7, 0.4, 0]}}, intensity: {value: 0.7, audio: {beat: 1, gain: 0.45}}}
)";
  const std::string set = " --set 'lights[0].intensity={value: 1.3, audio: {band: [60, 250], gain: 0.21}}'";
  const CommandResult bake = runFracaleido("bake-audio " + at("kinds.yaml") + " -o " + at("kinds-baked.yaml") + set);
  ASSERT_EQ(bake.exitCode, 0) << bake.err;
  EXPECT_EQ(bake.out, at("kinds-baked.yaml") + ": 8 drives baked, 48 keys each\n");
  EXPECT_EQ(readWholeFile(dir_ / "kinds-baked.yaml").find("speed: constant"), std::string::npos);
  const CommandResult driven = runFracaleido("eval " + at("kinds.yaml") + " --frames 0-47" + set);
  const CommandResult fromKeys = runFracaleido("eval " + at("kinds-baked.yaml") + " --frames 0-47");
  ASSERT_EQ(driven.exitCode, 0) << driven.err;
  ASSERT_EQ(fromKeys.exitCode, 0) << fromKeys.err;
  EXPECT_EQ(fromKeys.out, driven.out);
}

TEST_F(AudioCli, RefusalsExitTwoAndWriteNothing) {
  std::ofstream(dir_ / "plain.yaml")
      << "version: 1\nfractal: {operators: [{box_fold: {}}]}\ncamera: {position: [0, 0, 4]}\n";
  const CommandResult noAudio = runFracaleido("audio " + at("plain.yaml") + " -o " + at("p.png"));
  EXPECT_EQ(noAudio.exitCode, 2);
  EXPECT_EQ(noAudio.err,
            at("plain.yaml") + ":1:1: error: audio: nothing to show: the timeline has no audio: {file: ...}\n");
  const CommandResult noBake = runFracaleido("bake-audio " + at("plain.yaml") + " -o " + at("b.yaml"));
  EXPECT_EQ(noBake.exitCode, 2);
  EXPECT_EQ(noBake.err,
            at("plain.yaml") + ":1:1: error: audio: nothing to bake: the timeline has no audio: {file: ...}\n");
  const CommandResult exr = runFracaleido("audio " + at("t.yaml") + " -o " + at("p.exr"));
  EXPECT_EQ(exr.exitCode, 2);
  EXPECT_EQ(exr.err, "fracaleido: error: -o: '" + at("p.exr") +
                         "': the plot is a picture to look at: give a .png, .tif or .jpg path\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "p.png"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "b.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "p.exr"));
}

}  // namespace
}  // namespace fracaleido::testing
