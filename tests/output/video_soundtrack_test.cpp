// A video's soundtrack: tone bursts at known times in a WAV, muxed under a short video from
// some start in the audio's own time, then probed (codec, rate, channels, length) and decoded
// back with the audio module to find the bursts where the sync rule puts them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "../audio/test_tones.h"
#include "audio/audio_file.h"
#include "core/errors.h"
#include "output/video_writer.h"
#include "scratch_dir.h"
#include "video_test_support.h"

namespace fracaleido::output {
namespace {

using testing::ScratchDir;

constexpr int kWidth = 64;
constexpr int kHeight = 36;
constexpr double kFps = 24;
constexpr int kFrames = 48;  // 2 s
constexpr double kVideoSeconds = kFrames / kFps;
constexpr double kFrame = 1 / kFps;
constexpr double kSongSeconds = 6;
// Where the bursts are in the song (its own time).
const std::vector<fracaleido::testing::ToneBurst> kBursts = {
    {1.0, 0.1, 1000}, {1.9, 0.1, 600}, {2.5, 0.1, 1500}, {3.2, 0.1, 800}};

// Every stream's ffprobe entries (`-of compact`: a line per stream), by codec_type.
std::map<std::string, std::map<std::string, std::string>> probeStreams(const std::filesystem::path& file) {
  const std::string command =
      "ffprobe -v error -show_entries "
      "stream=codec_type,codec_name,sample_rate,channels,channel_layout,start_time,duration:stream_tags=DURATION "
      "-of compact '" +
      file.string() + "' 2>&1";
  std::map<std::string, std::map<std::string, std::string>> streams;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return streams;
  char line[1024];
  while (std::fgets(line, sizeof line, pipe)) {
    std::map<std::string, std::string> entries;
    std::string text(line);
    if (!text.empty() && text.back() == '\n') text.pop_back();
    size_t start = 0;
    while (start <= text.size()) {
      const size_t bar = std::min(text.find('|', start), text.size());
      const std::string field = text.substr(start, bar - start);
      const size_t equals = field.find('=');
      if (equals != std::string::npos) entries[field.substr(0, equals)] = field.substr(equals + 1);
      start = bar + 1;
    }
    if (entries.count("codec_type"))
      streams[entries["codec_type"]] = entries;
    else
      streams["error"]["text"] += text;
  }
  ::pclose(pipe);
  return streams;
}

// A stream's length in seconds: `duration`, or Matroska's DURATION tag (HH:MM:SS.fraction).
double streamSeconds(const std::map<std::string, std::string>& stream) {
  if (stream.count("duration") && stream.at("duration") != "N/A") return std::stod(stream.at("duration"));
  if (stream.count("tag:DURATION")) {
    int hours = 0, minutes = 0;
    double seconds = 0;
    if (std::sscanf(stream.at("tag:DURATION").c_str(), "%d:%d:%lf", &hours, &minutes, &seconds) == 3)
      return hours * 3600.0 + minutes * 60.0 + seconds;
  }
  return -1;
}

// When each burst begins: the first sample above a fifth of the bursts' amplitude after at least
// 50 ms below it, in seconds from the first sample.
std::vector<double> onsets(const std::vector<float>& mono, int sampleRate) {
  std::vector<double> times;
  const auto quiet = static_cast<int64_t>(0.05 * sampleRate);
  int64_t lastLoud = -quiet;
  for (size_t i = 0; i < mono.size(); ++i) {
    if (std::abs(mono[i]) < 0.1f) continue;
    const auto at = static_cast<int64_t>(i);
    if (at - lastLoud >= quiet) times.push_back(static_cast<double>(at) / sampleRate);
    lastLoud = at;
  }
  return times;
}

// The song's bursts as heard from `startSeconds` on: their onsets (found as in the output, so the
// detector's own delay cancels) minus the start, those that fall inside the video.
std::vector<double> expectedOnsets(const std::vector<float>& song, int sampleRate, double startSeconds) {
  std::vector<double> times;
  for (const double t : onsets(song, sampleRate))
    if (t - startSeconds >= 0 && t - startSeconds < kVideoSeconds - 0.01) times.push_back(t - startSeconds);
  return times;
}

struct Song {
  std::filesystem::path file;
  std::vector<float> mono;  // as written (before 16-bit quantisation)
  int sampleRate = 0;
};

Song writeSong(const ScratchDir& dir, int sampleRate, int channels) {
  Song song{dir / ("song_" + std::to_string(sampleRate) + "_" + std::to_string(channels) + ".wav"),
            fracaleido::testing::toneBursts(sampleRate, kSongSeconds, kBursts), sampleRate};
  std::vector<float> interleaved;
  for (const float s : song.mono)
    for (int c = 0; c < channels; ++c) interleaved.push_back(s);
  fracaleido::testing::writeWav(song.file, sampleRate, channels, interleaved);
  return song;
}

void writeVideo(const std::filesystem::path& path, const Soundtrack& soundtrack, int frames = kFrames) {
  VideoOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.fps = kFps;
  options.preset = "ultrafast";
  options.soundtrack = soundtrack;
  if (path.extension() != ".mp4") options.preset = std::nullopt;
  VideoWriter writer(path, options);
  for (int i = 0; i < frames; ++i) writer.pushFrame(testing::gradientFrame(kWidth, kHeight, i));
  writer.finish();
}

// As long as the video, to the sample. FFmpeg 5.1's MP4 demuxer drops AAC's priming (the
// edit list's start) but keeps the padding of the last AAC frame that the edit list leaves out,
// so from an .mp4 up to 1023 samples more come back (ffprobe's duration above is exact).
void expectTheVideosLength(const audio::AudioClip& heard, const std::string& codec) {
  const auto samples = static_cast<int64_t>(std::lround(kVideoSeconds * heard.sampleRate));
  if (codec == "aac") {
    EXPECT_GE(heard.frames(), samples);
    EXPECT_LT(heard.frames(), samples + 1024);
  } else {
    EXPECT_EQ(heard.frames(), samples);
  }
}

struct SoundCase {
  const char* file;
  int songRate;
  int channels;
  double startSeconds;
  const char* codec;
  int rate;          // the stream's
  double tolerance;  // seconds, for each onset: AAC within a millisecond, PCM to a few samples
};

void PrintTo(const SoundCase& c, std::ostream* out) {
  *out << c.file << " from " << c.songRate << " Hz x" << c.channels << " at " << c.startSeconds << " s";
}

class SoundtrackTest : public ::testing::TestWithParam<SoundCase> {};

TEST_P(SoundtrackTest, TheBurstsPlayWithTheirFrames) {
  const SoundCase& c = GetParam();
  ScratchDir dir;
  const Song song = writeSong(dir, c.songRate, c.channels);
  writeVideo(dir / c.file, {song.file, c.startSeconds});
  EXPECT_EQ(dir.names().size(), 2u);  // the song and the video, no temporary

  auto streams = probeStreams(dir / c.file);
  ASSERT_EQ(streams.count("error"), 0u) << streams["error"]["text"];
  ASSERT_EQ(streams.count("video"), 1u);
  ASSERT_EQ(streams.count("audio"), 1u);
  std::map<std::string, std::string>& sound = streams["audio"];
  EXPECT_EQ(sound["codec_name"], c.codec);
  EXPECT_EQ(sound["sample_rate"], std::to_string(c.rate));
  EXPECT_EQ(sound["channels"], std::to_string(c.channels));
  if (std::string(c.file).ends_with(".mkv")) {
    EXPECT_EQ(sound["channel_layout"], "unknown");  // Matroska stores a count, no layout
  } else {
    EXPECT_EQ(sound["channel_layout"], c.channels == 1 ? "mono" : "stereo");
  }
  // Priming (AAC's 1024 samples) is skipped by the edit list: the sound starts with the picture.
  EXPECT_NEAR(std::stod(sound["start_time"]), 0, 1e-3);
  EXPECT_NEAR(std::stod(streams["video"]["start_time"]), 0, 1e-3);
  EXPECT_NEAR(streamSeconds(sound), kVideoSeconds, kFrame);
  EXPECT_NEAR(streamSeconds(sound), kVideoSeconds, 0.001);  // to the millisecond (Matroska's unit)
  EXPECT_EQ(testing::probe(dir / c.file)["nb_read_frames"], std::to_string(kFrames));

  const audio::AudioClip heard = audio::decodeAudioFile(dir / c.file);
  EXPECT_EQ(heard.sampleRate, c.rate);
  EXPECT_EQ(heard.channels, c.channels);
  expectTheVideosLength(heard, c.codec);

  const std::vector<double> expected = expectedOnsets(song.mono, song.sampleRate, c.startSeconds);
  const std::vector<double> found = onsets(heard.mono(), heard.sampleRate);
  ASSERT_FALSE(expected.empty());
  ASSERT_EQ(found.size(), expected.size()) << "first found at " << (found.empty() ? -1 : found[0]) << " s";
  for (size_t i = 0; i < found.size(); ++i) {
    EXPECT_NEAR(found[i], expected[i], kFrame) << "burst " << i << ": out of sync by a frame or more";
    EXPECT_NEAR(found[i], expected[i], c.tolerance) << "burst " << i;
  }
}

// 48 kHz and 44.1 kHz stay; 37.8 kHz is no AAC rate, so the .mp4 resamples it to 48 kHz (and PCM
// keeps it). From 0.75 s into the song (the bursts at 1.0, 1.9 and 2.5 s are heard at 0.25,
// 1.15 and 1.75 s) and from -0.5 s (0.5 s of silence, the burst at 1.0 s heard at 1.5 s).
INSTANTIATE_TEST_SUITE_P(Containers, SoundtrackTest,
                         ::testing::Values(SoundCase{"film.mp4", 48000, 2, 0.75, "aac", 48000, 0.001},
                                           SoundCase{"late.mp4", 44100, 1, -0.5, "aac", 44100, 0.001},
                                           SoundCase{"resampled.mp4", 37800, 2, 0.75, "aac", 48000, 0.001},
                                           SoundCase{"master.mov", 48000, 2, 0.75, "pcm_s24le", 48000, 0.0001},
                                           SoundCase{"late.mov", 44100, 1, -0.5, "pcm_s24le", 44100, 0.0001},
                                           SoundCase{"archive.mkv", 48000, 2, 0.75, "pcm_s24le", 48000, 0.0001},
                                           SoundCase{"odd.mkv", 37800, 1, -0.5, "pcm_s24le", 37800, 0.0001}),
                         [](const ::testing::TestParamInfo<SoundCase>& param) {
                           std::string name = param.param.file;
                           for (char& ch : name)
                             if (ch == '.') ch = '_';
                           return name;
                         });

// A start past the song's end: a silent track, still as long as the video.
TEST(Soundtrack, PastTheSongsEndIsSilence) {
  ScratchDir dir;
  const Song song = writeSong(dir, 48000, 2);
  writeVideo(dir / "silent.mp4", {song.file, kSongSeconds + 1});
  const audio::AudioClip heard = audio::decodeAudioFile(dir / "silent.mp4");
  expectTheVideosLength(heard, "aac");
  EXPECT_NEAR(streamSeconds(probeStreams(dir / "silent.mp4")["audio"]), kVideoSeconds, 0.001);
  float peak = 0;
  for (const float s : heard.interleaved) peak = std::max(peak, std::abs(s));
  EXPECT_LT(peak, 1e-3f);
}

// The song's tail: the video goes on in silence after the song ends (here 1 s in).
TEST(Soundtrack, AShortSongIsPaddedToTheVideosLength) {
  ScratchDir dir;
  const Song song = writeSong(dir, 48000, 1);
  writeVideo(dir / "tail.mkv", {song.file, kSongSeconds - 1}, 72);  // 3 s of video, 1 s of song
  const audio::AudioClip heard = audio::decodeAudioFile(dir / "tail.mkv");
  EXPECT_EQ(heard.frames(), 3 * 48000);
  EXPECT_NEAR(streamSeconds(probeStreams(dir / "tail.mkv")["audio"]), 3.0, kFrame);
}

TEST(Soundtrack, AFileThatIsNoAudioIsRefusedBeforeAnythingIsWritten) {
  ScratchDir dir;
  {
    std::FILE* text = std::fopen((dir / "notes.txt").c_str(), "w");
    ASSERT_NE(text, nullptr);
    std::fputs("not a song\n", text);
    std::fclose(text);
  }
  EXPECT_THROW(writeVideo(dir / "film.mp4", {dir / "missing.flac", 0}), audio::AudioFileError);
  EXPECT_THROW(writeVideo(dir / "film.mov", {dir / "notes.txt", 0}), audio::AudioFileError);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"notes.txt"});
}

TEST(Soundtrack, AStartThatIsNoNumberIsRefused) {
  VideoOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.soundtrack = Soundtrack{"song.flac", std::nan("")};
  EXPECT_THROW(checkVideoOptions("film.mp4", options), UsageError);
}

}  // namespace
}  // namespace fracaleido::output
