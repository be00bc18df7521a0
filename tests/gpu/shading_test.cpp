// Whole frames with the shading of docs/shading.md: the AO modes against each other and against no
// AO, trap colours against the CPU twins, anti-aliasing against a 16-sample reference, fog,
// the background plane, the AOVs' conventions, GPU timestamps, and bit-identical reruns.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include <glm/geometric.hpp>

#include "core/errors.h"
#include "fractal/palette.h"
#include "gpu_test_support.h"
#include "render/background.h"
#include "render/frame_renderer.h"
#include "render/sample_pattern.h"
#include "scene/camera.h"

namespace fracaleido::render {
namespace {

using testing::frameOf;
using testing::GpuTest;
using testing::renderOnce;
using testing::sameBuffers;

bool hit(const FrameBuffers& f, size_t i) { return f.rgba[4 * i + 3] == 1.0f; }
glm::vec3 vec3At(const std::vector<float>& plane, size_t i) {
  return {plane[3 * i], plane[3 * i + 1], plane[3 * i + 2]};
}

// The Devils Hedron as timelines/devils-hedron.yaml frames it (12 iterations, for speed).
scene::FrameState devilsHedronFrame(glm::ivec2 resolution) {
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), resolution);
  frame.camera.position = {-1.32f, -2.15f, 1.15f};
  frame.camera.up = {0, 0, 1};
  frame.camera.fovDegrees = 56;
  frame.march.maxDistance = glm::length(frame.camera.position) + 25.0f;
  frame.lights[0].direction = glm::normalize(glm::vec3(-1, 1, -1));
  return frame;
}

// The hit point of pixel i, from its depth: the camera position + depth * the ray scaled to a
// unit step along the view axis (shaders/camera.glsl viewRay).
glm::vec3 hitPoint(const scene::FrameState& frame, const FrameBuffers& f, size_t i) {
  const scene::CameraBasis basis = scene::cameraBasis(frame.camera, frame.resolution);
  const auto x = float(i % size_t(f.width)), y = float(i / size_t(f.width));
  const glm::vec3 dir = scene::primaryRay(basis, frame.resolution, x + 0.5f, y + 0.5f);
  return basis.position + dir * (f.aovs[aov::kDepth][i] / glm::dot(dir, basis.forward));
}

// Pearson correlation of two AO planes over the pixels both frames hit.
double aoCorrelation(const FrameBuffers& a, const FrameBuffers& b) {
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, n = 0;
  for (size_t i = 0; i < a.pixelCount(); ++i) {
    if (!hit(a, i) || !hit(b, i)) continue;
    const double x = a.aovs[aov::kAo][i], y = b.aovs[aov::kAo][i];
    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y, n += 1;
  }
  const double cov = sxy / n - (sx / n) * (sy / n);
  return cov / std::sqrt((sxx / n - (sx / n) * (sx / n)) * (syy / n - (sy / n) * (sy / n)));
}

}  // namespace

TEST_F(GpuTest, AoOffOrRadiusZeroLeavesNoOcclusion) {
  scene::FrameState frame = devilsHedronFrame({64, 36});
  frame.ao.enabled = false;
  const FrameBuffers off = renderOnce(frame);
  for (float ao : off.aovs[aov::kAo]) ASSERT_EQ(ao, 1.0f);
  frame.ao.enabled = true;
  frame.ao.radius = 0;
  for (scene::AoMode mode : {scene::AoMode::Hbao, scene::AoMode::De}) {
    frame.ao.mode = mode;
    const FrameBuffers zero = renderOnce(frame);
    for (float ao : zero.aovs[aov::kAo]) ASSERT_EQ(ao, 1.0f);
    EXPECT_EQ(zero.rgba, off.rgba) << "ao = 1 shades exactly as no AO";
  }
}

TEST_F(GpuTest, AoDarkensOnlyTheAmbientTerm) {
  // rgb(no AO) - rgb(AO) = albedo * light * ambient * (1 - ao), pixel by pixel.
  scene::FrameState frame = devilsHedronFrame({96, 54});
  frame.ao.radius = 0.3f;
  frame.shading.ambient = 0.5f;
  frame.lights[0].intensity = 1.2f;
  for (scene::AoMode mode : {scene::AoMode::Hbao, scene::AoMode::De}) {
    frame.ao.mode = mode;
    frame.ao.enabled = true;
    const FrameBuffers on = renderOnce(frame);
    frame.ao.enabled = false;
    const FrameBuffers off = renderOnce(frame);
    size_t occluded = 0;
    for (size_t i = 0; i < on.pixelCount(); ++i) {
      if (!hit(on, i)) continue;
      occluded += on.aovs[aov::kAo][i] < 0.9f;
      for (size_t c = 0; c < 3; ++c) {
        const float expected = on.aovs[aov::kAlbedo][3 * i + c] * 1.2f * 0.5f * (1.0f - on.aovs[aov::kAo][i]);
        ASSERT_NEAR(off.rgba[4 * i + c] - on.rgba[4 * i + c], expected, 1e-5f) << "pixel " << i;
      }
    }
    EXPECT_GT(occluded, 20u) << (mode == scene::AoMode::Hbao ? "hbao" : "de");
  }
}

// Concave pixels (normals converging: (n_q - n_p) . (P_q - P_p) < 0 towards the neighbours,
// the discrete shape operator) are darker than convex ones (normals diverging), in both modes.
TEST_F(GpuTest, AoDarkensConcavePixelsMoreThanConvexOnTheFractal) {
  scene::FrameState frame = devilsHedronFrame({160, 90});
  frame.ao.radius = 0.2f;
  for (scene::AoMode mode : {scene::AoMode::Hbao, scene::AoMode::De}) {
    frame.ao.mode = mode;
    const FrameBuffers f = renderOnce(frame);
    double concave = 0, convex = 0;
    size_t concaveCount = 0, convexCount = 0;
    for (int y = 1; y + 1 < f.height; ++y)
      for (int x = 1; x + 1 < f.width; ++x) {
        const size_t i = size_t(y) * size_t(f.width) + size_t(x);
        if (!hit(f, i)) continue;
        const glm::vec3 p = hitPoint(frame, f, i), n = vec3At(f.aovs[aov::kNormal], i);
        double curvature = 0;
        int neighbours = 0;
        for (const size_t j : {i - 1, i + 1, i - size_t(f.width), i + size_t(f.width)}) {
          // Only neighbours on the same piece of surface (depth within 2 %).
          const std::vector<float>& depth = f.aovs[aov::kDepth];
          if (!hit(f, j) || std::abs(depth[j] - depth[i]) > 0.02f * depth[i]) continue;
          const glm::vec3 dp = hitPoint(frame, f, j) - p;
          curvature += glm::dot(vec3At(f.aovs[aov::kNormal], j) - n, dp) / glm::dot(dp, dp);
          ++neighbours;
        }
        if (neighbours < 3) continue;
        curvature /= neighbours;
        if (curvature < -2) concave += f.aovs[aov::kAo][i], ++concaveCount;
        if (curvature > 2) convex += f.aovs[aov::kAo][i], ++convexCount;
      }
    ASSERT_GT(concaveCount, 50u);
    ASSERT_GT(convexCount, 50u);
    concave /= double(concaveCount);
    convex /= double(convexCount);
    std::cout << "  " << (mode == scene::AoMode::Hbao ? "hbao" : "de") << ": mean AO " << concave << " on "
              << concaveCount << " concave pixels, " << convex << " on " << convexCount << " convex ones\n";
    EXPECT_LT(concave, convex - 0.02);
  }
}

// How close HBAO gets to the view-independent DE-based AO (docs/shading.md, "How close HBAO
// gets"): Pearson correlation over the pixels both hit, at the shipped defaults.
TEST_F(GpuTest, HbaoAgreesWithDeAo) {
  scene::FrameState frame = devilsHedronFrame({320, 180});
  frame.ao.mode = scene::AoMode::Hbao;
  const FrameBuffers hbao = renderOnce(frame);
  frame.ao.mode = scene::AoMode::De;
  frame.ao.steps = 32;  // the reference, converged in its sample count
  const FrameBuffers de = renderOnce(frame);
  const double r = aoCorrelation(hbao, de);
  std::cout << "  HBAO vs DE-AO correlation " << r << " (measured 0.644 when the threshold was set)\n";
  EXPECT_GT(r, 0.6);
}

TEST_F(GpuTest, TrapColoursEqualTheCpuReference) {
  scene::FrameState frame = devilsHedronFrame({64, 36});
  frame.ao.enabled = false;
  frame.coloring.traps = {{0.4f, -0.2f, 0.9f}, glm::normalize(glm::vec3(1, 2, 2)), 0.3f};
  frame.coloring.paletteFrequency = 1.7f;
  frame.coloring.paletteOffset = 0.25f;
  const fractal::DistanceEstimator de(frame.fractal);
  using Mode = scene::ColoringMode;
  for (Mode mode : {Mode::OrbitTrap, Mode::OriginTrap, Mode::PlaneTrap, Mode::PointTrap, Mode::Solid}) {
    frame.coloring.mode = mode;
    const FrameBuffers f = renderOnce(frame);
    size_t hits = 0, trapAgrees = 0;
    for (size_t i = 0; i < f.pixelCount(); ++i) {
      if (!hit(f, i)) continue;
      ++hits;
      const glm::vec3 trap = vec3At(f.aovs[aov::kTrap], i), albedo = vec3At(f.aovs[aov::kAlbedo], i);
      // The GPU trap value against the CPU twin at the hit point (rebuilt from depth, so
      // rounded slightly differently: 1e-3).
      const glm::vec3 p = hitPoint(frame, f, i);
      const fractal::TrapDistances cpu = de.trapDistances(p, frame.coloring.traps);
      glm::vec3 expectedTrap(0), expectedAlbedo = frame.coloring.solid;
      if (mode == Mode::OrbitTrap) {
        expectedTrap = de.orbitTrapWeights(p);
        expectedAlbedo =
            trap.x * frame.coloring.colors[0] + trap.y * frame.coloring.colors[1] + trap.z * frame.coloring.colors[2];
      } else if (mode != Mode::Solid) {
        expectedTrap.x = mode == Mode::OriginTrap ? cpu.origin : mode == Mode::PlaneTrap ? cpu.plane : cpu.point;
        expectedAlbedo = fractal::paletteColor(frame.coloring.palette, trap.x * 1.7f + 0.25f);
      }
      trapAgrees += glm::length(trap - expectedTrap) <= 1e-3f * std::max(1.0f, glm::length(expectedTrap));
      // The colour of the GPU's own trap value: exactly the CPU palette (up to cos and pow).
      ASSERT_LE(glm::length(albedo - expectedAlbedo), 3e-4f) << "pixel " << i << " mode " << int(mode);
    }
    EXPECT_GT(hits, 100u);
    EXPECT_GE(double(trapAgrees), 0.98 * double(hits)) << "mode " << int(mode);
  }
}

TEST_F(GpuTest, AGradientColoursEveryTrapModeAsTheCpuTwin) {
  // The albedo AOV of each hit against fractal::gradientColor at the GPU's own trap value: the
  // orbit trap's dominant weight, a classic trap's palette argument repeating every unit.
  scene::FrameState frame = devilsHedronFrame({64, 36});
  frame.ao.enabled = false;
  frame.coloring.paletteFrequency = 1.7f;
  frame.coloring.paletteOffset = 0.25f;
  frame.coloring.gradient = {{0.0f, {0.01f, 0.0f, 0.1f}}, {0.4f, {0.9f, 0.1f, 0.0f}}, {1.0f, {1.0f, 0.9f, 0.6f}}};
  using Mode = scene::ColoringMode;
  for (Mode mode : {Mode::OrbitTrap, Mode::OriginTrap, Mode::PointTrap}) {
    frame.coloring.mode = mode;
    const FrameBuffers f = renderOnce(frame);
    size_t hits = 0;
    float lowest = 1, highest = 0;
    for (size_t i = 0; i < f.pixelCount(); ++i) {
      if (!hit(f, i)) continue;
      ++hits;
      const glm::vec3 trap = vec3At(f.aovs[aov::kTrap], i), albedo = vec3At(f.aovs[aov::kAlbedo], i);
      float t = 0;
      if (mode == Mode::OrbitTrap) {
        t = fractal::orbitTrapGradientPosition(trap);
      } else {
        const float x = trap.x * 1.7f + 0.25f;
        t = x - std::floor(x);
      }
      lowest = std::min(lowest, t), highest = std::max(highest, t);
      const glm::vec3 expected = fractal::gradientColor(frame.coloring.gradient, t);
      // The albedo AOV is half floats.
      ASSERT_LE(glm::length(albedo - expected), 2e-3f) << "pixel " << i << " mode " << int(mode) << " t " << t;
    }
    EXPECT_GT(hits, 100u);
    EXPECT_GT(highest - lowest, 0.3f) << "mode " << int(mode) << ": the gradient was barely used";
  }
}

TEST_F(GpuTest, FourSamplesGiveCoverageAlphaAndSmallerEdgeError) {
  scene::FrameState frame = devilsHedronFrame({96, 54});
  frame.march.samples = 16;
  const FrameBuffers reference = renderOnce(frame);
  frame.march.samples = 4;
  const FrameBuffers four = renderOnce(frame);
  frame.march.samples = 1;
  const FrameBuffers one = renderOnce(frame);

  size_t fractional = 0, edges = 0;
  double errorOne = 0, errorFour = 0;
  for (size_t i = 0; i < four.pixelCount(); ++i) {
    const float a = four.rgba[4 * i + 3];
    ASSERT_EQ(a * 4.0f, std::round(a * 4.0f)) << "coverage of 4 samples, pixel " << i;
    fractional += a > 0.0f && a < 1.0f;
    const float ref = reference.rgba[4 * i + 3];
    if (ref == 0.0f || ref == 1.0f) continue;  // edges: where the reference is partly covered
    ++edges;
    for (size_t c = 0; c < 4; ++c) {
      errorOne += std::abs(one.rgba[4 * i + c] - reference.rgba[4 * i + c]);
      errorFour += std::abs(four.rgba[4 * i + c] - reference.rgba[4 * i + c]);
    }
  }
  std::cout << "  " << fractional << " fractional-alpha pixels at 4 samples; mean |error| over " << edges
            << " edge pixels: " << errorOne / double(edges) << " (1 sample), " << errorFour / double(edges)
            << " (4 samples)\n";
  EXPECT_GT(fractional, 100u);
  EXPECT_LT(errorFour, 0.6 * errorOne);
}

TEST_F(GpuTest, AovsWithSamplesFollowTheirConventions) {
  scene::FrameState frame = devilsHedronFrame({64, 36});
  frame.march.samples = 4;
  frame.coloring.mode = scene::ColoringMode::OriginTrap;
  const FrameBuffers f = renderOnce(frame);
  ASSERT_EQ(f.aovs[aov::kAo].size(), f.pixelCount());
  ASSERT_EQ(f.aovs[aov::kAlbedo].size(), 3 * f.pixelCount());
  ASSERT_EQ(f.aovs[aov::kTrap].size(), 3 * f.pixelCount());
  for (size_t i = 0; i < f.pixelCount(); ++i) {
    const float a = f.rgba[4 * i + 3];
    ASSERT_GE(f.aovs[aov::kAo][i], 0.0f);
    ASSERT_LE(f.aovs[aov::kAo][i], 1.0f);
    ASSERT_GT(f.aovs[aov::kSteps][i], 0.0f);  // a sky pixel may count only its share of its block's cone
    if (a == 0.0f) {
      ASSERT_TRUE(std::isinf(f.aovs[aov::kDepth][i])) << "no sample hit: no depth";
      ASSERT_EQ(f.aovs[aov::kAo][i], 1.0f);
      ASSERT_EQ(vec3At(f.aovs[aov::kAlbedo], i), glm::vec3(0));
      ASSERT_EQ(vec3At(f.aovs[aov::kNormal], i), glm::vec3(0));
      ASSERT_EQ(vec3At(f.aovs[aov::kPosition], i), glm::vec3(0));
    } else {
      ASSERT_TRUE(std::isfinite(f.aovs[aov::kDepth][i])) << "the front-most hit's depth, pixel " << i;
      ASSERT_NEAR(glm::length(vec3At(f.aovs[aov::kNormal], i)), 1.0f, 1e-4f)
          << "the front-most hit's normal, not an average";
      ASSERT_GT(f.aovs[aov::kTrap][3 * i], 0.0f);
    }
  }
}

// P (core/aovs.h): the world-space point of the front-most hit, as the march found it: on
// every hit pixel the camera position + Z · the ray through the sample's position scaled to a
// unit step along the view axis (shaders/camera.glsl viewRay; the CPU twin scene::primaryRay),
// 0 on a miss. With 4 samples the point is one of the pixel's four sample rays at the
// front-most depth: the samples' rays are a few hundredths apart at these depths, so a point
// of another sample, of a sample behind, or an average of them, is far outside the tolerance.
TEST_F(GpuTest, PositionIsTheFrontMostHitsWorldPoint) {
  scene::FrameState frame = devilsHedronFrame({64, 36});
  frame.coloring.mode = scene::ColoringMode::OriginTrap;
  const scene::CameraBasis basis = scene::cameraBasis(frame.camera, frame.resolution);
  // The point at depth z along the ray through image position (x, y).
  const auto pointAt = [&](float x, float y, float z) {
    const glm::vec3 dir = scene::primaryRay(basis, frame.resolution, x, y);
    return basis.position + dir * (z / glm::dot(dir, basis.forward));
  };
  for (const int samples : {1, 4}) {
    SCOPED_TRACE(std::to_string(samples) + " samples");
    frame.march.samples = samples;
    const FrameBuffers f = renderOnce(frame);
    const std::vector<float>& position = f.aovs[aov::kPosition];
    ASSERT_EQ(position.size(), 3 * f.pixelCount());
    const std::vector<glm::vec2> jitter = samplePositions(samples);
    size_t hits = 0, edges = 0, offCentre = 0;
    double largest = 0;
    for (size_t i = 0; i < f.pixelCount(); ++i) {
      const glm::vec3 p = vec3At(position, i);
      const float a = f.rgba[4 * i + 3], z = f.aovs[aov::kDepth][i];
      if (a == 0.0f) {
        ASSERT_EQ(p, glm::vec3(0)) << "nothing hit, pixel " << i;
        continue;
      }
      ++hits;
      edges += a < 1.0f;
      const auto x = float(i % size_t(f.width)), y = float(i / size_t(f.width));
      // The sample whose ray holds P, and how far P is from it (float rounding: the GPU marches
      // t along its unit ray, the CPU rebuilds the point from the depth).
      double nearest = INFINITY;
      for (const glm::vec2 s : jitter)
        nearest = std::min(nearest, double(glm::length(p - pointAt(x + s.x, y + s.y, z))));
      const double tolerance = 1e-4 * std::max(1.0, double(z));
      ASSERT_LE(nearest, tolerance) << "pixel " << i << " P " << p.x << "," << p.y << "," << p.z << " Z " << z;
      largest = std::max(largest, nearest / tolerance);
      offCentre += glm::length(p - pointAt(x + 0.5f, y + 0.5f, z)) > 10 * tolerance;
    }
    std::cout << "  " << samples << " samples: " << hits << " hits, " << edges << " partly covered, P within "
              << largest << " of the tolerance; " << offCentre << " off the pixel centre's ray\n";
    EXPECT_GT(hits, 500u);
    if (samples > 1) {
      EXPECT_GT(edges, 50u);  // silhouettes, where the samples hit at different depths or miss
      EXPECT_GE(double(offCentre), 0.95 * double(hits));  // a sample's point (none is at the centre)
    }
  }
}

TEST_F(GpuTest, FogFadesColourAndCoverageAlike) {
  scene::FrameState frame = devilsHedronFrame({64, 36});
  const FrameBuffers clear = renderOnce(frame);
  frame.fog = {true, 0.4f};
  const FrameBuffers foggy = renderOnce(frame);
  size_t hits = 0;
  for (size_t i = 0; i < clear.pixelCount(); ++i) {
    if (!hit(clear, i)) {
      ASSERT_EQ(foggy.rgba[4 * i + 3], 0.0f);
      continue;
    }
    ++hits;
    const glm::vec3 p = hitPoint(frame, clear, i);
    const float t = glm::length(p - frame.camera.position);
    const float transmittance = std::exp(-(0.4f * t) * (0.4f * t));
    ASSERT_NEAR(foggy.rgba[4 * i + 3], transmittance, 1e-4f) << "pixel " << i;
    for (size_t c = 0; c < 3; ++c) ASSERT_NEAR(foggy.rgba[4 * i + c], clear.rgba[4 * i + c] * transmittance, 1e-5f);
    ASSERT_EQ(foggy.aovs[aov::kAo][i], clear.aovs[aov::kAo][i]) << "AOVs are of the surface, without fog";
  }
  EXPECT_GT(hits, 100u);
}

TEST_F(GpuTest, BackgroundIsAPlaneOfItsOwnNotInTheColour) {
  scene::FrameState frame = devilsHedronFrame({32, 18});
  frame.background = {0.1f, 0.2f, 0.3f};
  FrameBuffers f = renderOnce(frame);
  EXPECT_TRUE(f.background.empty()) << "a uniform background is the sink's colour, no plane";
  const std::vector<float> uniform = backgroundPlane(frame);
  ASSERT_EQ(uniform.size(), 3 * f.pixelCount());
  for (size_t i = 0; i < f.pixelCount(); ++i) ASSERT_EQ(vec3At(uniform, i), frame.background);
  frame.backgroundBottom = glm::vec3(0.9f, 0.7f, 0.5f);
  f = renderOnce(frame);
  ASSERT_EQ(f.background.size(), 3 * f.pixelCount());
  // Row centres: y + 0.5 of 18 rows.
  const glm::vec3 top = vec3At(f.background, 0), bottom = vec3At(f.background, f.pixelCount() - 1);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(top[c], frame.background[c] + (0.5f / 18) * ((*frame.backgroundBottom)[c] - frame.background[c]),
                1e-6f);
    EXPECT_NEAR(bottom[c], frame.background[c] + (17.5f / 18) * ((*frame.backgroundBottom)[c] - frame.background[c]),
                1e-6f);
  }
  for (size_t i = 0; i < f.pixelCount(); ++i) {
    if (!hit(f, i)) {
      ASSERT_EQ(f.rgba[4 * i], 0.0f) << "the EXR's RGB never holds the background";
    }
  }
}

TEST_F(GpuTest, FramesAreBitIdenticalAcrossRuns) {
  scene::FrameState frame = devilsHedronFrame({64, 36});
  frame.march.samples = 4;
  frame.coloring.mode = scene::ColoringMode::PlaneTrap;
  FrameRenderer renderer(context(), compiler(), testing::stackOf(frame.fractal), frame.resolution);
  const FrameBuffers first = renderer.render(frame);
  EXPECT_TRUE(sameBuffers(first, renderer.render(frame)));
  EXPECT_TRUE(sameBuffers(first, renderOnce(frame)));
  frame.ao.mode = scene::AoMode::De;
  EXPECT_TRUE(sameBuffers(renderOnce(frame), renderOnce(frame)));
}

TEST_F(GpuTest, GpuTimestampsTimeEachPass) {
  ASSERT_TRUE(context().supportsTimestamps()) << "lavapipe writes timestamps";
  scene::FrameState frame = devilsHedronFrame({64, 36});
  frame.march.samples = 2;
  FrameRenderer renderer(context(), compiler(), testing::stackOf(frame.fractal), frame.resolution);
  renderer.render(frame);
  const GpuPassSeconds hbao = renderer.lastTimings().gpu;
  EXPECT_EQ(renderer.lastTimings().samples, 2);
  for (double seconds : {hbao.cone, hbao.march, hbao.surface, hbao.hbao, hbao.blur, hbao.shade, hbao.copy}) {
    EXPECT_GT(seconds, 0.0);
    EXPECT_LT(seconds, 10.0);
  }
  EXPECT_NEAR(hbao.total(),
              hbao.cone + hbao.march + hbao.marchRest + hbao.surface + hbao.hbao + hbao.blur + hbao.shade + hbao.copy,
              1e-12);
  frame.ao.mode = scene::AoMode::De;
  renderer.render(frame);
  EXPECT_EQ(renderer.lastTimings().gpu.hbao, 0.0) << "DE-based AO runs inside the surface pass";
  EXPECT_EQ(renderer.lastTimings().gpu.blur, 0.0);
}

TEST_F(GpuTest, CountsOutsideTheirRangesAreInternalErrors) {
  const scene::FrameState good = devilsHedronFrame({16, 9});
  FrameRenderer renderer(context(), compiler(), testing::stackOf(good.fractal), good.resolution);
  const auto rejects = [&](auto change) {
    scene::FrameState frame = good;
    change(frame);
    EXPECT_THROW(renderer.render(frame), InternalError);
  };
  rejects([](scene::FrameState& f) { f.march.samples = 0; });
  rejects([](scene::FrameState& f) { f.march.samples = 65; });
  rejects([](scene::FrameState& f) { f.fractal.iterations = 0; });
  rejects([](scene::FrameState& f) { f.march.maxSteps = 0; });
  rejects([](scene::FrameState& f) { f.ao.directions = 0; });
  rejects([](scene::FrameState& f) { f.ao.steps = 33; });
  rejects([](scene::FrameState& f) { f.ao.blurRadius = 17; });
  EXPECT_NO_THROW(renderer.render(good));
}

}  // namespace fracaleido::render
