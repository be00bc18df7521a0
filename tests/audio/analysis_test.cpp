// The analyses a drive reads, on audio made here (test_tones.h): a band's envelope rises at
// its burst's frame and stays flat for bursts in other bands; onsets and beats land within a
// frame of where the tones start.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "audio/analysis.h"
#include "audio/audio_cache.h"
#include "audio/audio_file.h"
#include "test_tones.h"

namespace fracaleido::audio {
namespace {

using fracaleido::testing::ToneBurst;

constexpr int kRate = 44100;
constexpr double kFps = 24;
constexpr double kFrame = 1 / kFps;

// The first frame whose sampled value reaches `level`, or -1.
int firstFrameAbove(const Series& series, double level, double release, int frames) {
  for (int f = 0; f < frames; ++f)
    if (sampleAt(series, f / kFps, release) >= level) return f;
  return -1;
}

double largestBetween(const Series& series, double from, double to, double release) {
  double largest = 0;
  for (double t = from; t <= to; t += kFrame) largest = std::max(largest, sampleAt(series, t, release));
  return largest;
}

TEST(BandEnvelope, RisesAtItsBurstsFrameAndStaysFlatForOtherBands) {
  const std::vector<float> mono =
      fracaleido::testing::toneBursts(kRate, 4.0, {{1.0, 0.3, 120, 0.5}, {2.5, 0.3, 5000, 0.5}});
  const Series low = follow(bandAmplitude(mono, kRate, 60, 250), 0.01, 0.1);
  const Series high = follow(bandAmplitude(mono, kRate, 2000, 8000), 0.01, 0.1);
  const int frames = 96;

  EXPECT_NEAR(firstFrameAbove(low, 0.5, 0.1, frames), 24, 1);   // 1.0 s at 24 fps
  EXPECT_NEAR(firstFrameAbove(high, 0.5, 0.1, frames), 60, 1);  // 2.5 s
  // Each band is flat while the other one sounds (the tones are far outside it).
  EXPECT_LT(largestBetween(high, 0.9, 1.4, 0.1), 0.01);
  EXPECT_LT(largestBetween(low, 2.45, 2.85, 0.1), 0.01);
  // Normalised over the file: the burst's plateau is 1.
  EXPECT_NEAR(largestBetween(low, 1.0, 1.3, 0.1), 1.0, 0.02);
  // Silence before the burst, and the release brings it down after.
  EXPECT_LT(largestBetween(low, 0, 0.9, 0.1), 0.01);
  EXPECT_LT(sampleAt(low, 1.3 + 0.5, 0.1), 0.02);
}

TEST(BandEnvelope, TheWindowIsAbout43MsAtEveryCommonRate) {
  EXPECT_EQ(analysisGrid(44100).window, 2048);
  EXPECT_EQ(analysisGrid(48000).window, 2048);
  EXPECT_EQ(analysisGrid(22050).window, 1024);
  EXPECT_EQ(analysisGrid(96000).window, 4096);
  EXPECT_EQ(analysisGrid(48000).hop, 256);
  // At 48 kHz too, a burst rises at its frame.
  const std::vector<float> mono = fracaleido::testing::toneBursts(48000, 2.0, {{1.0, 0.3, 120, 0.5}});
  EXPECT_NEAR(firstFrameAbove(follow(bandAmplitude(mono, 48000, 60, 250), 0.01, 0.1), 0.5, 0.1, 48), 24, 1);
}

TEST(BandEnvelope, AttackAndReleaseShapeTheFollower) {
  const Series step{0.01, std::vector<float>(200, 1.0f)};
  const Series slow = follow(step, 0.1, 0.0);
  // A one-pole rise: 1 - exp(-t / attack) after t (here 10 hops of 0.01 s: 1 - e^-1).
  EXPECT_NEAR(slow.values[9], 1 - std::exp(-1.0), 1e-3);
  const Series instant = follow(step, 0.0, 0.0);
  EXPECT_EQ(instant.values[0], 1.0f);
  // After the last value the release continues the decay, as on silence.
  EXPECT_NEAR(sampleAt(step, 1.99 + 0.25, 0.25), std::exp(-1.0), 1e-6);
  EXPECT_EQ(sampleAt(step, -0.1, 0.25), 0.0);
  // Between values, linear interpolation at the exact time (frames are not snapped to hops).
  const Series ramp{0.5, {0.0f, 1.0f}};
  EXPECT_NEAR(sampleAt(ramp, 0.2, 0.1), 0.4, 1e-9);
}

TEST(Onsets, LandWithinAFrameOfEachBurst) {
  const std::vector<double> starts = {0.5, 1.25, 2.0, 2.4, 3.1};
  std::vector<ToneBurst> bursts;
  for (const double s : starts) bursts.push_back({s, 0.15, 1500, 0.4});
  bursts.push_back({0.8, 1.0, 100, 0.6});  // a bass note outside the band: no onset from it
  const std::vector<float> mono = fracaleido::testing::toneBursts(kRate, 4.0, bursts);
  const std::vector<double> onsets = detectOnsets(bandAmplitude(mono, kRate, 1000, 4000), 0.3);
  ASSERT_EQ(onsets.size(), starts.size());
  for (size_t i = 0; i < starts.size(); ++i) EXPECT_NEAR(onsets[i], starts[i], kFrame) << "onset " << i;

  // Silence has no onsets, whatever the threshold.
  EXPECT_TRUE(detectOnsets(bandAmplitude(std::vector<float>(kRate, 0.0f), kRate, 1000, 4000), 0.0).empty());

  // A pulse: 1 at the onset, then exp(-dt / release).
  EXPECT_NEAR(pulseAt(onsets, onsets[1] + 0.2, 0.2), std::exp(-1.0), 1e-9);
  EXPECT_EQ(pulseAt(onsets, onsets[0] - 0.01, 0.2), 0.0);
}

TEST(Beats, FollowAClickTrackAt120Bpm) {
  std::vector<ToneBurst> clicks;
  for (double t = 0.25; t < 10; t += 0.5) {
    clicks.push_back({t, 0.12, 80, 0.6});
    clicks.push_back({t, 0.04, 2500, 0.3});
  }
  const std::vector<float> mono = fracaleido::testing::toneBursts(kRate, 10.0, clicks);
  const std::vector<double> beats = detectBeats(mono, kRate);
  // aubio needs a few seconds to lock on; after that every beat is on a click.
  std::vector<double> locked;
  for (const double b : beats)
    if (b > 4) locked.push_back(b);
  ASSERT_GE(locked.size(), 8u);
  for (const double b : locked) {
    const double nearestClick = 0.25 + std::round((b - 0.25) / 0.5) * 0.5;
    EXPECT_NEAR(b, nearestClick, kFrame) << "beat at " << b;
  }
  for (size_t i = 1; i < locked.size(); ++i) EXPECT_NEAR(locked[i] - locked[i - 1], 0.5, kFrame);

  // A silent break (4 s to 8 s) has no beats after its first second, though aubio's clock runs on.
  std::vector<ToneBurst> withBreak;
  for (const ToneBurst& c : clicks)
    if (c.startSeconds < 4 || c.startSeconds >= 8) withBreak.push_back(c);
  for (const double b : detectBeats(fracaleido::testing::toneBursts(kRate, 10.0, withBreak), kRate))
    EXPECT_FALSE(b > 5.1 && b < 7.9) << "a beat in the silence at " << b;
}

TEST(AudioFile, DecodesAStereoWavAndHashesItsBytes) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("fracaleido_audio_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::vector<float> left = fracaleido::testing::toneBursts(22050, 1.0, {{0.25, 0.25, 440, 0.5}});
  std::vector<float> stereo;
  for (const float s : left) {
    stereo.push_back(s);
    stereo.push_back(-s);
  }
  fracaleido::testing::writeWav(dir / "stereo.wav", 22050, 2, stereo);
  const AudioClip clip = decodeAudioFile(dir / "stereo.wav");
  EXPECT_EQ(clip.sampleRate, 22050);
  EXPECT_EQ(clip.channels, 2);
  EXPECT_EQ(clip.frames(), 22050);
  EXPECT_EQ(clip.channelLayout, "stereo");
  EXPECT_NEAR(clip.interleaved[2 * 8000], left[8000], 1e-4);
  EXPECT_NEAR(clip.interleaved[2 * 8000 + 1], -left[8000], 1e-4);
  EXPECT_LT(std::abs(clip.mono()[8000]), 1e-4);  // the channels cancel

  // The cache gives the same decode back until the file changes.
  const auto first = loadAudio(dir / "stereo.wav");
  EXPECT_EQ(loadAudio(dir / "stereo.wav"), first);
  fracaleido::testing::writeWav(dir / "stereo.wav", 22050, 2, std::vector<float>(2 * 11025, 0.25f));
  std::filesystem::last_write_time(dir / "stereo.wav",
                                   std::filesystem::last_write_time(dir / "stereo.wav") + std::chrono::seconds(2));
  const auto second = loadAudio(dir / "stereo.wav");
  EXPECT_NE(second, first);
  EXPECT_EQ(second->clip().frames(), 11025);

  // FIPS 180-2's "abc".
  {
    std::ofstream abc(dir / "abc.txt", std::ios::binary);
    abc << "abc";
  }
  EXPECT_EQ(sha256OfFile(dir / "abc.txt"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  try {
    decodeAudioFile(dir / "abc.txt");
    ADD_FAILURE() << "a text file decoded as audio";
  } catch (const AudioFileError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open: Invalid data found when processing input");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fracaleido::audio
