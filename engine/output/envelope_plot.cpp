#include "output/envelope_plot.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "output/image_writer.h"

namespace fracaleido::output {
namespace {

using Color = std::array<float, 3>;
constexpr Color kGround = {0.1f, 0.1f, 0.11f};
constexpr Color kLaneGround = {0.15f, 0.15f, 0.16f};
constexpr Color kFrameLine = {0.22f, 0.22f, 0.24f};
constexpr Color kSecondLine = {0.38f, 0.38f, 0.42f};
constexpr Color kText = {0.9f, 0.9f, 0.9f};
constexpr Color kWave = {0.55f, 0.6f, 0.7f};
constexpr Color kEvent = {1.0f, 0.85f, 0.3f};
constexpr std::array<Color, 4> kCurves = {
    {{0.3f, 0.8f, 1.0f}, {1.0f, 0.45f, 0.35f}, {0.5f, 0.95f, 0.45f}, {0.9f, 0.5f, 1.0f}}};

constexpr int kMargin = 12;
constexpr int kTitleHeight = 28;
constexpr int kWaveHeight = 70;
constexpr int kLaneHeight = 110;
constexpr int kLaneGap = 8;
constexpr int kAxisHeight = 24;
constexpr int kFontSize = 13;

class Canvas {
 public:
  Canvas(int width, int height, std::filesystem::path font)
      : image_(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT)), font_(std::move(font)) {
    OIIO::ImageBufAlgo::fill(image_, kGround);
  }
  void box(int x0, int y0, int x1, int y1, const Color& c) {
    OIIO::ImageBufAlgo::fill(image_, c, OIIO::ROI(x0, x1, y0, y1));
  }
  void line(int x0, int y0, int x1, int y1, const Color& c) {
    OIIO::ImageBufAlgo::render_line(image_, x0, y0, x1, y1, c);
  }
  void text(int x, int y, const std::string& s, const Color& c) {
    if (!OIIO::ImageBufAlgo::render_text(image_, x, y, s, kFontSize, font_.string(), c))
      throw Failure("audio plot: cannot draw text with the font '" + font_.string() + "': " + image_.geterror());
  }
  const OIIO::ImageBuf& image() const { return image_; }

 private:
  OIIO::ImageBuf image_;
  std::filesystem::path font_;
};

// Frames between grid lines: the smallest of 1, 2, 5, 10, 20, 50 ... that leaves 5 pixels.
int gridStep(double pixelsPerFrame) {
  for (int scale = 1;; scale *= 10)
    for (const int m : {1, 2, 5})
      if (m * scale * pixelsPerFrame >= 5) return m * scale;
}

}  // namespace

void writeEnvelopePlot(const std::filesystem::path& path, const EnvelopePlot& plot, const std::filesystem::path& font) {
  const int frames = plot.lanes.empty() ? 0 : static_cast<int>(plot.lanes.front().values.size());
  if (frames == 0) throw InternalError("writeEnvelopePlot: nothing to plot");
  const int lanes = static_cast<int>(plot.lanes.size());
  const int height = kTitleHeight + kWaveHeight + lanes * (kLaneHeight + kLaneGap) + kLaneGap + kAxisHeight;
  Canvas canvas(plot.width, height, font);

  const int left = kMargin, right = plot.width - kMargin;
  const double start = plot.firstFrame / plot.fps;
  const double span = frames / plot.fps;  // the last frame's interval ends the axis
  const auto xOf = [&](double t) { return left + static_cast<int>(std::lround((t - start) / span * (right - left))); };
  const double pixelsPerFrame = static_cast<double>(right - left) / frames;
  const int step = gridStep(pixelsPerFrame);

  // The grid behind a lane: a line every `step` frames, brighter on whole seconds.
  const auto grid = [&](int top, int bottom) {
    canvas.box(left, top, right, bottom, kLaneGround);
    for (int f = 0; f <= frames; ++f) {
      const int frame = plot.firstFrame + f;
      const double t = frame / plot.fps;
      // The first frame of each second (any frame rate).
      const bool second = std::floor(t) != std::floor((frame - 1) / plot.fps);
      if (frame % step != 0 && !second) continue;
      canvas.line(xOf(t), top, xOf(t), bottom - 1, second ? kSecondLine : kFrameLine);
    }
  };

  canvas.text(left, 19, plot.title, kText);
  int top = kTitleHeight;
  grid(top, top + kWaveHeight);
  const int middle = top + kWaveHeight / 2;
  for (int x = left; x < right; ++x) {
    const double t0 = start + (x - left) * span / (right - left), t1 = start + (x + 1 - left) * span / (right - left);
    const auto [low, high] = plot.waveform(t0, t1);
    const int half = kWaveHeight / 2 - 2;
    canvas.line(x, middle - static_cast<int>(std::lround(high * half)), x,
                middle - static_cast<int>(std::lround(low * half)), kWave);
  }
  top += kWaveHeight + kLaneGap;

  for (int i = 0; i < lanes; ++i) {
    const PlotLane& lane = plot.lanes[static_cast<size_t>(i)];
    const Color& color = kCurves[static_cast<size_t>(i) % kCurves.size()];
    const int bottom = top + kLaneHeight;
    grid(top, bottom);
    const int plotTop = top + 20, plotBottom = bottom - 4;
    const auto yOf = [&](float v) {
      return plotBottom - static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * static_cast<float>(plotBottom - plotTop)));
    };
    for (const double e : lane.eventTimes)
      if (e >= start && e <= start + span) canvas.line(xOf(e), plotTop, xOf(e), plotBottom, kEvent);
    // A sample at each frame's time, joined: the values the frames show, not a finer curve.
    for (int f = 0; f < frames; ++f) {
      const int x = xOf((plot.firstFrame + f) / plot.fps), y = yOf(lane.values[static_cast<size_t>(f)]);
      if (f > 0) {
        const int px = xOf((plot.firstFrame + f - 1) / plot.fps), py = yOf(lane.values[static_cast<size_t>(f - 1)]);
        canvas.line(px, py, x, y, color);
      }
      if (pixelsPerFrame >= 5) canvas.box(x - 1, y - 1, x + 2, y + 2, color);
    }
    canvas.text(left + 4, top + 15, lane.label, kText);
    top = bottom + kLaneGap;
  }

  // Seconds along the bottom.
  const int secondStep = std::max(1, static_cast<int>(std::ceil(60.0 / ((right - left) / span))));
  for (int s = static_cast<int>(std::ceil(start)); s <= start + span; s += secondStep) {
    char label[32];
    std::snprintf(label, sizeof label, "%d s", s);
    canvas.line(xOf(s), top - kLaneGap, xOf(s), top - 2, kSecondLine);
    canvas.text(std::min(xOf(s) + 3, right - 30), top + 14, label, kText);
  }

  DisplayFrame pixels{plot.width, height, {}};
  pixels.rgb.resize(pixels.pixelCount() * 3);
  if (!canvas.image().get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pixels.rgb.data()))
    throw Failure("audio plot: " + canvas.image().geterror());
  writeDisplayImage(path, pixels, DisplayTransform{{}, "sRGB", DisplayEncoding::Srgb}, 8, {});
}

}  // namespace fracaleido::output
