// Audio drives in a timeline: the driven values eval shows (value + gain * envelope at the
// frame's time, through the timeline's offset), and every refusal with its whole message.
// The audio is made here (tests/audio/test_tones.h).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "../audio/test_tones.h"
#include "audio/audio_file.h"
#include "error_capture.h"
#include "timeline/timeline.h"

namespace fracaleido::timeline {
namespace {

using testing::errorOf;

constexpr int kRate = 22050;

class AudioDriveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("fracaleido_drive_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    // A bass burst at 1.0 s and a high one at 2.0 s, 3 s in all.
    fracaleido::testing::writeWav(
        dir_ / "song.wav", kRate, 1,
        fracaleido::testing::toneBursts(kRate, 3.0, {{1.0, 0.4, 110, 0.5}, {2.0, 0.3, 4000, 0.5}}));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A timeline beside song.wav at 10 fps, with `audio` as its audio section and `scale` as its
  // fractal.scale line.
  Timeline parse(const std::string& audio, const std::string& scale) const {
    const std::string text = "version: 1\noutput: {fps: 10, duration: 3s}\n" + audio + "\nfractal:\n  scale: " + scale +
                             "\n  operators: [{box_fold: {}}]\ncamera: {position: [0, 0, 4]}\n";
    return parseTimeline(text, (dir_ / "t.yaml").string());
  }
  std::string path() const { return (dir_ / "t.yaml").string(); }

  std::filesystem::path dir_;
};

const std::string kAudio = "audio: {file: song.wav}";

TEST_F(AudioDriveTest, AddsTheBandsEnvelopeAtEachFramesTime) {
  const Timeline t = parse(kAudio, "{value: 2, audio: {band: [60, 250], gain: 0.5, attack: 0s, release: 0.1s}}");
  ASSERT_TRUE(t.audio && t.audio->available);
  ASSERT_EQ(t.driven.size(), 1u);
  EXPECT_EQ(t.driven[0].path, "fractal.scale");
  // Silent before the burst, 2 + 0.5 on it, back near 2 after the release.
  EXPECT_FLOAT_EQ(evaluate(t, 0.5).fractal.scale, 2.0f);
  EXPECT_NEAR(evaluate(t, 1.2).fractal.scale, 2.5f, 0.01);
  EXPECT_NEAR(evaluate(t, 1.9).fractal.scale, 2.0f, 0.01);
  // The high burst is outside the band.
  EXPECT_NEAR(evaluate(t, 2.15).fractal.scale, 2.0f, 0.01);
  // The first frame that shows the rise is the burst's (frame 10), within one frame.
  int rise = -1;
  for (int f = 0; f < 30 && rise < 0; ++f)
    if (evaluate(t, frameTime(t, f)).fractal.scale > 2.25f) rise = f;
  EXPECT_NEAR(rise, 10, 1);
  // eval prints the driven value.
  EXPECT_NE(evaluatedJson(t, 1.2).find("\"scale\": 2.49"), std::string::npos) << evaluatedJson(t, 1.2);
}

TEST_F(AudioDriveTest, APlainOverrideReplacesTheValueAndKeepsTheDrive) {
  const std::string text =
      "version: 1\noutput: {fps: 10, duration: 3s}\naudio: {file: song.wav}\nfractal:\n"
      "  scale: {value: 2, audio: {band: [60, 250], gain: 0.5, attack: 0s, release: 0.1s}}\n"
      "  operators: [{box_fold: {}}]\ncamera: {position: [0, 0, 4]}\n";
  const Override plain{"fractal.scale", "2.2", ""};
  const Timeline kept = parseTimeline(text, path(), std::span(&plain, 1));
  EXPECT_NEAR(evaluate(kept, 1.2).fractal.scale, 2.7f, 0.01);  // 2.2 + the drive's 0.5
  EXPECT_FLOAT_EQ(evaluate(kept, 0.5).fractal.scale, 2.2f);
  const Override map{"fractal.scale", "{value: 2.2}", ""};
  const Timeline replaced = parseTimeline(text, path(), std::span(&map, 1));
  EXPECT_FLOAT_EQ(evaluate(replaced, 1.2).fractal.scale, 2.2f);  // a map replaces the whole
}

TEST_F(AudioDriveTest, TheOffsetStartsTheAudioLater) {
  const Timeline t = parse("audio: {file: song.wav, offset: 0.5s}",
                           "{value: 2, audio: {band: [60, 250], gain: 0.5, attack: 0s, release: 0.1s}}");
  EXPECT_NEAR(evaluate(t, 1.2).fractal.scale, 2.0f, 0.01);  // the audio is at 0.7 s there
  EXPECT_NEAR(evaluate(t, 1.7).fractal.scale, 2.5f, 0.01);
}

TEST_F(AudioDriveTest, DrivesATrackAndPulsesOnOnsets) {
  const Timeline t = parse(kAudio,
                           "{keys: [{time: 0s, value: 1}, {time: 3s, value: 4}], audio: {onset: [2000, 8000], "
                           "gain: 1, release: 0.2s}}");
  // The track's value plus a pulse that jumps to 1 at the onset (2.0 s) and decays.
  EXPECT_NEAR(evaluate(t, 1.9).fractal.scale, 2.9f, 1e-4);
  const double onsetValue = evaluate(t, 2.0).fractal.scale - 3.0;
  EXPECT_GT(onsetValue, 0.7);
  EXPECT_NEAR(evaluate(t, 2.2).fractal.scale - 3.2, onsetValue * std::exp(-1.0), 0.1);
}

TEST_F(AudioDriveTest, RoundsIntegersNormalisesDirectionsAndAddsVectorGains) {
  const std::string text =
      "version: 1\noutput: {fps: 10, duration: 3s}\naudio: {file: song.wav}\n"
      "fractal:\n  iterations: {value: 10, audio: {band: [60, 250], gain: 4.6, attack: 0s, release: 0s}}\n"
      "  operators: [{box_fold: {}}]\n"
      "camera: {position: {value: [0, 0, 4], audio: {band: [60, 250], gain: [0, 1, 0], attack: 0s, release: 0s}}}\n"
      "light: {direction: {value: [1, 0, 0], audio: {band: [60, 250], gain: [-1, 1, 0], attack: 0s, release: 0s}}}\n";
  const Timeline t = parseTimeline(text, path());
  const scene::FrameState on = evaluate(t, 1.2);
  EXPECT_EQ(on.fractal.iterations, 15);  // 10 + 4.6 rounded
  EXPECT_NEAR(on.camera.position.y, 1.0f, 0.01);
  EXPECT_NEAR(on.camera.position.z, 4.0f, 1e-6);
  EXPECT_NEAR(on.lights[0].direction.x, 0.0f, 0.01);  // [1 - 1, 0 + 1, 0], normalised
  EXPECT_NEAR(on.lights[0].direction.y, 1.0f, 0.01);
  EXPECT_EQ(t.driven.size(), 3u);
}

TEST_F(AudioDriveTest, ASumOutOfRangeIsAnErrorAtTheDriveAndTime) {
  const std::string text =
      "version: 1\noutput: {fps: 10, duration: 3s}\naudio: {file: song.wav}\n"
      "fractal:\n  operators: [{box_fold: {}}]\ncamera: {position: [0, 0, 4]}\n"
      "light: {intensity: {value: 0.2, audio: {band: [60, 250], gain: -0.5, attack: 0s, release: 0s}}}\n";
  const Timeline t = parseTimeline(text, path());
  EXPECT_EQ(errorOf([&] { evaluate(t, 0.5); }), "(no error)");
  // The envelope's plateau takes 0.2 to -0.3; an intensity must be at least 0.
  EXPECT_EQ(errorOf([&] { evaluate(t, 1.2); }),
            path() +
                ":7:40: error: light.intensity: at 1.2 s the audio drive takes the value to -0.3, which must be "
                "at least 0 (lower its gain, or move the value away from the limit)");
  const std::string start = path() + ":7:40: error: light.intensity: at 1";
  EXPECT_EQ(errorOf([&] { validateTimeline(t); }).substr(0, start.size()), start);
}

TEST_F(AudioDriveTest, RefusesBadDrivesWithTheirPlaces) {
  const std::string p = path();
  const auto bad = [&](const std::string& audio, const std::string& scale) {
    return errorOf([&] { parse(audio, scale); });
  };
  EXPECT_EQ(bad("", "{value: 2, audio: {band: [60, 250]}}"),
            p + ":5:28: error: fractal.scale.audio: an audio drive needs the timeline's audio: {file: song.flac} "
                "(at the top level)");
  EXPECT_EQ(bad(kAudio, "{value: 2, audio: {band: [60, 20000]}}"),
            p + ":5:40: error: fractal.scale.audio.band[1]: is above the Nyquist frequency (11025 Hz, half of "
                "song.wav's 22050 Hz), got 20000");
  EXPECT_EQ(bad(kAudio, "{value: 2, audio: {band: [300, 200]}}"),
            p + ":5:41: error: fractal.scale.audio.band[1]: must be above the band's low end 300, got 200");
  EXPECT_EQ(bad(kAudio, "{value: 2, audio: {band: [60, 250], attack: -0.1s}}"),
            p + ":5:54: error: fractal.scale.audio.attack: must be at least 0 seconds, got -0.1s");
  EXPECT_EQ(bad(kAudio, "{value: 2, audio: {onset: all, attack: 0.1s}}"),
            p + ":5:49: error: fractal.scale.audio.attack: attack shapes a band's envelope; onset and beat pulses "
                "rise at once (use release for their decay)");
  EXPECT_EQ(bad(kAudio, "{value: 2, audio: {beat: 1, release: 0s}}"),
            p + ":5:47: error: fractal.scale.audio.release: a pulse needs a decay: must be greater than 0 seconds, "
                "got 0s");
  EXPECT_EQ(bad(kAudio, "{value: 2, audio: {gain: 1}}"),
            p + ":5:28: error: fractal.scale.audio: missing what drives the value: band: [low, high], onset: [low, "
                "high] (or all), or beat: 1");
  EXPECT_EQ(bad(kAudio, "{value: 2, audio: {band: [60, 250], gain: [1, 2, 3]}}"),
            p + ":5:52: error: fractal.scale.audio.gain: expected a number (the value is a number), got a sequence");
  EXPECT_EQ(bad(kAudio, "{value: 2, keys: [{time: 0, value: 1}]}"),
            p + ":5:18: error: fractal.scale.value: give either value (a constant) or keys (a track), not both (keys "
                "are written at line 5)");
  EXPECT_EQ(bad(kAudio, "{audio: {band: [60, 250]}}"),
            p + ":5:10: error: fractal.scale: missing required key 'value' (what the audio drive adds to) or 'keys' "
                "(a track)");
  EXPECT_EQ(bad("audio: {file: missing.flac}", "2"),
            p + ":3:15: error: audio.file: missing.flac: cannot open: No such file or directory");
}

TEST_F(AudioDriveTest, ABakedTimelineChecksTheHashAndNeedsNoFile) {
  const std::string hash = audio::sha256OfFile(dir_ / "song.wav");
  const Timeline baked = parse("audio: {file: song.wav, sha256: " + hash + "}", "2");
  EXPECT_TRUE(baked.audio->available);
  EXPECT_EQ(errorOf([&] { parse("audio: {file: song.wav, sha256: " + std::string(64, 'a') + "}", "2"); }),
            path() + ":3:33: error: audio.sha256: song.wav has changed since this timeline was baked: its SHA-256 is " +
                hash + " (bake again, or put back the file it was baked from)");
  // On a farm node without the file: the timeline reads, without its sound.
  std::filesystem::remove(dir_ / "song.wav");
  const Timeline away = parse("audio: {file: song.wav, sha256: " + hash + "}", "2");
  EXPECT_FALSE(away.audio->available);
  EXPECT_EQ(errorOf([&] { parse("audio: {file: song.wav, sha256: " + hash + "}", "{value: 2, audio: {beat: 1}}"); }),
            path() +
                ":5:28: error: fractal.scale.audio: reads the audio, but song.wav is not here (this baked "
                "timeline needs it only for its sound: bake the drive too)");
}

}  // namespace
}  // namespace fracaleido::timeline
