// Whole frames on the GPU against a CPU ray march (fractal::march) over the same rays, and the
// renderer's promises: tiling does not change the image, new parameters do not recompile.
#include "render/frame_renderer.h"

#include <cmath>
#include <cstring>
#include <iostream>

#include <glm/geometric.hpp>

#include "core/errors.h"
#include "gpu_test_support.h"
#include "render/memory_budget.h"
#include "render/passes.h"
#include "scene/camera.h"
#include "shaders/shared/frame_abi.h"

namespace fracaleido::render {
namespace {

using testing::frameOf;
using testing::GpuTest;
using testing::renderOnce;
using testing::sameBuffers;
using testing::stackOf;

// The CPU reference of the march pass, pixel centres (x + 0.5, y + 0.5).
struct ReferencePixel {
  bool hit = false;
  float depth = 0;
  glm::vec3 normal{0};
};

std::vector<ReferencePixel> cpuMarch(const scene::FrameState& frame) {
  const fractal::DistanceEstimator de(frame.fractal);
  const scene::CameraBasis basis = scene::cameraBasis(frame.camera, frame.resolution);
  const float cone = scene::coneFactor(basis, frame.resolution.y, frame.march.detail);
  const fractal::MarchSettings settings = testing::cpuMarchSettings(frame, cone);
  std::vector<ReferencePixel> pixels;
  for (int y = 0; y < frame.resolution.y; ++y)
    for (int x = 0; x < frame.resolution.x; ++x) {
      const glm::vec3 dir = scene::primaryRay(basis, frame.resolution, float(x) + 0.5f, float(y) + 0.5f);
      const fractal::MarchResult r = fractal::march(de, basis.position, dir, settings);
      ReferencePixel p;
      if (r.hit) {
        p.hit = true;
        p.depth = r.t * glm::dot(dir, basis.forward);
        p.normal = de.normal(basis.position + r.t * dir, fractal::normalStep(r.t, cone));
      }
      pixels.push_back(p);
    }
  return pixels;
}

using testing::gpuHit;
using testing::gpuNormal;
using testing::gpuPosition;

// The output contract (docs/output.md) for every pixel: A exactly 1 or 0; a miss has
// RGB 0, normal 0 and depth +inf; a hit a unit normal and a finite positive depth.
// Steps: 1..max_steps for a hit, 0..max_steps for a miss (0: outside the bounding sphere).
void expectOutputContract(const FrameBuffers& f, int maxSteps) {
  ASSERT_EQ(f.rgba.size(), 4 * f.pixelCount());
  const std::vector<float>&depth = f.aovs[aov::kDepth], &steps = f.aovs[aov::kSteps];
  ASSERT_EQ(depth.size(), f.pixelCount());
  ASSERT_EQ(f.aovs[aov::kNormal].size(), 3 * f.pixelCount());
  ASSERT_EQ(steps.size(), f.pixelCount());
  for (size_t i = 0; i < f.pixelCount(); ++i) {
    const float alpha = f.rgba[4 * i + 3];
    ASSERT_TRUE(alpha == 0.0f || alpha == 1.0f) << "pixel " << i << " alpha " << alpha;
    ASSERT_GE(steps[i], alpha == 0.0f ? 0.0f : 1.0f);  // 0: the ray missed the bounding sphere
    ASSERT_LE(steps[i], float(maxSteps));
    if (alpha == 0.0f) {
      for (int c = 0; c < 3; ++c) ASSERT_EQ(f.rgba[4 * i + size_t(c)], 0.0f) << "pixel " << i;
      ASSERT_EQ(gpuNormal(f, i), glm::vec3(0)) << "pixel " << i;
      ASSERT_TRUE(std::isinf(depth[i]) && depth[i] > 0) << "pixel " << i << " depth " << depth[i];
    } else {
      ASSERT_NEAR(glm::length(gpuNormal(f, i)), 1.0f, 1e-4f) << "pixel " << i;
      ASSERT_TRUE(std::isfinite(depth[i]) && depth[i] > 0) << "pixel " << i << " depth " << depth[i];
      for (int c = 0; c < 3; ++c) ASSERT_GE(f.rgba[4 * i + size_t(c)], 0.0f);
    }
  }
}

struct Comparison {
  size_t pixels = 0, gpuHits = 0, maskDiffers = 0, bothHit = 0, depthAgrees = 0, normalAgrees = 0;
  float worstDepthError = 0;
};

Comparison compare(const FrameBuffers& gpu, const std::vector<ReferencePixel>& cpu) {
  Comparison c;
  c.pixels = cpu.size();
  for (size_t i = 0; i < cpu.size(); ++i) {
    const bool hit = gpuHit(gpu, i);
    c.gpuHits += hit;
    if (hit != cpu[i].hit) ++c.maskDiffers;
    if (!hit || !cpu[i].hit) continue;
    ++c.bothHit;
    const float depthError = std::abs(gpu.aovs[aov::kDepth][i] - cpu[i].depth) / cpu[i].depth;
    c.worstDepthError = std::max(c.worstDepthError, depthError);
    c.depthAgrees += depthError <= 1e-3f;
    c.normalAgrees += glm::dot(gpuNormal(gpu, i), cpu[i].normal) > 0.99f;
  }
  return c;
}

// Hit masks differ on at most 0.1 % of pixels; depths agree to 1e-3 and normals to dot > 0.99
// on nearly every pixel both hit. A ray that grazes the surface can stop one step apart on the
// two sides (float32 vs float32 with other rounding), which moves its depth by about one
// pixel cone (~1 %), so the depth requirement is 99.5 %, not 100 %.
void expectMatchesCpu(const FrameBuffers& gpu, const scene::FrameState& frame) {
  const Comparison c = compare(gpu, cpuMarch(frame));
  const double coverage = double(c.gpuHits) / double(c.pixels);
  std::cout << "  coverage " << coverage << ", masks differ on " << c.maskDiffers << " of " << c.pixels
            << ", depth within 1e-3 on " << c.depthAgrees << " of " << c.bothHit << " (worst " << c.worstDepthError
            << "), normal dot > 0.99 on " << c.normalAgrees << "\n";
  // A meaningful image: neither empty nor all surface.
  EXPECT_GT(coverage, 0.05);
  EXPECT_LT(coverage, 0.95);
  EXPECT_LE(double(c.maskDiffers), 0.001 * double(c.pixels));
  EXPECT_GE(double(c.depthAgrees), 0.995 * double(c.bothHit));
  EXPECT_LT(c.worstDepthError, 0.05f);
  EXPECT_GE(double(c.normalAgrees), 0.97 * double(c.bothHit));
}

// The Devils Hedron's plane folds, then a rotation and a box fold before its sphere fold
// (about 28 % coverage from the test camera; larger box-fold limits swallow the camera).
fractal::FractalParams rotatedBoxParams() {
  fractal::FractalParams params = testing::devilsHedronParams();
  params.operators.insert(params.operators.begin() + 3,
                          {fractal::makeOperator("rotation", {glm::normalize(glm::vec3(1, 1, 0)), 30.0f}),
                           fractal::makeOperator("box_fold", {0.5f})});
  return params;
}

}  // namespace

// The CPU reference marches each pixel from where its ray enters the bounding sphere; so does
// the GPU without the cone pass (ConePassKeepsTheImageWithFewerSteps compares the two).
constexpr RendererOptions kNoCone{.coneMarch = false};

TEST_F(GpuTest, DevilsHedronMatchesCpuMarch) {
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {160, 90});
  const FrameBuffers gpu = renderOnce(frame, kNoCone);
  expectOutputContract(gpu, frame.march.maxSteps);
  expectMatchesCpu(gpu, frame);
}

TEST_F(GpuTest, DevilsHedronSmallFrameMatchesCpuMarch) {
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {64, 36});
  const FrameBuffers gpu = renderOnce(frame, kNoCone);
  expectOutputContract(gpu, frame.march.maxSteps);
  const Comparison c = compare(gpu, cpuMarch(frame));
  EXPECT_LE(c.maskDiffers, 2u);  // 0.1 % of 2304 pixels
  EXPECT_GE(double(c.depthAgrees), 0.99 * double(c.bothHit));
}

TEST_F(GpuTest, RotationAndBoxFoldStackMatchesCpuMarch) {
  scene::FrameState frame = frameOf(rotatedBoxParams(), {160, 90});
  frame.coloring.mode = scene::ColoringMode::OrbitTrap;
  const FrameBuffers gpu = renderOnce(frame, kNoCone);
  expectOutputContract(gpu, frame.march.maxSteps);
  expectMatchesCpu(gpu, frame);
}

TEST_F(GpuTest, OverRelaxedMarchKeepsThePlainImageWithFewerSteps) {
  // The renderer's over-relaxation against the seed's plain sphere tracing, both on the GPU:
  // the same hit mask but for 0.3 % of pixels (grazing rays, thin features), depths within
  // one hit threshold (the pixel cone, 1 % here) on 99 % of the pixels both hit, and at least
  // 8 % fewer DE evaluations.
  scene::FrameState plain = frameOf(testing::devilsHedronParams(), {160, 90});
  plain.march.overRelaxation = 1.0f;
  scene::FrameState relaxed = plain;
  relaxed.march.overRelaxation = fractal::kOverRelaxation;
  const FrameBuffers a = renderOnce(plain, kNoCone), b = renderOnce(relaxed, kNoCone);
  const float cone = scene::coneFactor(scene::cameraBasis(plain.camera, plain.resolution), plain.resolution.y, 1.0f);
  size_t maskDiffers = 0, both = 0, depthAgrees = 0;
  double plainSteps = 0, relaxedSteps = 0;
  for (size_t i = 0; i < a.pixelCount(); ++i) {
    plainSteps += a.aovs[aov::kSteps][i];
    relaxedSteps += b.aovs[aov::kSteps][i];
    maskDiffers += gpuHit(a, i) != gpuHit(b, i);
    if (!gpuHit(a, i) || !gpuHit(b, i)) continue;
    ++both;
    depthAgrees += std::abs(b.aovs[aov::kDepth][i] - a.aovs[aov::kDepth][i]) <= 1.5f * cone * a.aovs[aov::kDepth][i];
  }
  std::cout << "  masks differ on " << maskDiffers << ", depth within a cone on " << depthAgrees << " of " << both
            << ", steps " << plainSteps / double(a.pixelCount()) << " -> " << relaxedSteps / double(a.pixelCount())
            << "\n";
  EXPECT_LE(double(maskDiffers), 0.003 * double(a.pixelCount()));
  EXPECT_GE(double(depthAgrees), 0.99 * double(both));
  EXPECT_LT(relaxedSteps, 0.92 * plainSteps);
}

TEST_F(GpuTest, ConePassKeepsTheImageWithFewerSteps) {
  // The cone pass (shaders/march_cone.comp) against marching every pixel from its sphere entry,
  // within docs/shading.md's tolerance for the march's measures: hit masks differ on at most
  // 0.2 % of pixels, the mean relative depth error of pixels both hit stays below one pixel
  // cone, the mean RGB error below 0.01; and the steps AOV, which shares each cone's
  // evaluations out among its block's pixels, counts at least a third fewer DE evaluations.
  // 320x180: at smaller sizes the cone is wider than most gaps of the hedron and hands over
  // at once.
  for (const glm::vec3 position : {glm::vec3(0, 0, 3), glm::vec3(0.3f, -3.2f, 0.4f)}) {
    scene::FrameState frame = frameOf(testing::devilsHedronParams(), {320, 180});
    frame.camera.position = position;
    const FrameBuffers plain = renderOnce(frame, kNoCone), cone = renderOnce(frame);
    const float pixelCone =
        scene::coneFactor(scene::cameraBasis(frame.camera, frame.resolution), frame.resolution.y, frame.march.detail);
    size_t maskDiffers = 0, both = 0;
    double depthError = 0, rgbError = 0, plainSteps = 0, coneSteps = 0;
    for (size_t i = 0; i < plain.pixelCount(); ++i) {
      plainSteps += plain.aovs[aov::kSteps][i];
      coneSteps += cone.aovs[aov::kSteps][i];
      for (size_t c = 0; c < 3; ++c) rgbError += std::abs(cone.rgba[4 * i + c] - plain.rgba[4 * i + c]) / 3.0;
      maskDiffers += gpuHit(plain, i) != gpuHit(cone, i);
      if (!gpuHit(plain, i) || !gpuHit(cone, i)) continue;
      ++both;
      depthError += std::abs(cone.aovs[aov::kDepth][i] - plain.aovs[aov::kDepth][i]) / plain.aovs[aov::kDepth][i];
    }
    const double pixels = double(plain.pixelCount());
    std::cout << "  from " << position.x << "," << position.y << "," << position.z << ": masks differ on "
              << maskDiffers << " of " << plain.pixelCount() << ", mean depth error " << depthError / double(both)
              << " (pixel cone " << pixelCone << "), mean RGB error " << rgbError / pixels << ", steps "
              << plainSteps / pixels << " -> " << coneSteps / pixels << "\n";
    ASSERT_GT(both, plain.pixelCount() / 50);
    EXPECT_LE(double(maskDiffers), 0.002 * pixels);
    EXPECT_LT(depthError / double(both), pixelCone);
    EXPECT_LT(rgbError / pixels, 0.01);
    EXPECT_LT(coneSteps, 0.67 * plainSteps);
  }
}

TEST_F(GpuTest, BoundingSphereKeepsThePlainMarchWithFewerSteps) {
  // The GPU march (over-relaxed, inside the bounding sphere) against the CPU's seed march
  // (plain, from t = 0, out to max_distance): the image within the tolerances of
  // OverRelaxedMarchKeepsThePlainImageWithFewerSteps, and rays that miss the sphere take no
  // steps. From 6 units away the sphere (radius ~2.5) leaves the frame's corners and sides.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {160, 90});
  frame.camera.position = {0, 0, 6};
  frame.march.maxDistance = 31;
  const FrameBuffers gpu = renderOnce(frame);
  const scene::CameraBasis basis = scene::cameraBasis(frame.camera, frame.resolution);
  const float cone = scene::coneFactor(basis, frame.resolution.y, frame.march.detail);
  const fractal::DistanceEstimator de(frame.fractal);
  const float radius = fractal::boundingRadius(frame.fractal, frame.march.maxDistance * cone);
  ASSERT_GT(radius, 1.0f);
  ASSERT_LT(radius, 3.0f);
  size_t maskDiffers = 0, outside = 0, plainSteps = 0;
  double gpuSteps = 0;
  for (int y = 0; y < frame.resolution.y; ++y)
    for (int x = 0; x < frame.resolution.x; ++x) {
      const size_t i = size_t(y) * size_t(frame.resolution.x) + size_t(x);
      const glm::vec3 dir = scene::primaryRay(basis, frame.resolution, float(x) + 0.5f, float(y) + 0.5f);
      const fractal::MarchResult plain =
          fractal::march(de, basis.position, dir, {frame.march.maxSteps, frame.march.maxDistance, cone});
      maskDiffers += plain.hit != gpuHit(gpu, i);
      plainSteps += size_t(plain.steps);
      gpuSteps += gpu.aovs[aov::kSteps][i];
      const float b = glm::dot(basis.position, dir);
      if (b * b - glm::dot(basis.position, basis.position) + radius * radius < 0.0f) {
        ++outside;
        EXPECT_EQ(gpu.aovs[aov::kSteps][i], 0.0f) << "pixel " << i;
      }
    }
  std::cout << "  bounding radius " << radius << ", " << outside << " rays miss it; masks differ on " << maskDiffers
            << "; steps " << double(plainSteps) / double(gpu.pixelCount()) << " -> "
            << gpuSteps / double(gpu.pixelCount()) << "\n";
  EXPECT_GT(outside, gpu.pixelCount() / 10);
  EXPECT_LE(double(maskDiffers), 0.003 * double(gpu.pixelCount()));
  EXPECT_LT(gpuSteps, 0.75 * double(plainSteps));
}

TEST_F(GpuTest, SolidColourIsThePhongOfTheSeed) {
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {64, 36});
  frame.coloring.mode = scene::ColoringMode::Solid;
  frame.coloring.solid = {0.8f, 0.5f, 0.25f};
  frame.ao.enabled = false;  // ao = 1: the ambient term is the seed's ambient alone
  frame.lights[0].direction = glm::normalize(glm::vec3(-1, -1, -1));
  frame.lights[0].color = {1.0f, 0.9f, 0.8f};
  frame.lights[0].intensity = 1.5f;
  frame.shading = {0.2f, 0.8f, 0.0f, 4.0f};
  const FrameBuffers gpu = renderOnce(frame);
  size_t hits = 0;
  for (size_t i = 0; i < gpu.pixelCount(); ++i) {
    if (!gpuHit(gpu, i)) continue;
    ++hits;
    const float lambert = std::max(0.0f, glm::dot(gpuNormal(gpu, i), -frame.lights[0].direction));
    const glm::vec3 expected =
        frame.coloring.solid * frame.lights[0].color * frame.lights[0].intensity * (0.2f + 0.8f * lambert);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(gpu.rgba[4 * i + size_t(c)], expected[c], 1e-5f) << "pixel " << i;
  }
  EXPECT_GT(hits, 100u);
}

TEST_F(GpuTest, TheSkyLightColoursTheAmbientTermByTheNormal) {
  // Solid colour, no AO: ambient * mix(bottom, top, 0.5 + 0.5 n.up) * intensity, then Phong's
  // diffuse term in the light's colour as before.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {64, 36});
  frame.coloring.mode = scene::ColoringMode::Solid;
  frame.coloring.solid = {0.8f, 0.5f, 0.25f};
  frame.ao.enabled = false;
  frame.lights[0].direction = glm::normalize(glm::vec3(-1, -1, -1));
  frame.lights[0].color = {1.0f, 0.9f, 0.8f};
  frame.lights[0].intensity = 1.5f;
  frame.shading = {0.4f, 0.6f, 0.0f, 4.0f};
  frame.camera.up = {0, 2, 0};  // the gradient's axis, normalised
  frame.sky = {true, {0.1f, 0.4f, 0.9f}, {0.6f, 0.2f, 0.05f}, 1.25f};
  const FrameBuffers gpu = renderOnce(frame);
  size_t hits = 0, upward = 0, downward = 0;
  for (size_t i = 0; i < gpu.pixelCount(); ++i) {
    if (!gpuHit(gpu, i)) continue;
    ++hits;
    const glm::vec3 n = gpuNormal(gpu, i);
    const float lambert = std::max(0.0f, glm::dot(n, -frame.lights[0].direction));
    const glm::vec3 sky = glm::mix(frame.sky.bottom, frame.sky.top, 0.5f + 0.5f * n.y) * frame.sky.intensity;
    const glm::vec3 light = frame.lights[0].color * frame.lights[0].intensity;
    const glm::vec3 expected = frame.coloring.solid * (0.4f * sky + light * (0.6f * lambert));
    // The EXR's N is half floats: the normal is good to ~1e-3, the colour as much.
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(gpu.rgba[4 * i + size_t(c)], expected[c], 2e-3f) << "pixel " << i;
    upward += n.y > 0.5f, downward += n.y < -0.5f;
  }
  EXPECT_GT(hits, 100u);
  EXPECT_GT(upward + downward, 20u);  // both ends of the gradient were tested
  // Without it, the seed's picture, bit for bit.
  frame.sky.enabled = false;
  const FrameBuffers seed = renderOnce(frame);
  frame.sky = {};
  EXPECT_EQ(renderOnce(frame).rgba, seed.rgba);
}

TEST_F(GpuTest, TwoLightsAddAndAPointLightFallsOffWithTheSquaredDistance) {
  // No ambient term: the picture is each light's Phong alone, so two lights are the sum of each.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {64, 36});
  frame.coloring.mode = scene::ColoringMode::Solid;
  frame.coloring.solid = {0.8f, 0.5f, 0.25f};
  frame.ao.enabled = false;
  frame.shading = {0.0f, 0.7f, 0.3f, 16.0f};
  scene::LightState directional;
  directional.direction = glm::normalize(glm::vec3(-1, -1, -1));
  directional.color = {1.0f, 0.9f, 0.8f};
  directional.intensity = 1.5f;
  scene::LightState point;
  point.point = true;
  point.position = {0.6f, 1.4f, 1.8f};
  point.color = {0.4f, 0.6f, 1.0f};
  point.intensity = 3.0f;
  frame.lights = {directional};
  const FrameBuffers first = renderOnce(frame);
  frame.lights = {point};
  const FrameBuffers second = renderOnce(frame);
  frame.lights = {directional, point};
  const FrameBuffers both = renderOnce(frame);
  size_t hits = 0, lit = 0;
  for (size_t i = 0; i < both.pixelCount(); ++i) {
    if (!gpuHit(both, i)) continue;
    ++hits;
    for (int c = 0; c < 3; ++c) {
      const size_t k = 4 * i + size_t(c);
      ASSERT_NEAR(both.rgba[k], first.rgba[k] + second.rgba[k], 1e-5f + 1e-5f * both.rgba[k]) << "pixel " << i;
    }
    // The point light alone against its formula at the hit (P, N from the EXR: N is half floats).
    const glm::vec3 n = gpuNormal(second, i), p = gpuPosition(second, i);
    const glm::vec3 d = point.position - p;
    const float lambert = std::max(0.0f, glm::dot(n, glm::normalize(d)));
    const glm::vec3 toEye = glm::normalize(frame.camera.position - p);
    const glm::vec3 reflected = glm::reflect(-toEye, n);
    const float specular = std::pow(std::max(0.0f, glm::dot(reflected, glm::normalize(d))), 16.0f);
    const glm::vec3 expected =
        frame.coloring.solid * point.color * point.intensity / glm::dot(d, d) * (0.7f * lambert + 0.3f * specular);
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(second.rgba[4 * i + size_t(c)], expected[c], 3e-3f + 3e-3f * expected[c]) << "pixel " << i;
    lit += expected.g > 0.05f;
  }
  EXPECT_GT(hits, 100u);
  EXPECT_GT(lit, 50u);
}

TEST_F(GpuTest, TileSplitGivesTheSameImage) {
  // 100x60 in 24-pixel tiles: 5 x 3 tiles, the right and bottom ones partial (4 and 12 pixels).
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {100, 60});
  const FrameBuffers whole = renderOnce(frame, {.tileSize = 256});
  // Tiles whose edges cut the cone pass's 4x4 blocks: both tiles march such a block, alike.
  EXPECT_TRUE(sameBuffers(whole, renderOnce(frame, {.tileSize = 22})));

  FrameRenderer tiled(context(), compiler(), stackOf(frame.fractal), frame.resolution, {.tileSize = 24});
  const uint64_t submissionsBefore = context().stats().submissions;
  const FrameBuffers pieces = tiled.render(frame);
  EXPECT_EQ(tiled.lastTimings().tiles, 15);
  EXPECT_EQ(context().stats().submissions - submissionsBefore, 15u + 2u);  // one per tile, then shading, then copies
  EXPECT_TRUE(sameBuffers(whole, pieces));
}

namespace {
// The Devils Hedron at 100x60, two samples, seen from `position`; without the bounding
// sphere (a Julia-style offset), out to 5 units: the frames the march's equivalence tests render.
scene::FrameState marchTestFrame(glm::vec3 position, bool sphere) {
  fractal::FractalParams params = testing::devilsHedronParams();
  params.offsetIsPosition = !sphere;
  scene::FrameState frame = frameOf(params, {100, 60});
  frame.camera.position = position;
  frame.march.samples = 2;
  if (!sphere) frame.march.maxDistance = 5;
  return frame;
}
}  // namespace

TEST_F(GpuTest, MarchingOnlyTheBlocksWithAStepGivesTheSameFrame) {
  // The cone pass leaves off the march's list the blocks none of whose rays takes a step
  // (shaders/block_list.glsl), and those pixels keep the clear or the cone's share of steps:
  // every output, AOVs (steps) included, bit for bit against marching every block. From 6
  // units the bounding sphere leaves the frame's sides (blocks whose cone misses it), from 3
  // most cones cross it and leave (their pixels take their share of its steps); without the
  // cone pass only the blocks that miss the sphere drop out; without a sphere (a Julia-style
  // offset) those whose cone reaches max_distance; without AOVs the shares are not written.
  // 22-pixel tiles cut blocks; two samples; two and four rays.
  struct Case {
    glm::vec3 position;
    bool cone = true, sphere = true, aovs = true;
  };
  for (const Case& c : {Case{{0, 0, 6}}, Case{{0, 0, 3}}, Case{{0.3f, -3.2f, 0.4f}}, Case{{0, 0, 6}, false},
                        Case{{0, 0, 3}, true, false}, Case{{0, 0, 3}, true, true, false}})
    for (const int rays : {2, 4}) {
      const scene::FrameState frame = marchTestFrame(c.position, c.sphere);
      const fractal::OperatorStack stack = stackOf(frame.fractal);
      const RendererOptions options{.tileSize = 22, .aovs = c.aovs, .coneMarch = c.cone, .marchRays = rays};
      RendererOptions everyOptions = options;
      everyOptions.marchEveryBlock = true;
      FrameRenderer listed(context(), compiler(), stack, frame.resolution, options);
      FrameRenderer every(context(), compiler(), stack, frame.resolution, everyOptions);
      const FrameBuffers a = listed.render(frame), b = every.render(frame);
      const std::string which = "from z " + std::to_string(c.position.z) + ", cone " + std::to_string(c.cone) +
                                ", sphere " + std::to_string(c.sphere) + ", aovs " + std::to_string(c.aovs) +
                                ", rays " + std::to_string(rays);
      EXPECT_TRUE(sameBuffers(a, b)) << which;
      // 22-pixel tiles from x = 0, 22, 44, 66, 88 touch 6, 6, 6, 6, 3 block columns, and from
      // y = 0, 22, 44 6, 6, 4 block rows: 27 x 16 blocks a sample.
      EXPECT_EQ(every.lastTimings().marchedBlocks, 2 * 27 * 16) << which;
      EXPECT_LT(listed.lastTimings().marchedBlocks, every.lastTimings().marchedBlocks * 19 / 20) << which;
      EXPECT_GT(listed.lastTimings().marchedBlocks, 0) << which;
      size_t hits = 0, coneShares = 0;
      for (size_t i = 0; i < a.pixelCount(); ++i) {
        hits += a.rgba[4 * i + 3] > 0.0f ? 1u : 0u;
        const float steps = c.aovs ? a.aovs[aov::kSteps][i] : 0.0f;
        coneShares += steps > 0.0f && steps < 1.0f ? 1u : 0u;  // a miss with only its share
      }
      EXPECT_GT(hits, 50u) << which;
      if (c.cone && c.sphere && c.aovs && c.position.z == 3) {
        EXPECT_GT(coneShares, 100u) << which;
      }
    }
  // From inside the bounding sphere, looking out of it: every ray enters the sphere (it starts
  // in it), so the cone pass gives the pixels of the blocks it leaves off their shares without a
  // ray of their own (march_cone.comp everyRayEnters); the same as marching every block.
  {
    scene::FrameState inside = marchTestFrame({0, 0, 1.5f}, true);
    inside.camera.lookAt = {0, 0, 12};
    const fractal::OperatorStack stack = stackOf(inside.fractal);
    FrameRenderer listed(context(), compiler(), stack, inside.resolution, {.tileSize = 22});
    FrameRenderer every(context(), compiler(), stack, inside.resolution, {.tileSize = 22, .marchEveryBlock = true});
    const FrameBuffers a = listed.render(inside), b = every.render(inside);
    EXPECT_TRUE(sameBuffers(a, b));
    size_t shares = 0;
    for (size_t i = 0; i < a.pixelCount(); ++i)
      shares += a.aovs[aov::kSteps][i] > 0.0f && a.rgba[4 * i + 3] == 0.0f ? 1u : 0u;
    EXPECT_GT(shares, 1000u);  // of 6000: misses that took their share of the cone's steps, or steps of their own
    EXPECT_LT(listed.lastTimings().marchedBlocks, every.lastTimings().marchedBlocks);
  }
  // Looking away from the fractal: no block to march, every pixel a miss with no steps.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {64, 36});
  frame.camera.position = {0, 0, 6};
  frame.camera.lookAt = {0, 0, 12};
  FrameRenderer away(context(), compiler(), stackOf(frame.fractal), frame.resolution);
  const FrameBuffers sky = away.render(frame);
  EXPECT_EQ(away.lastTimings().marchedBlocks, 0);
  for (size_t i = 0; i < sky.pixelCount(); ++i) {
    ASSERT_EQ(sky.rgba[4 * i + 3], 0.0f) << "pixel " << i;
    ASSERT_EQ(sky.aovs[aov::kSteps][i], 0.0f) << "pixel " << i;
  }
}

TEST_F(GpuTest, TheMarchInPartsGivesTheSameFrame) {
  ASSERT_TRUE(context().limits().subgroupArithmetic) << "lavapipe has it: rows end their first part early";
  // With eight rays an invocation the march stops after its first part's rounds of turns and saves
  // the rays still going, which the rest parts march on packed, saving those still going again
  // after each part but the last (shaders/march.comp): every output, AOVs included, bit for bit
  // against the one march. Without the cone pass the rays march from the bounding sphere (many
  // go on; at 8 times the detail, some to the last part); over-relaxed, some rays have fallen
  // back to plain steps when they are saved (the sign of the saved step); 22-pixel tiles cut
  // blocks and put continued rays' pixels at tile offsets; two samples; a Julia-style offset
  // has no sphere.
  struct Case {
    glm::vec3 position;
    bool cone = true, sphere = true;
    float omega = 1.2f;
    int tileSize = 22;
    float detail = 1.0f;
  };
  for (const Case& c : {Case{{0.3f, -3.2f, 0.4f}}, Case{{0, 0, 3}, false}, Case{{0, 0, 3}, true, true, 1.0f},
                        Case{{0, 0, 3}, true, false}, Case{{0.3f, -3.2f, 0.4f}, true, true, 1.2f, 512},
                        Case{{0, 0, 3}, false, true, 1.2f, 22, 8.0f}}) {
    scene::FrameState frame = marchTestFrame(c.position, c.sphere);
    frame.march.overRelaxation = c.omega;
    frame.march.detail = c.detail;
    const fractal::OperatorStack stack = stackOf(frame.fractal);
    const RendererOptions inParts{.tileSize = c.tileSize, .coneMarch = c.cone, .marchRays = 8};
    RendererOptions onePart = inParts, fixedFirstPart = inParts;
    onePart.marchInParts = false;
    fixedFirstPart.endRowsEarly = false;
    FrameRenderer split(context(), compiler(), stack, frame.resolution, inParts);
    FrameRenderer fixed(context(), compiler(), stack, frame.resolution, fixedFirstPart);
    FrameRenderer whole(context(), compiler(), stack, frame.resolution, onePart);
    const FrameBuffers a = split.render(frame), b = whole.render(frame), f = fixed.render(frame);
    const std::string which = "from z " + std::to_string(c.position.z) + ", cone " + std::to_string(c.cone) +
                              ", sphere " + std::to_string(c.sphere) + ", omega " + std::to_string(c.omega) +
                              ", tiles " + std::to_string(c.tileSize) + ", detail " + std::to_string(c.detail);
    EXPECT_TRUE(sameBuffers(a, b)) << which;
    EXPECT_TRUE(sameBuffers(f, b)) << which << ", the first part's 16 turns for every row";
    EXPECT_NE(split.lastTimings().continuedRays, fixed.lastTimings().continuedRays) << which << ": rows ended early";
    EXPECT_EQ(split.shaderCompiles(), whole.shaderCompiles() + 1) << which;  // the rest parts' pipeline
    EXPECT_EQ(whole.lastTimings().continuedRays, 0) << which;
    EXPECT_EQ(whole.lastTimings().lastPartRays, 0) << which;
    EXPECT_LE(split.lastTimings().lastPartRays, split.lastTimings().continuedRays / 2) << which;
    if (c.detail > 1.0f) {
      EXPECT_GT(split.lastTimings().lastPartRays, 0) << which << ": every part marched rays";
    }
    // Some rays (of the 2 x 100 x 60 marched) went on; not all. (The Julia-style set's rays
    // all end within the first part's turns.)
    if (c.sphere) {
      EXPECT_GT(split.lastTimings().continuedRays, 40) << which;
    }
    EXPECT_LT(split.lastTimings().continuedRays, 2 * 100 * 60 / 2) << which;
  }
  // Two or four rays an invocation march in one part whatever the option says.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {64, 36});
  for (int rays : {2, 4}) {
    FrameRenderer renderer(context(), compiler(), stackOf(frame.fractal), frame.resolution, {.marchRays = rays});
    renderer.render(frame);
    EXPECT_EQ(renderer.lastTimings().continuedRays, 0) << rays;
  }
}

TEST_F(GpuTest, ListSlotsTakenARowAtATimeGiveTheSameFrame) {
  ASSERT_TRUE(context().limits().subgroupArithmetic && context().limits().subgroupBallot)
      << "lavapipe has both: a SIMD row takes its list slots with one atomic";
  // The march's hits and its rays going on, their slots taken a SIMD row at a time against one
  // invocation at a time (march.comp reserveHits): every output, AOVs included, bit for bit, and
  // as many rays go on. Two and eight rays an invocation; 22-pixel tiles (a hit list's
  // workgroups counted from its tile's first hit) and a list of a tile at a time.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {100, 60});
  frame.march.samples = 2;
  for (const int rays : {2, 8})
    for (const uint64_t hitListBudget : {uint64_t{0}, uint64_t{4096}}) {
      const RendererOptions rowAtATime{.tileSize = 22, .marchRays = rays, .hitListBudgetBytes = hitListBudget};
      RendererOptions laneAtATime = rowAtATime;
      laneAtATime.subgroupAppends = false;
      FrameRenderer rows(context(), compiler(), stackOf(frame.fractal), frame.resolution, rowAtATime);
      FrameRenderer lanes(context(), compiler(), stackOf(frame.fractal), frame.resolution, laneAtATime);
      const FrameBuffers a = rows.render(frame), b = lanes.render(frame);
      const std::string which = std::to_string(rays) + " rays, hit list budget " + std::to_string(hitListBudget);
      EXPECT_TRUE(sameBuffers(a, b)) << which;
      EXPECT_EQ(rows.lastTimings().continuedRays, lanes.lastTimings().continuedRays) << which;
      if (rays == 8) {
        EXPECT_GT(rows.lastTimings().continuedRays, 0) << which;
      }
      size_t hits = 0;
      for (size_t i = 0; i < a.pixelCount(); ++i) hits += a.rgba[4 * i + 3] > 0.0f ? 1u : 0u;
      EXPECT_GT(hits, 300u) << which;  // several of the surface pass's workgroups of 128 hits a tile
    }
}

TEST_F(GpuTest, PassesOverTheHitListInRowsOfWorkgroupsGiveTheSameFrame) {
  // HBAO, the blur and the shade pass over the hit list take rows of at most the device's
  // workgroups in x (a 4K frame half covered passes lavapipe's 65535 in one row): rows of 3
  // workgroups here, bit for bit against one row; one sample without AOVs (shade over the
  // list too) and two with.
  for (const bool aovs : {false, true}) {
    scene::FrameState frame = frameOf(testing::devilsHedronParams(), {100, 60});
    frame.march.samples = aovs ? 2 : 1;
    const FrameBuffers oneRow = renderOnce(frame, {.aovs = aovs});
    const FrameBuffers rows = renderOnce(frame, {.aovs = aovs, .hitGroupsPerRow = 3});
    EXPECT_TRUE(sameBuffers(oneRow, rows)) << "aovs " << aovs;
    size_t hits = 0;
    for (size_t i = 0; i < rows.pixelCount(); ++i) hits += rows.rgba[4 * i + 3] > 0.0f ? 1u : 0u;
    EXPECT_GT(hits, 3u * 64u * 2u);  // more than two rows of three workgroups
  }
  // A tile whose indirect dispatches could pass 65535 workgroups in x is refused up front.
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {4096, 4096});
  EXPECT_THROW(FrameRenderer(context(), compiler(), stackOf(frame.fractal), frame.resolution, {.tileSize = 4096}),
               InternalError);
}

TEST_F(GpuTest, FourOrEightRaysPerInvocationGiveTheSameFrameAsTwo) {
  // 24-pixel tiles over 61, 62 and 63 rows and 99 or 100 columns: the last tile's 13, 14 and
  // 15 rows end in 1, 2 and 3 rows of a four (and a pair's lone row in two of them), and 99
  // columns leave an eight's second column (its rays e-h) out of the frame. Every output,
  // AOVs included, bit for bit; two samples, so averages and front-most picks too. Eight
  // rays in one march (in parts: TheMarchInPartsGivesTheSameFrame).
  for (const glm::ivec2 size : {glm::ivec2(100, 61), glm::ivec2(100, 62), glm::ivec2(99, 63)}) {
    scene::FrameState frame = frameOf(testing::devilsHedronParams(), size);
    frame.march.samples = 2;
    const FrameBuffers pairs = renderOnce(frame, {.tileSize = 24, .marchRays = 2});
    for (int rays : {4, 8}) {
      const FrameBuffers more = renderOnce(frame, {.tileSize = 24, .marchRays = rays, .marchInParts = false});
      EXPECT_TRUE(sameBuffers(pairs, more)) << size.x << "x" << size.y << ", " << rays << " rays";
      size_t hits = 0;
      for (size_t i = 0; i < more.pixelCount(); ++i) hits += more.rgba[4 * i + 3] > 0.0f ? 1u : 0u;
      EXPECT_GT(hits, 100u) << size.x << "x" << size.y;
    }
  }
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {16, 16});
  EXPECT_THROW(FrameRenderer(context(), compiler(), stackOf(frame.fractal), frame.resolution, {.marchRays = 3}),
               InternalError);
}

TEST_F(GpuTest, ConesInEightsGiveTheSameFrameAsInPairs) {
  // The cone pass with eight cones an invocation (two columns of four blocks) against two (one
  // above the other): 22-pixel tiles over 100 or 99 columns and 61 or 63 rows cut the eights
  // and the pairs at the tile and frame edges; a camera outside the bounding sphere and one
  // inside it (every ray enters: the steps shares without rays). Every output, AOVs included,
  // bit for bit, and the same blocks marched.
  for (const glm::ivec2 size : {glm::ivec2(100, 61), glm::ivec2(99, 63)})
    for (const glm::vec3 position : {glm::vec3(0.3f, -3.2f, 0.4f), glm::vec3(0.2f, -0.9f, 0.3f)}) {
      scene::FrameState frame = frameOf(testing::devilsHedronParams(), size);
      frame.camera.position = position;
      frame.march.samples = 2;
      FrameRenderer pairs(context(), compiler(), stackOf(frame.fractal), frame.resolution,
                          {.tileSize = 22, .coneChains = 2});
      FrameRenderer eights(context(), compiler(), stackOf(frame.fractal), frame.resolution,
                           {.tileSize = 22, .coneChains = 8});
      const FrameBuffers a = pairs.render(frame), b = eights.render(frame);
      const std::string which =
          std::to_string(size.x) + "x" + std::to_string(size.y) + " from y " + std::to_string(position.y);
      EXPECT_TRUE(sameBuffers(a, b)) << which;
      EXPECT_EQ(pairs.lastTimings().marchedBlocks, eights.lastTimings().marchedBlocks) << which;
      EXPECT_GT(eights.lastTimings().marchedBlocks, 0) << which;
    }
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {16, 16});
  EXPECT_THROW(FrameRenderer(context(), compiler(), stackOf(frame.fractal), frame.resolution, {.coneChains = 4}),
               InternalError);
}

TEST_F(GpuTest, SurfaceNormalsInFoursOrEightsGiveTheSameFrameAsInPairs) {
  // Every output, AOVs included, bit for bit: the normals (and the colour they shade), the
  // orbit-trap colours (in eights, four hits an invocation: their traps in fours), a classic
  // trap's, and in ao.mode de the AO the normals aim. 24-pixel tiles: several hit lists, and
  // hit counts that end a four in one, two or three hits (the last hit its own twin).
  for (const scene::AoMode mode : {scene::AoMode::Hbao, scene::AoMode::De})
    for (const scene::ColoringMode coloring : {scene::ColoringMode::OrbitTrap, scene::ColoringMode::PointTrap}) {
      scene::FrameState frame = frameOf(testing::devilsHedronParams(), {100, 61});
      frame.coloring.mode = coloring;
      frame.ao.mode = mode;
      const FrameBuffers pairs = renderOnce(frame, {.tileSize = 24, .surfaceChains = 2});
      for (const int chains : {4, 8}) {
        const FrameBuffers more = renderOnce(frame, {.tileSize = 24, .surfaceChains = chains});
        EXPECT_TRUE(sameBuffers(pairs, more)) << chains << " chains";
        size_t unitNormals = 0;
        for (size_t i = 0; i < more.pixelCount(); ++i)
          unitNormals += std::abs(glm::length(gpuNormal(more, i)) - 1.0f) < 1e-3f;
        EXPECT_GT(unitNormals, 500u);
      }
    }
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {16, 16});
  EXPECT_THROW(FrameRenderer(context(), compiler(), stackOf(frame.fractal), frame.resolution, {.surfaceChains = 3}),
               InternalError);
}

TEST_F(GpuTest, AHitListOfATileAtATimeGivesTheSameFrame) {
  // Beyond the hit list's budget it holds one tile's hits at a time, and HBAO, its blur and
  // (one sample, no AOVs) the shading run over every pixel instead of the listed hits;
  // 24-pixel tiles; two samples with AOVs, one without: bit for bit.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {100, 61});
  for (const bool aovs : {true, false}) {
    frame.march.samples = aovs ? 2 : 1;
    const FrameBuffers listed = renderOnce(frame, {.tileSize = 24, .aovs = aovs});
    const FrameBuffers tiled = renderOnce(frame, {.tileSize = 24, .aovs = aovs, .hitListBudgetBytes = 4096});
    EXPECT_TRUE(sameBuffers(listed, tiled)) << "aovs " << aovs;
    size_t covered = 0;
    for (size_t i = 0; i < listed.pixelCount(); ++i) covered += listed.rgba[4 * i + 3] > 0.0f ? 1u : 0u;
    EXPECT_GT(covered, 500u);
    EXPECT_LT(covered, listed.pixelCount() - 500u);
  }
  EXPECT_EQ(frameMemory(frame.resolution, {.tileSize = 24, .hitListBudgetBytes = 4096}).hitListBytes,
            (FRAC_HIT_LIST_HEADER + 24u * 24u) * 4u);
  EXPECT_EQ(frameMemory(frame.resolution, {.tileSize = 24}).hitListBytes, (FRAC_HIT_LIST_HEADER + 100u * 61u) * 4u);
}

TEST_F(GpuTest, BandedReadBackGivesTheSameFrame) {
  // 100x60 read back 7 rows at a time: 9 bands, the last one 4 rows; two samples, so every
  // output holds averages and front-most picks, not one sample's values.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {100, 60});
  frame.march.samples = 2;
  const FrameBuffers whole = renderOnce(frame);

  FrameRenderer banded(context(), compiler(), stackOf(frame.fractal), frame.resolution, {.readbackRows = 7});
  const uint64_t submissionsBefore = context().stats().submissions;
  const FrameBuffers bands = banded.render(frame);
  // Per sample one march tile and the shading, then one copy per band.
  EXPECT_EQ(context().stats().submissions - submissionsBefore, 2u * 2u + 9u);
  EXPECT_GT(banded.lastTimings().gpu.copy, 0.0);
  EXPECT_TRUE(sameBuffers(whole, bands));
  EXPECT_EQ(bands.rgba.size(), 4u * 100u * 60u);
  for (size_t row = 0; row < kAovs.size(); ++row)
    EXPECT_EQ(bands.aovs[row].size(), size_t(kAovs[row].components()) * 100u * 60u) << kAovs[row].name;
}

TEST_F(GpuTest, WithoutAovsTheColourIsTheSameAndTheAovPlanesAreEmpty) {
  // Two samples with HBAO and its blur: AO shades the colour, and the last sample averages.
  // Without AOVs the march's misses write no gSurface texel (march.comp writeSurface): so the
  // second sample's misses leave the first's texels, hits among them, and with eight rays the
  // march in parts leaves them in every part.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {100, 60});
  frame.march.samples = 2;
  frame.backgroundBottom = glm::vec3(0.5f, 0.2f, 0.1f);
  const FrameBuffers all = renderOnce(frame);
  for (const RendererOptions options :
       {RendererOptions{.aovs = false}, RendererOptions{.readbackRows = 7, .aovs = false},
        RendererOptions{.aovs = false, .marchRays = 8}}) {
    FrameRenderer renderer(context(), compiler(), stackOf(frame.fractal), frame.resolution, options);
    const uint64_t submissionsBefore = context().stats().submissions;
    const FrameBuffers display = renderer.render(frame);
    const uint64_t bands = options.readbackRows ? 9u : 1u;
    EXPECT_EQ(context().stats().submissions - submissionsBefore, 2u * 2u + bands);
    ASSERT_EQ(display.rgba.size(), all.rgba.size());
    EXPECT_EQ(std::memcmp(display.rgba.data(), all.rgba.data(), all.rgba.size() * sizeof(float)), 0);
    EXPECT_EQ(display.background, all.background);
    for (size_t row = 0; row < kAovs.size(); ++row) EXPECT_TRUE(display.aovs[row].empty()) << kAovs[row].name;
  }
  for (size_t row = 0; row < kAovs.size(); ++row) EXPECT_FALSE(all.aovs[row].empty()) << kAovs[row].name;
}

TEST_F(GpuTest, EarlierSamplesTexelsReadAsMissesAndTheStampsStartAgain) {
  // gSurface is not cleared before a sample: a texel an earlier sample or frame wrote, with its
  // stamp, reads as a miss with no steps (shaders/gbuffer.glsl). Frames of two cameras one after
  // the other, four samples each, against fresh renderers: every output, AOVs (steps, depth)
  // included, bit for bit; with the stamps starting again every 3 samples (a clear), too. The
  // second camera's frame is half sky beside the fractal, whose blocks the march never writes.
  scene::FrameState near = frameOf(testing::devilsHedronParams(), {100, 60});
  near.march.samples = 4;
  scene::FrameState far = near;
  far.camera.lookAt = near.camera.lookAt + glm::vec3(1.6f, 0.0f, 0.0f);
  // Without AOVs the cone pass writes no steps shares and the march only its hits' texels; with
  // eight rays the march comes in parts.
  for (const bool aovs : {true, false})
    for (const int rays : {2, 8})
      for (const int32_t lastStamp : {0, 3}) {
        FrameRenderer renderer(context(), compiler(), stackOf(near.fractal), near.resolution,
                               {.aovs = aovs, .marchRays = rays, .lastSurfaceStamp = lastStamp});
        for (const scene::FrameState* frame : {&near, &far, &near}) {
          const FrameBuffers a = renderer.render(*frame);
          EXPECT_TRUE(sameBuffers(a, renderOnce(*frame, {.aovs = aovs})))
              << "aovs " << aovs << ", rays " << rays << ", last stamp " << lastStamp;
        }
      }
}

TEST_F(GpuTest, TheAutomaticTileSizeIsTheDevices) {
  // A frame wider than the device's tiles (1024 pixels on a CPU device, 512 on a GPU) in as
  // many tiles as that size gives, bit for bit what tiles of that size given by hand give.
  const int tile = tileSizeFor(context().device());
  EXPECT_EQ(resolvedOptions(context(), {tile + 76, 60}, {}).tileSize, tile);
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {tile + 76, 60});
  FrameRenderer automatic(context(), compiler(), stackOf(frame.fractal), frame.resolution);
  const FrameBuffers a = automatic.render(frame);
  EXPECT_EQ(automatic.lastTimings().tiles, 2);
  EXPECT_TRUE(sameBuffers(a, renderOnce(frame, {.tileSize = tile})));
}

TEST_F(GpuTest, TheRendererAllocatesWhatTheMemoryBudgetCounts) {
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {100, 60});
  const RendererOptions variants[] = {{},
                                      {.readbackRows = 7},
                                      {.aovs = false},
                                      {.readbackRows = 7, .aovs = false},
                                      {.tileSize = 48, .marchRays = 8},
                                      {.marchRays = 8, .marchInParts = false}};
  for (const RendererOptions& options : variants) {
    const gpu::ContextStats before = context().stats();
    const FrameRenderer renderer(context(), compiler(), stackOf(frame.fractal), frame.resolution, options);
    const gpu::ContextStats after = context().stats();
    const FrameMemory expected = frameMemory(frame.resolution, resolvedOptions(context(), frame.resolution, options));
    EXPECT_EQ(after.imageBytesCreated - before.imageBytesCreated, expected.imageBytes())
        << options.readbackRows << " " << options.aovs;
    EXPECT_EQ(after.bufferBytesCreated - before.bufferBytesCreated, expected.bufferBytes())
        << options.readbackRows << " " << options.aovs;
  }
}

TEST_F(GpuTest, NewParametersDoNotRecompile) {
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {64, 36});
  const uint64_t pipelinesBefore = context().stats().pipelinesCreated;
  FrameRenderer renderer(context(), compiler(), stackOf(frame.fractal), frame.resolution);
  EXPECT_EQ(renderer.shaderCompiles(), 6);  // cone, march, surface, HBAO, blur and shade, once
  EXPECT_EQ(context().stats().pipelinesCreated, pipelinesBefore + 6);
  const FrameBuffers first = renderer.render(frame);

  // Every kind of number changes: operator parameters, scale, offset, camera, colours.
  frame.fractal.scale = 2.1f;
  frame.fractal.offset = {-1.1f, -0.9f, -1.0f};
  frame.fractal.operators[0].at("normal") = glm::normalize(glm::vec3(0.6f, 0.8f, 0.1f));
  frame.fractal.operators[3] = fractal::makeOperator("sphere_fold", {0.3f, 1.1f});
  frame.camera.position = {0.3f, 0.2f, 3.0f};
  frame.coloring.colors[0] = {0.9f, 0.1f, 0.1f};
  const FrameBuffers second = renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 6);
  EXPECT_EQ(context().stats().pipelinesCreated, pipelinesBefore + 6);
  EXPECT_FALSE(sameBuffers(first, second));
  // ... and the second frame is exactly what a fresh renderer makes of it: no stale state.
  EXPECT_TRUE(sameBuffers(second, renderOnce(frame)));
}

TEST_F(GpuTest, TheSurfacePassIsBuiltForTheFramesColouringAndAo) {
  // The surface pass compiles the colouring and the AO mode in (neither is animatable): a frame
  // with others builds it again, once, and renders what a fresh renderer makes of it.
  scene::FrameState frame = frameOf(testing::devilsHedronParams(), {64, 36});
  FrameRenderer renderer(context(), compiler(), stackOf(frame.fractal), frame.resolution);
  const FrameBuffers orbit = renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 6);
  frame.coloring.mode = scene::ColoringMode::PlaneTrap;
  const FrameBuffers plane = renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 7);
  EXPECT_TRUE(sameBuffers(plane, renderOnce(frame)));
  EXPECT_FALSE(sameBuffers(plane, orbit));
  renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 7) << "the same modes: no build";
  frame.ao.mode = scene::AoMode::De;
  const FrameBuffers deAo = renderer.render(frame);
  EXPECT_EQ(renderer.shaderCompiles(), 8);
  EXPECT_TRUE(sameBuffers(deAo, renderOnce(frame)));
  EXPECT_FALSE(sameBuffers(deAo, plane));
  frame.coloring.mode = scene::ColoringMode::Solid;
  frame.ao.enabled = false;
  EXPECT_TRUE(sameBuffers(renderer.render(frame), renderOnce(frame)));
  EXPECT_EQ(renderer.shaderCompiles(), 9);
  // Warmed up like the timeline's frames, the renderer builds nothing at its first frame.
  frame.coloring.mode = scene::ColoringMode::PointTrap;
  frame.ao = {};
  frame.ao.mode = scene::AoMode::De;
  FrameRenderer warmed(context(), compiler(), stackOf(frame.fractal), frame.resolution);
  warmed.warmUp(frame);
  EXPECT_EQ(warmed.shaderCompiles(), 7);  // the constructor's six, the warm-up's surface pass
  EXPECT_TRUE(sameBuffers(warmed.render(frame), renderOnce(frame)));
  EXPECT_EQ(warmed.shaderCompiles(), 7);
}

TEST_F(GpuTest, FrameThatDoesNotFitTheRendererIsAnInternalError) {
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {32, 18});
  FrameRenderer renderer(context(), compiler(), stackOf(frame.fractal), frame.resolution);
  scene::FrameState otherSize = frame;
  otherSize.resolution = {64, 36};
  EXPECT_THROW(renderer.render(otherSize), InternalError);
  scene::FrameState otherStack = frame;
  otherStack.fractal.operators.pop_back();
  EXPECT_THROW(renderer.render(otherStack), InternalError);
  EXPECT_NO_THROW(renderer.render(frame));
}

TEST_F(GpuTest, WarmUpThenRender) {
  const scene::FrameState frame = frameOf(testing::devilsHedronParams(), {320, 180});
  FrameRenderer renderer(context(), compiler(), stackOf(frame.fractal), frame.resolution);
  renderer.warmUp();
  const FrameBuffers first = renderer.render(frame);
  const RenderTimings t = renderer.lastTimings();
  std::cout << "  320x180 Devils Hedron after warm-up: march " << t.marchSeconds * 1e3 << " ms (" << t.tiles
            << " tiles), shade+copy " << t.shadeSeconds * 1e3 << " ms, readback " << t.readbackSeconds * 1e3 << " ms\n";
  EXPECT_TRUE(sameBuffers(first, renderer.render(frame)));  // deterministic
}

}  // namespace fracaleido::render
