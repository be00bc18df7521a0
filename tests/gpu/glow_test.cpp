// Glow (march.comp's smallest DE per ray, gGlow; shade.comp's emission) against the CPU march's
// smallest DE over the same rays (fractal::march), and what it leaves alone.
#include <cmath>

#include <glm/geometric.hpp>

#include "gpu_test_support.h"
#include "render/frame_renderer.h"
#include "scene/camera.h"

namespace fracaleido::render {
namespace {

using testing::frameOf;
using testing::GpuTest;
using testing::renderOnce;
using testing::sameBuffers;
using testing::stackOf;

// Devils Hedron, black, with white glow of strength 1: a miss's RGB is the glow itself.
scene::FrameState glowFrame(glm::ivec2 resolution) {
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), resolution);
  frame.glow = {true, {1, 1, 1}, 1.0f, 20.0f};
  return frame;
}

// The glow shade.comp gives a ray whose smallest DE is d.
float glowOf(float d, const scene::GlowState& glow) {
  const float tail = std::exp(-scene::kGlowReach);
  return glow.strength * std::max(std::exp(-glow.falloff * d) - tail, 0.0f) / (1.0f - tail);
}

// The CPU march's smallest DE along each pixel centre's ray, in a bounding sphere grown to the
// glow's reach, as packFrameUniforms grows it.
std::vector<float> cpuClosest(const scene::FrameState& frame) {
  const fractal::DistanceEstimator de(frame.fractal);
  const scene::CameraBasis basis = scene::cameraBasis(frame.camera, frame.resolution);
  const float cone = scene::coneFactor(basis, frame.resolution.y, frame.march.detail);
  fractal::MarchSettings settings = testing::cpuMarchSettings(frame, cone);
  settings.boundingRadius =
      fractal::boundingRadius(frame.fractal, std::max(frame.march.maxDistance * cone, scene::glowReach(frame.glow)));
  std::vector<float> closest;
  for (int y = 0; y < frame.resolution.y; ++y)
    for (int x = 0; x < frame.resolution.x; ++x) {
      const glm::vec3 dir = scene::primaryRay(basis, frame.resolution, float(x) + 0.5f, float(y) + 0.5f);
      closest.push_back(fractal::march(de, basis.position, dir, settings).closest);
    }
  return closest;
}

bool miss(const FrameBuffers& f, size_t i) { return f.rgba[4 * i + 3] == 0.0f; }

TEST_F(GpuTest, GlowOfTheMissesIsTheCpuMarchsClosestApproach) {
  // Every pixel marched from its own sphere entry (no cone pass), as the CPU march does: the
  // same samples, so the same smallest DE up to rounding. Then with the cone pass, whose
  // hand-over at the glow's reach moves the samples along the ray a little.
  const scene::FrameState frame = glowFrame({96, 54});
  const std::vector<float> cpu = cpuClosest(frame);
  for (const bool cone : {false, true}) {
    const FrameBuffers gpu = renderOnce(frame, {.coneMarch = cone});
    size_t misses = 0, glowing = 0, dark = 0, close = 0;
    double error = 0;
    for (size_t i = 0; i < gpu.pixelCount(); ++i) {
      if (!miss(gpu, i)) continue;
      ++misses;
      const float expected = glowOf(cpu[i], frame.glow);
      const float g = gpu.rgba[4 * i];
      EXPECT_EQ(gpu.rgba[4 * i + 1], g) << "white glow: R = G = B";
      error += std::abs(g - expected);
      close += std::abs(g - expected) < (cone ? 0.05f : 2e-3f);
      glowing += g > 0.05f;
      if (expected == 0.0f) dark += g == 0.0f;
    }
    EXPECT_GT(misses, 1000u);
    EXPECT_GT(glowing, misses / 10) << "a halo round the fractal";
    EXPECT_GT(dark, misses / 10) << "and none beyond the glow's reach";
    EXPECT_GE(close, misses * 99 / 100) << "cone pass " << cone;
    EXPECT_LT(error / double(misses), cone ? 0.01 : 2e-4) << "cone pass " << cone;
  }
}

TEST_F(GpuTest, GlowGrowsTowardsTheSurfaceAndLeavesTheCoverageAlone) {
  scene::FrameState frame = glowFrame({96, 54});
  const std::vector<float> cpu = cpuClosest(frame);
  const FrameBuffers glowing = renderOnce(frame);
  // The misses' glow against how close their rays pass (at 96x54 a ray that comes within 0.05
  // is a hit): a nearer band glows more.
  double nearSum = 0, farSum = 0;
  size_t nearCount = 0, farCount = 0;
  for (size_t i = 0; i < glowing.pixelCount(); ++i) {
    if (!miss(glowing, i)) continue;
    if (cpu[i] < 0.08f) nearSum += glowing.rgba[4 * i], ++nearCount;
    if (cpu[i] > 0.12f && cpu[i] < 0.2f) farSum += glowing.rgba[4 * i], ++farCount;
  }
  ASSERT_GT(nearCount, 20u);
  ASSERT_GT(farCount, 20u);
  EXPECT_GT(nearSum / double(nearCount), 1.5 * farSum / double(farCount));
  EXPECT_GT(farSum, 0.0);
  // A is the coverage with or without glow; a hit's colour gains the glow, a miss's is only it.
  frame.glow.enabled = false;
  const FrameBuffers plain = renderOnce(frame);
  for (size_t i = 0; i < plain.pixelCount(); ++i) {
    ASSERT_EQ(glowing.rgba[4 * i + 3], plain.rgba[4 * i + 3]) << "pixel " << i;
    if (plain.rgba[4 * i + 3] == 1.0f) {
      EXPECT_GT(glowing.rgba[4 * i], plain.rgba[4 * i]);
    } else if (plain.rgba[4 * i + 3] == 0.0f) {
      EXPECT_EQ(plain.rgba[4 * i], 0.0f) << "no glow: black misses";
    }
  }
  // Disabled, its other values change nothing, bit for bit.
  frame.glow = {false, {0.3f, 0.1f, 0.9f}, 3.0f, 5.0f};
  EXPECT_TRUE(sameBuffers(renderOnce(frame), plain));
}

TEST_F(GpuTest, GlowIsTheSameWhateverTheMarchsShape) {
  // Eight rays an invocation in parts (the smallest DE kept between the parts in gGlow), eight
  // in one march, two: the same bits. 24-pixel tiles: several tiles and block lists.
  const scene::FrameState frame = glowFrame({100, 61});
  const FrameBuffers pairs = renderOnce(frame, {.tileSize = 24, .marchRays = 2});
  EXPECT_TRUE(sameBuffers(pairs, renderOnce(frame, {.tileSize = 24, .marchRays = 8})));
  EXPECT_TRUE(sameBuffers(pairs, renderOnce(frame, {.tileSize = 24, .marchRays = 8, .marchInParts = false})));
  EXPECT_TRUE(sameBuffers(pairs, renderOnce(frame, {.tileSize = 24, .marchRays = 4})));
}

TEST_F(GpuTest, TheMarchIsBuiltAgainWhenTheGlowComesOrGoes) {
  scene::FrameState frame = glowFrame({64, 36});
  frame.glow.enabled = false;
  FrameRenderer renderer(context(), compiler(), stackOf(frame.fractal), frame.resolution);
  const FrameBuffers plain = renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 6);
  frame.glow.enabled = true;
  const FrameBuffers glowing = renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 8) << "the cone pass and the march";
  EXPECT_TRUE(sameBuffers(glowing, renderOnce(frame)));
  frame.glow.strength = 0.7f;  // animatable: no build
  renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 8);
  frame.glow.enabled = false;
  EXPECT_TRUE(sameBuffers(renderer.render(frame), plain));
  EXPECT_EQ(renderer.shaderCompiles(), 10);
}

}  // namespace
}  // namespace fracaleido::render
