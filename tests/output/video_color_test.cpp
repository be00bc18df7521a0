// Tags alone do not make colour right: swscale converts RGB to Y'CbCr with BT.601 unless told
// otherwise, and a BT.601 stream tagged BT.709 decodes with shifted hues. So: encode flat
// colours, decode the Y'CbCr samples with libav, and turn them back into RGB with the BT.709
// equations written out here (not with swscale, which would undo its own mistake).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "output/video_writer.h"
#include "scratch_dir.h"
#include "video_test_support.h"

namespace fracaleido::output {
namespace {

using Rgb = std::array<float, 3>;

constexpr int kWidth = 64;
constexpr int kHeight = 36;
// Four flat patches, one per quadrant.
const Rgb kPatches[4] = {{0.8f, 0.3f, 0.1f}, {0.1f, 0.6f, 0.9f}, {0.5f, 0.5f, 0.5f}, {0.95f, 0.9f, 0.2f}};

int patchAt(int x, int y) { return (x < kWidth / 2 ? 0 : 1) + (y < kHeight / 2 ? 0 : 2); }

DisplayFrame patchFrame() {
  DisplayFrame frame{kWidth, kHeight, {}};
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Rgb& c = kPatches[patchAt(x, y)];
      frame.rgb.insert(frame.rgb.end(), c.begin(), c.end());
    }
  return frame;
}

// Limited-range Y'CbCr (8-bit codes) -> R'G'B' in 0..1, with the luma weights kr, kb.
Rgb toRgb(float y, float cb, float cr, float kr, float kb) {
  const float luma = (y - 16.0f) / 219.0f, pb = (cb - 128.0f) / 224.0f, pr = (cr - 128.0f) / 224.0f;
  const float kg = 1.0f - kr - kb;
  const float r = luma + 2.0f * (1.0f - kr) * pr;
  const float b = luma + 2.0f * (1.0f - kb) * pb;
  const float g = (luma - kr * r - kb * b) / kg;
  return {r, g, b};
}

struct Sample {
  float y, cb, cr;
};

// The Y'CbCr at the centre of each patch (away from edges where chroma mixes), frame by frame.
std::vector<std::array<Sample, 4>> decodePatches(const std::filesystem::path& file, int* decoded) {
  std::vector<std::array<Sample, 4>> frames;
  *decoded = testing::decodeFrames(file, [&](const AVFrame& frame) {
    EXPECT_EQ(frame.format, AV_PIX_FMT_YUV420P);
    EXPECT_EQ(frame.colorspace, AVCOL_SPC_BT709);
    EXPECT_EQ(frame.color_range, AVCOL_RANGE_MPEG);
    std::array<Sample, 4> samples{};
    for (int patch = 0; patch < 4; ++patch) {
      const int x = (patch % 2) * kWidth / 2 + kWidth / 4, y = (patch / 2) * kHeight / 2 + kHeight / 4;
      samples[size_t(patch)] = {static_cast<float>(frame.data[0][y * frame.linesize[0] + x]),
                                static_cast<float>(frame.data[1][(y / 2) * frame.linesize[1] + x / 2]),
                                static_cast<float>(frame.data[2][(y / 2) * frame.linesize[2] + x / 2])};
    }
    frames.push_back(samples);
  });
  return frames;
}

TEST(VideoColor, FlatH264PatchesDecodeToTheirColourWithTheBt709Matrix) {
  testing::ScratchDir dir;
  VideoOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.fps = 24;
  {
    VideoWriter writer(dir / "patches.mp4", options);
    for (int i = 0; i < 8; ++i) writer.pushFrame(patchFrame());
    writer.finish();
  }
  int decoded = 0;
  const std::vector<std::array<Sample, 4>> frames = decodePatches(dir / "patches.mp4", &decoded);
  ASSERT_EQ(decoded, 8);
  float worst709 = 0, worst601 = 0;
  for (const auto& samples : frames) {
    for (int patch = 0; patch < 4; ++patch) {
      const Sample& s = samples[size_t(patch)];
      const Rgb bt709 = toRgb(s.y, s.cb, s.cr, 0.2126f, 0.0722f);
      const Rgb bt601 = toRgb(s.y, s.cb, s.cr, 0.299f, 0.114f);
      for (size_t c = 0; c < 3; ++c) {
        EXPECT_NEAR(bt709[c] * 255.0f, kPatches[patch][c] * 255.0f, 2.0f) << "patch " << patch << " channel " << c;
        worst709 = std::max(worst709, std::abs(bt709[c] - kPatches[patch][c]) * 255.0f);
        worst601 = std::max(worst601, std::abs(bt601[c] - kPatches[patch][c]) * 255.0f);
      }
    }
  }
  // The same samples read as BT.601 are far off: the test can tell the two matrices apart.
  EXPECT_GT(worst601, 10.0f) << "BT.709 worst " << worst709;
}

}  // namespace
}  // namespace fracaleido::output
