#include "output/display_frame.h"

#include <algorithm>
#include <limits>
#include <string>
#include <thread>

#include "core/errors.h"

namespace fracaleido::output {
namespace {

// 8-bit output gets a 4x4 ordered (Bayer) dither: code = floor(v * 255 + t) with t in (0, 1)
// from the pixel's place in the matrix. It averages to the exact value (no banding in smooth
// gradients), never moves a value by a full code (|error| < 1), leaves values that are
// exactly a code (0, 1, a flat background that lands on one) unchanged, and is the same on
// every run. All channels of a pixel share t so the dither adds no colour noise. JPEG is
// dithered too: at quality 95 the pattern survives well enough to keep gradients free of bands.
// 16-bit codes are rounded: their steps are far below what a display shows.
float bayerThreshold(size_t x, size_t y) {
  static constexpr int kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  return (static_cast<float>(kBayer4[y % 4][x % 4]) + 0.5f) / 16.0f;
}

// Rows [firstRow, endRow) of `values` into `out`. Row by row, so that no value costs a
// division, and clamped before it is truncated: within 0..max truncating is floor, which is a
// libm call per value without SSE4.1. The same codes in two thirds of the time.
template <typename Int>
void quantiseRows(const std::vector<float>& values, size_t width, bool dither, size_t firstRow, size_t endRow,
                  std::vector<Int>& out) {
  constexpr float kMax = static_cast<float>(std::numeric_limits<Int>::max());
  for (size_t y = firstRow; y < endRow; ++y) {
    float thresholds[4];  // this row's four Bayer thresholds; 0.5 rounds to nearest
    for (size_t x = 0; x < 4; ++x) thresholds[x] = dither ? bayerThreshold(x, y) : 0.5f;
    const float* in = &values[3 * width * y];
    Int* codes = &out[3 * width * y];
    for (size_t x = 0; x < width; ++x) {
      const float threshold = thresholds[x % 4];
      for (size_t c = 0; c < 3; ++c)
        codes[3 * x + c] = static_cast<Int>(std::clamp(in[3 * x + c] * kMax + threshold, 0.0f, kMax));
    }
  }
}

// The top half on a second thread for frames large enough to repay starting one (a still's
// tail waits for this).
template <typename Int>
std::vector<Int> quantise(const std::vector<float>& values, size_t width, bool dither) {
  std::vector<Int> out(values.size());
  const size_t rows = width > 0 ? values.size() / (3 * width) : 0;
  constexpr size_t kPixelsForTwoThreads = 256 * 1024;
  if (rows < 2 || rows * width < kPixelsForTwoThreads) {
    quantiseRows(values, width, dither, 0, rows, out);
    return out;
  }
  std::thread top([&] { quantiseRows(values, width, dither, 0, rows / 2, out); });
  quantiseRows(values, width, dither, rows / 2, rows, out);
  top.join();
  return out;
}

}  // namespace

DisplayFrame toDisplayFrame(const FrameBuffers& frame, glm::vec3 backgroundLinear, const DisplayTransform& transform) {
  if (!transform.encode)
    throw InternalError("internal error: a display-referred output was asked for without a display transform");
  DisplayFrame display{frame.width, frame.height, std::vector<float>(frame.pixelCount() * 3)};
  // A per-pixel background plane (a gradient) when the renderer made one, else the uniform colour.
  const bool perPixel = frame.background.size() == frame.pixelCount() * 3;
  for (size_t i = 0; i < frame.pixelCount(); ++i) {
    const float* px = &frame.rgba[4 * i];
    const float* behind = perPixel ? &frame.background[3 * i] : &backgroundLinear[0];
    const float uncovered = 1.0f - std::clamp(px[3], 0.0f, 1.0f);
    for (size_t c = 0; c < 3; ++c) display.rgb[3 * i + c] = px[c] + uncovered * behind[c];
  }
  transform.encode(display.rgb);
  return display;
}

DisplayCodes quantiseDisplayFrame(const DisplayFrame& frame, int bits) {
  if (bits != 8 && bits != 16)
    throw InternalError("internal error: quantiseDisplayFrame: " + std::to_string(bits) + " bits");
  if (frame.rgb.size() != frame.pixelCount() * 3)
    throw InternalError("internal error: quantiseDisplayFrame: " + std::to_string(frame.rgb.size()) + " values for " +
                        std::to_string(frame.width) + "x" + std::to_string(frame.height) + " RGB");
  DisplayCodes codes{frame.width, frame.height, bits, {}, {}};
  const auto width = static_cast<size_t>(frame.width);
  if (bits == 16)
    codes.words = quantise<uint16_t>(frame.rgb, width, false);
  else
    codes.bytes = quantise<uint8_t>(frame.rgb, width, true);
  return codes;
}

}  // namespace fracaleido::output
