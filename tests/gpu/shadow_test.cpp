// Shadows on the GPU (shaders/shadow.comp, shade.comp) against their CPU twin
// (fractal::softShadow) at the GPU's own hits, and what they do to the picture.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/errors.h"
#include "fractal/soft_shadow.h"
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

// timelines/menger-sponge.yaml's sponge and view.
scene::FrameState mengerFrame(glm::ivec2 resolution) {
  fractal::FractalParams params;
  params.iterations = 8;
  params.scale = 3;
  params.offset = {-2, -2, -2};
  for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, -1, 0),
                            glm::vec3(1, 0, -1), glm::vec3(0, 1, -1)})
    params.operators.push_back(fractal::makeOperator("plane_fold", {glm::normalize(n), 0.0f}));
  params.operators.push_back(fractal::makeOperator("plane_fold", {glm::vec3(0, 0, 1), 0.3333333f}));
  scene::FrameState frame = frameOf(std::move(params), resolution);
  frame.camera.position = {2.0f, 1.5f, 2.6f};
  frame.camera.fovDegrees = 40;
  frame.march.maxSteps = 300;
  frame.march.maxDistance = glm::length(frame.camera.position) + 25.0f;
  frame.lights[0].direction = glm::normalize(glm::vec3(-0.6f, -1.0f, -0.5f));
  return frame;
}

scene::FrameState hedronFrame(glm::ivec2 resolution) {
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), resolution);
  frame.lights[0].direction = glm::normalize(glm::vec3(-1.0f, 1.0f, -1.0f));
  return frame;
}

using testing::gpuHit;
using testing::gpuNormal;
using testing::gpuPosition;

float shadowOf(const FrameBuffers& f, size_t i) { return f.aovs[aov::kShadow][i]; }

// Light 0's shadow at each GPU hit as the CPU twin computes it from the hit's P and N (the
// EXR's: N is half floats, normalised as the shadow pass normalises it); -1 at misses.
std::vector<float> cpuShadows(const scene::FrameState& frame, const FrameBuffers& gpu) {
  const fractal::DistanceEstimator de(frame.fractal);
  const scene::CameraBasis basis = scene::cameraBasis(frame.camera, frame.resolution);
  const float cone = scene::coneFactor(basis, frame.resolution.y, frame.march.detail);
  const scene::LightState& light = frame.lights[0];
  const fractal::ShadowSettings settings{
      .maxSteps = frame.march.maxSteps,
      .boundingRadius = fractal::boundingRadius(frame.fractal, frame.march.maxDistance * cone),
      .tanHalfSoftness = std::tan(glm::radians(light.shadowSoftnessDegrees) / 2.0f)};
  std::vector<float> shadows(gpu.pixelCount(), -1.0f);
  for (size_t i = 0; i < gpu.pixelCount(); ++i) {
    if (!gpuHit(gpu, i)) continue;
    const glm::vec3 p = gpuPosition(gpu, i), n = glm::normalize(gpuNormal(gpu, i));
    const float t = glm::length(p - basis.position);
    const fractal::ShadowRay ray = fractal::shadowRayTowards(
        p, n, t * cone, light.point, light.point ? light.position : light.direction, frame.march.maxDistance);
    shadows[i] = fractal::softShadow(de, ray, settings);
  }
  return shadows;
}

struct ShadowAgreement {
  size_t hits = 0, shadowed = 0, lit = 0;
  size_t maskDiffers = 0;  // hard: 0 on one side, 1 on the other
  double meanError = 0;    // |GPU - CPU| over the hits
};

ShadowAgreement agreement(const scene::FrameState& frame, const FrameBuffers& gpu) {
  const std::vector<float> cpu = cpuShadows(frame, gpu);
  ShadowAgreement a;
  for (size_t i = 0; i < gpu.pixelCount(); ++i) {
    if (cpu[i] < 0.0f) continue;
    ++a.hits;
    const float s = shadowOf(gpu, i);
    a.shadowed += s == 0.0f, a.lit += s == 1.0f;
    a.maskDiffers += (s < 0.5f) != (cpu[i] < 0.5f);
    a.meanError += std::abs(s - cpu[i]);
  }
  a.meanError /= static_cast<double>(std::max<size_t>(a.hits, 1));
  return a;
}

TEST_F(GpuTest, HardShadowsMatchTheCpuTwinOnTwoPresets) {
  for (scene::FrameState frame : {mengerFrame({96, 54}), hedronFrame({96, 54})}) {
    frame.lights[0].shadows = true;
    frame.lights[0].shadowSoftnessDegrees = 0;
    const FrameBuffers gpu = renderOnce(frame);
    const ShadowAgreement a = agreement(frame, gpu);
    EXPECT_GT(a.hits, 1000u);
    EXPECT_EQ(a.shadowed + a.lit, a.hits) << "hard shadows are 0 or 1";
    EXPECT_GT(a.shadowed, a.hits / 40) << "some of the picture is in shadow";
    EXPECT_GT(a.lit, a.hits / 5);
    EXPECT_LE(a.maskDiffers, a.hits / 200) << "at most 0.5 % of the hits differ";
  }
}

TEST_F(GpuTest, SoftShadowsMatchTheCpuTwin) {
  scene::FrameState frame = mengerFrame({96, 54});
  frame.lights[0].shadows = true;
  frame.lights[0].shadowSoftnessDegrees = 6;
  const FrameBuffers gpu = renderOnce(frame);
  const ShadowAgreement a = agreement(frame, gpu);
  EXPECT_LE(a.maskDiffers, a.hits / 200);
  EXPECT_LT(a.meanError, 0.01);
}

TEST_F(GpuTest, ThePenumbraWidensWithTheSoftness) {
  // Hits strictly between lit and occluded: none when hard, more the softer the light.
  scene::FrameState frame = mengerFrame({160, 90});
  frame.lights[0].shadows = true;
  size_t previous = 0;
  for (const float softness : {0.0f, 10.0f, 20.0f, 40.0f}) {
    frame.lights[0].shadowSoftnessDegrees = softness;
    const FrameBuffers gpu = renderOnce(frame);
    size_t penumbra = 0;
    for (size_t i = 0; i < gpu.pixelCount(); ++i)
      penumbra += gpuHit(gpu, i) && shadowOf(gpu, i) > 0.02f && shadowOf(gpu, i) < 0.98f;
    if (softness == 0.0f)
      EXPECT_EQ(penumbra, 0u);
    else
      EXPECT_GT(penumbra, previous + previous / 4) << "softness " << softness;
    previous = penumbra;
  }
}

TEST_F(GpuTest, AShadowScalesItsLightsDirectTermOnly) {
  // Solid colour, no AO, no specular: albedo * c * (ambient + s * diffuse * max(0, n.-L)).
  scene::FrameState frame = mengerFrame({64, 36});
  frame.coloring.mode = scene::ColoringMode::Solid;
  frame.coloring.solid = {0.8f, 0.5f, 0.25f};
  frame.ao.enabled = false;
  frame.shading = {0.2f, 0.8f, 0.0f, 4.0f};
  frame.lights[0].color = {1.0f, 0.9f, 0.8f};
  frame.lights[0].intensity = 1.5f;
  frame.lights[0].shadows = true;
  const FrameBuffers gpu = renderOnce(frame);
  size_t hits = 0, inShadow = 0;
  for (size_t i = 0; i < gpu.pixelCount(); ++i) {
    if (!gpuHit(gpu, i)) continue;
    ++hits;
    const glm::vec3 n = gpuNormal(gpu, i);
    const float s = shadowOf(gpu, i);  // half: good to 5e-4
    const float lambert = std::max(0.0f, glm::dot(n, -frame.lights[0].direction));
    const glm::vec3 expected =
        frame.coloring.solid * frame.lights[0].color * frame.lights[0].intensity * (0.2f + s * 0.8f * lambert);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(gpu.rgba[4 * i + size_t(c)], expected[c], 3e-3f) << "pixel " << i;
    inShadow += s == 0.0f && lambert > 0.2f;
  }
  EXPECT_GT(hits, 500u);
  EXPECT_GT(inShadow, 20u) << "faces towards the light that its shadow darkens";
}

TEST_F(GpuTest, ShadowedLightsAddAndEachHasItsOwnShadow) {
  // No ambient: each light's Phong times its own shadow, so two lights are the sum of each,
  // also where the shadows are in slots 4-7 (gShadowMore): a sixth light, the others dark.
  scene::FrameState frame = mengerFrame({64, 36});
  frame.coloring.mode = scene::ColoringMode::Solid;
  frame.ao.enabled = false;
  frame.shading = {0.0f, 0.7f, 0.3f, 16.0f};
  scene::LightState key = frame.lights[0];
  key.shadows = true;
  scene::LightState fill;
  fill.point = true;
  fill.position = {1.6f, 0.4f, 1.9f};
  fill.intensity = 3.0f;
  fill.color = {0.4f, 0.6f, 1.0f};
  fill.shadows = true;
  fill.shadowSoftnessDegrees = 10;
  frame.lights = {key};
  const FrameBuffers first = renderOnce(frame);
  frame.lights = {fill};
  const FrameBuffers second = renderOnce(frame);
  frame.lights = {key, fill};
  const FrameBuffers both = renderOnce(frame);
  scene::LightState dark = key;
  dark.intensity = 0.0f;
  frame.lights = {dark, dark, dark, dark, dark, fill};
  const FrameBuffers sixth = renderOnce(frame);
  size_t hits = 0;
  for (size_t i = 0; i < both.pixelCount(); ++i) {
    if (!gpuHit(both, i)) continue;
    ++hits;
    for (int c = 0; c < 3; ++c) {
      const size_t k = 4 * i + size_t(c);
      ASSERT_NEAR(both.rgba[k], first.rgba[k] + second.rgba[k], 1e-5f + 1e-5f * both.rgba[k]) << "pixel " << i;
      ASSERT_NEAR(sixth.rgba[k], second.rgba[k], 1e-5f + 1e-5f * second.rgba[k]) << "pixel " << i;
    }
  }
  EXPECT_GT(hits, 500u);
  EXPECT_FALSE(sameBuffers(first, second));
}

TEST_F(GpuTest, ShadowRaysInFoursGiveTheSameFrameAsInPairs) {
  // 24-pixel tiles: several hit lists, ending a four in one, two or three hits.
  scene::FrameState frame = mengerFrame({100, 61});
  frame.lights[0].shadows = true;
  scene::LightState point;
  point.point = true;
  point.position = {1.6f, 0.4f, 1.9f};
  point.shadows = true;
  frame.lights.push_back(point);
  const FrameBuffers pairs = renderOnce(frame, {.tileSize = 24, .shadowRays = 2});
  const FrameBuffers fours = renderOnce(frame, {.tileSize = 24, .shadowRays = 4});
  EXPECT_TRUE(sameBuffers(pairs, fours));
  const scene::FrameState small = mengerFrame({16, 16});
  EXPECT_THROW(FrameRenderer(context(), compiler(), stackOf(small.fractal), small.resolution, {.shadowRays = 3}),
               InternalError);
}

TEST_F(GpuTest, TheShadowPassIsBuiltAtTheFirstShadowedFrameOnly) {
  scene::FrameState frame = mengerFrame({64, 36});
  FrameRenderer renderer(context(), compiler(), stackOf(frame.fractal), frame.resolution);
  const FrameBuffers unshadowed = renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 6);
  for (size_t i = 0; i < unshadowed.pixelCount(); ++i) ASSERT_EQ(shadowOf(unshadowed, i), 1.0f);
  frame.lights[0].shadows = true;
  const FrameBuffers shadowed = renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 7);
  EXPECT_TRUE(sameBuffers(shadowed, renderOnce(frame)));
  EXPECT_FALSE(sameBuffers(shadowed, unshadowed));
  frame.lights[0].shadowSoftnessDegrees = 5;  // animatable: no build
  renderer.render(frame);
  frame.lights[0].shadows = false;
  EXPECT_TRUE(sameBuffers(renderer.render(frame), unshadowed)) << "no stale shadows";
  EXPECT_EQ(renderer.shaderCompiles(), 7);
}

}  // namespace
}  // namespace fracaleido::render
