// Depth of field and motion blur against the thin lens and the shutter they model, on scenes of
// known depth: a single point of the distance estimator (one iteration, scale 1: the DE is the
// distance to the point, and a hit is the ball of the pixel cone's radius around it, a dot a few
// pixels wide), and the front face of the Menger sponge. Each renders through the timeline and
// job::evaluateFrame, as `still` and `render` do.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "job/frame_states.h"
#include "job/render_session.h"
#include "render/sample_pattern.h"

namespace fracaleido::job {
namespace {

constexpr int kSide = 96;        // the dot scene's image: 96x96
constexpr double kFov = 30;      // degrees
constexpr double kDotDepth = 4;  // the camera at z = 4, the point at the origin
// tan units per pixel: 2 tan(fov / 2) / height.
const double kPixel = 2 * std::tan(kFov / 2 * 3.14159265358979323846 / 180) / kSide;

// The look that makes a hit's RGB 1 and a miss's 0: ambient light only, white, no AO.
const std::string kFlatLook =
    "light: {direction: [0, 0, -1], shadows: false}\n"
    "shading: {ambient: 1, diffuse: 0, specular: 0}\n"
    "coloring: {mode: solid, color: [1, 1, 1]}\n"
    "ao: {enabled: false}\n"
    "sky: {enabled: false}\n";

// The point at the origin, seen from (0, 0, 4) plus `camera` (the camera's other keys);
// detail 0.5 makes the dot about 4 pixels in radius.
timeline::Timeline dotTimeline(const std::string& camera, const std::string& render) {
  return timeline::parseTimeline(
      "version: 1\n"
      "output: {resolution: [96, 96], fps: 24, frames: 48}\n"
      "render: {detail: 0.5, max_distance: 20, " +
          render +
          "}\n"
          "fractal:\n"
          "  iterations: 1\n"
          "  scale: 1\n"
          "  offset: [0, 0, 0]\n"
          "  operators:\n"
          "    - plane_fold: {normal: [0, 0, 1], distance: -100}  # never folds: z < -100 is far behind\n"
          "camera: {up: [0, 1, 0], fov: 30, " +
          camera + "}\n" + kFlatLook,
      "dot.yaml");
}

FrameBuffers renderAt(const timeline::Timeline& timeline, double t) {
  static RenderSession session({}, {.aovs = false});
  const FrameStates states = evaluateFrame(timeline, t);
  render::FrameRenderer& renderer = session.rendererFor(timeline, false, states.frame);
  FrameBuffers frame = renderer.render(states.frame, states.atSamples);
  EXPECT_EQ(session.validationErrors(), 0);
  return frame;
}

// A pixel's coverage (alpha).
double alphaAt(const FrameBuffers& f, int x, int y) {
  return f.rgba[4 * (static_cast<size_t>(y) * static_cast<size_t>(f.width) + static_cast<size_t>(x)) + 3];
}

// The coverage-weighted centroid and second moments (pixels^2) of a frame's alpha.
struct Moments {
  double x = 0, y = 0;    // the centroid, in pixels
  double xx = 0, rr = 0;  // E[(x - cx)^2], E[|p - c|^2]
  double mass = 0;
};

Moments momentsOf(const FrameBuffers& f) {
  Moments m;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const double a = alphaAt(f, x, y);
      m.mass += a;
      m.x += a * (x + 0.5);
      m.y += a * (y + 0.5);
    }
  m.x /= m.mass;
  m.y /= m.mass;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const double a = alphaAt(f, x, y);
      const double dx = x + 0.5 - m.x, dy = y + 0.5 - m.y;
      m.xx += a * dx * dx;
      m.rr += a * (dx * dx + dy * dy);
    }
  m.xx /= m.mass;
  m.rr /= m.mass;
  return m;
}

bool sameBits(const FrameBuffers& a, const FrameBuffers& b) { return a.rgba == b.rgba; }

}  // namespace

// A lens of radius 0 is the pinhole, whatever its focus; a shutter of 0 is a still instant.
TEST(CameraBlur, ApertureAndShutterZeroAreBitIdenticalToThePinhole) {
  const FrameBuffers pinhole = renderAt(dotTimeline("position: [0.3, 0.2, 4]", "samples: 4"), 0);
  EXPECT_TRUE(sameBits(
      pinhole,
      renderAt(dotTimeline("position: [0.3, 0.2, 4], aperture: 0, focus_distance: 1.5", "samples: 4, shutter: 0"), 0)));
  // A shutter on a timeline where nothing moves: each sample uploads its own state, the same numbers.
  EXPECT_TRUE(sameBits(pinhole, renderAt(dotTimeline("position: [0.3, 0.2, 4]", "samples: 4, shutter: 0.5"), 1.0)));
  // The same frame with a lens is another image (the test can fail).
  EXPECT_FALSE(sameBits(
      pinhole, renderAt(dotTimeline("position: [0.3, 0.2, 4], aperture: 0.1, focus_distance: 2", "samples: 4"), 0)));
}

// Out of focus a point blurs into the thin lens's circle of confusion: at depth z = 2f its
// diameter on the film is 2 A |1/f - 1/z| (tan units). A uniform disk of diameter c has a second
// moment c^2 / 8 about its centre, added to the sharp dot's own: the blur's width is measured
// from the moments' difference. In focus, the lens moves nothing.
TEST(CameraBlur, APointOutOfFocusBlursIntoTheCircleOfConfusion) {
  const double aperture = 0.27, focus = kDotDepth / 2;
  const std::string render = "samples: 64";
  const Moments sharp = momentsOf(renderAt(dotTimeline("position: [0, 0, 4]", render), 0));
  // Focused on a point off the axis at the dot's depth (4; its distance, 5.8, would blur the dot by 8 px).
  const Moments focused =
      momentsOf(renderAt(dotTimeline("position: [0, 0, 4], aperture: 0.27, focus: {point: [3, 3, 0]}", render), 0));
  const Moments blurred =
      momentsOf(renderAt(dotTimeline("position: [0, 0, 4], aperture: 0.27, focus_distance: 2", render), 0));
  EXPECT_GT(sharp.rr, 4.0);  // the dot: about 4 px in radius, r^2 / 2 = 8
  EXPECT_LT(sharp.rr, 12.0);
  EXPECT_NEAR(focused.rr, sharp.rr, 0.5);
  const double expected = 2 * aperture * std::abs(1 / focus - 1 / kDotDepth) / kPixel;  // 24 px
  const double measured = std::sqrt(8 * (blurred.rr - sharp.rr));
  std::printf("circle of confusion: %.2f px measured, %.2f expected\n", measured, expected);
  EXPECT_NEAR(measured, expected, 0.15 * expected) << "expected a circle of confusion " << expected << " px wide";
  // The blur keeps the point's light: the same coverage, spread out, centred where it was.
  EXPECT_NEAR(blurred.mass, sharp.mass, 0.02 * sharp.mass);
  EXPECT_NEAR(blurred.x, sharp.x, 0.5);
  EXPECT_NEAR(blurred.y, sharp.y, 0.5);
}

// A camera moving sideways at v world units per second with shutter s moves a point at depth z
// by v s / fps / z (tan units) while the shutter is open: a uniform smear of that length L,
// whose second moment along the motion is L^2 / 12, added to the dot's own.
TEST(CameraBlur, ACameraMovingSidewaysSmearsOverTheShutterInterval) {
  const double v = 24, shutter = 0.5, fps = 24;
  const std::string keys =
      "position: {interpolation: linear, keys: [{time: 0s, value: [-24, 0, 4]}, {time: 2s, value: [24, 0, 4]}]}, "
      "look_at: {interpolation: linear, keys: [{time: 0s, value: [-24, 0, 0]}, {time: 2s, value: [24, 0, 0]}]}";
  const Moments still = momentsOf(renderAt(dotTimeline(keys, "samples: 32"), 1.0));
  const Moments moving = momentsOf(renderAt(dotTimeline(keys, "samples: 32, shutter: 0.5"), 1.0));
  const double expected = v * shutter / fps / kDotDepth / kPixel;  // 22 px
  const double measured = std::sqrt(12 * (moving.xx - still.xx));
  std::printf("smear: %.2f px measured, %.2f expected\n", measured, expected);
  EXPECT_NEAR(measured, expected, 0.15 * expected) << "expected a smear " << expected << " px long";
  // Along the motion only, centred on the frame's time.
  EXPECT_NEAR(moving.rr - moving.xx, still.rr - still.xx, 0.5);
  EXPECT_NEAR(moving.x, still.x, 0.5);
}

// The Menger sponge's front face (z = 1) seen square on from z = 4, near its right edge (x = 1),
// on the rows where the face has no hole near the edge (y = 1/6). The camera stands at x =
// 0.794, so that no point of the lens sees the side face round the edge and the edge (the face
// grown by the hit threshold) falls on a pixel boundary, between columns 59 and 60: the pinhole's
// edge is then a step, 0.8 px wide between pixel centres. Focused on the face, the edge stays as
// sharp however wide the lens; focused at half its depth, it spreads over its circle of confusion.
TEST(CameraBlur, AnEdgeAtTheFocusDistanceStaysSharp) {
  const auto menger = [](const std::string& lens) {
    return timeline::parseTimeline(
        "version: 1\n"
        "output: {resolution: [96, 54], fps: 24, frames: 1}\n"
        "render: {max_steps: 300, max_distance: 20, samples: 16}\n"
        "fractal:\n"
        "  iterations: 8\n"
        "  scale: 3\n"
        "  offset: [-2, -2, -2]\n"
        "  operators:\n"
        "    - plane_fold: {normal: [1, 0, 0]}\n"
        "    - plane_fold: {normal: [0, 1, 0]}\n"
        "    - plane_fold: {normal: [0, 0, 1]}\n"
        "    - plane_fold: {normal: [1, -1, 0]}\n"
        "    - plane_fold: {normal: [1, 0, -1]}\n"
        "    - plane_fold: {normal: [0, 1, -1]}\n"
        "    - plane_fold: {normal: [0, 0, 1], distance: 0.3333333}\n"
        "camera: {position: [0.794, 0.1666667, 4], look_at: [0.794, 0.1666667, 0], up: [0, 1, 0], fov: 20" +
            lens + "}\n" + kFlatLook,
        "menger.yaml");
  };
  // The columns where the coverage of rows 26 and 27 (either side of y = 1/6) crosses 0.9 and
  // 0.1, by linear interpolation between pixel centres.
  const auto edgeWidth = [](const FrameBuffers& f) {
    std::vector<double> profile(static_cast<size_t>(f.width));
    for (int x = 0; x < f.width; ++x)
      for (const int y : {26, 27}) profile[static_cast<size_t>(x)] += 0.5 * alphaAt(f, x, y);
    const auto crossing = [&](double level) {
      for (int x = 50; x < 70; ++x) {
        const double a = profile[static_cast<size_t>(x)], b = profile[static_cast<size_t>(x) + 1];
        if (a >= level && b < level) return x + (a - level) / (a - b);
      }
      ADD_FAILURE() << "no crossing of " << level << " near the edge";
      return 0.0;
    };
    return crossing(0.1) - crossing(0.9);
  };
  const FrameBuffers pinhole = renderAt(menger(""), 0);
  const FrameBuffers focused = renderAt(menger(", aperture: 0.1, focus_distance: 3"), 0);
  const FrameBuffers nearer = renderAt(menger(", aperture: 0.1, focus_distance: 1.5"), 0);
  EXPECT_LE(edgeWidth(pinhole), 1.5);
  EXPECT_LE(edgeWidth(focused), 1.5);
  // The coverage as the pinhole's, to within one of the 16 samples: the surface lies a hit
  // threshold in front of the focus plane, so a sample a hair from the edge may fall either way
  // on another device's rounding (lavapipe's agree bit for bit).
  for (const int x : {57, 58, 59, 60, 61, 62})
    for (const int y : {26, 27})
      EXPECT_NEAR(alphaAt(focused, x, y), alphaAt(pinhole, x, y), 1.0 / 16 + 1e-6) << x << ", " << y;
  // Focused at half its depth: a circle of confusion c = 2 x 0.1 x (1/1.5 - 1/3) / (2 tan(10
  // degrees) / 54) = 10.2 px; an edge blurred by a uniform disk of diameter c rises from 10 % to
  // 90 % over 0.687 c (where a disk's segment holds 10 % of its area: 0.687 of its radius from the
  // centre, either side). The face's holes above and below the rows lie in the disk too: 20 %.
  const double coc = 2 * 0.1 * (1 / 1.5 - 1 / 3.0) / (2 * std::tan(10 * 3.14159265358979323846 / 180) / 54);
  std::printf("edge 10-90 %%: pinhole %.2f px, in focus %.2f px, at twice the focus distance %.2f px (%.2f expected)\n",
              edgeWidth(pinhole), edgeWidth(focused), edgeWidth(nearer), 0.687 * coc);
  EXPECT_NEAR(edgeWidth(nearer), 0.687 * coc, 0.2 * 0.687 * coc);
}

// A shutter evaluates the whole timeline at each sample's time, one in each eighth of the
// interval around the frame's: the camera (24 units a second) is where it is at that time.
// Without a shutter there is nothing to evaluate twice.
TEST(CameraBlur, EachSampleIsAFrameStateAtItsOwnTime) {
  const timeline::Timeline t = dotTimeline(
      "position: {interpolation: linear, keys: [{time: 0s, value: [-24, 0, 4]}, {time: 2s, value: [24, 0, 4]}]}",
      "samples: 8, shutter: 0.5");
  const FrameStates states = evaluateFrame(t, 1.0);
  ASSERT_EQ(states.atSamples.size(), 8u);
  std::vector<int> strata;
  for (const scene::FrameState& sample : states.atSamples) {
    // The shutter is open 0.5 / 24 s around 1 s.
    const double u = (sample.timeSeconds - 1.0) / (0.5 / 24) + 0.5;
    strata.push_back(static_cast<int>(std::floor(u * 8)));
    EXPECT_NEAR(u * 8 - std::floor(u * 8), 0.5, 1e-6);  // a stratum's centre
    EXPECT_NEAR(sample.camera.position.x, 24 * (sample.timeSeconds - 1.0), 1e-5);
    EXPECT_EQ(sample.frame, states.frame.frame);
  }
  std::ranges::sort(strata);
  EXPECT_EQ(strata, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_TRUE(evaluateFrame(dotTimeline("position: [0, 0, 4]", "samples: 8"), 1.0).atSamples.empty());
}

}  // namespace fracaleido::job
