// The benchmark's DE-evaluation count (tools/bench/harness/de_count.h) against the CPU
// reference march of engine/fractal on a small frame, and its per-hit normal taps against
// the generated march shader.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "de_count.h"
#include "fractal/distance_estimator.h"
#include "gpu_test_support.h"
#include "scene/camera.h"
#include "shader/codegen.h"

namespace fracaleido::bench {
namespace {

using testing::GpuTest;

// The DE evaluations of the frame on the CPU: the reference march's steps, and the normal's
// taps at each hit (fractal::DistanceEstimator::normal: central differences).
DeCount cpuCount(const scene::FrameState& frame) {
  const fractal::DistanceEstimator de(frame.fractal);
  const scene::CameraBasis basis = scene::cameraBasis(frame.camera, frame.resolution);
  const float cone = scene::coneFactor(basis, frame.resolution.y, frame.march.detail);
  const fractal::MarchSettings settings = testing::cpuMarchSettings(frame, cone);
  DeCount count;
  for (int y = 0; y < frame.resolution.y; ++y)
    for (int x = 0; x < frame.resolution.x; ++x) {
      const glm::vec3 dir = scene::primaryRay(basis, frame.resolution, float(x) + 0.5f, float(y) + 0.5f);
      const fractal::MarchResult r = fractal::march(de, basis.position, dir, settings);
      count.march += r.steps;
      if (r.hit) count.hitSamples += 1;
    }
  count.normal = 6 * count.hitSamples;
  return count;
}

TEST_F(GpuTest, DeCountMatchesTheCpuReferenceMarch) {
  scene::FrameState frame = testing::frameOf(testing::devilsHedronParams(), {64, 36});
  frame.ao.enabled = false;
  frame.coloring.mode = scene::ColoringMode::Solid;
  // The CPU reference has no cone pass (ConePassKeepsTheImageWithFewerSteps counts with it).
  const FrameBuffers gpu = testing::renderOnce(frame, {.coneMarch = false});
  const DeCount counted = countDeEvaluations(gpu, frame);
  const DeCount cpu = cpuCount(frame);
  ASSERT_GT(cpu.hitSamples, 200);  // the hedron fills a good part of the frame
  // GPU and CPU round differently, so a few rays stop a step apart; the totals agree closely.
  EXPECT_NEAR(counted.march, cpu.march, 0.005 * cpu.march);
  EXPECT_NEAR(counted.hitSamples, cpu.hitSamples, 3);
  EXPECT_NEAR(counted.normal, cpu.normal, 6 * 3);
  EXPECT_EQ(counted.trap, 0);
  EXPECT_EQ(counted.deAo, 0);
}

TEST_F(GpuTest, DeCountAddsTrapAndDeAoTapsPerHitSample) {
  scene::FrameState frame = testing::frameOf(testing::devilsHedronParams(), {32, 18});
  frame.march.samples = 4;
  frame.coloring.mode = scene::ColoringMode::PointTrap;
  frame.ao.enabled = true;
  frame.ao.mode = scene::AoMode::De;
  frame.ao.steps = 5;
  const FrameBuffers gpu = testing::renderOnce(frame);
  const DeCount counted = countDeEvaluations(gpu, frame);
  ASSERT_GT(counted.hitSamples, 0);
  EXPECT_NEAR(counted.hitSamples, std::round(counted.hitSamples), 1e-3);  // whole samples, 4 per pixel
  EXPECT_DOUBLE_EQ(counted.trap, counted.hitSamples);
  EXPECT_DOUBLE_EQ(counted.deAo, 5 * counted.hitSamples);
  EXPECT_DOUBLE_EQ(counted.total(), counted.march + (kNormalTaps + 1 + 5) * counted.hitSamples);
}

// kNormalTaps is read off the code: the DE calls of surfaceGradient, and of the two-hit
// versions surface.comp uses (two points per call in pairs, four in fours).
int callsIn(const std::string& text, const std::string& function, const std::string& callee) {
  const size_t start = text.find(function);
  if (start == std::string::npos) return -1;
  const size_t end = text.find("\n}", start);
  if (end == std::string::npos) return -1;
  const std::string body = text.substr(start, end - start);
  int calls = 0;
  for (size_t at = body.find(callee); at != std::string::npos; at = body.find(callee, at + 1)) ++calls;
  return calls;
}

TEST(BenchDeCount, NormalTapsAreTheDistanceCallsOfSurfaceGradient) {
  const fractal::OperatorStack stack = {&fractal::operatorNamed("plane_fold")};
  const std::string text = shader::generateSurfaceShader(stack).text;
  EXPECT_EQ(callsIn(text, "vec4 surfaceGradient(", "distanceEstimate("), kNormalTaps);
  EXPECT_EQ(callsIn(text, "void surfaceGradientPair(", "distanceEstimatePair("), kNormalTaps);
  EXPECT_NE(text.find("surfaceGradientPair(a.position"), std::string::npos)
      << "surface.comp takes its normals in pairs";
  // Two hits' 2 x 6 taps in fours: three calls of four points.
  EXPECT_EQ(4 * callsIn(text, "void surfaceGradientPairInFours(", "distanceEstimateQuad("), 2 * kNormalTaps);
  EXPECT_NE(shader::generateSurfaceShader(stack, 4).text.find("#define FRAC_SURFACE_CHAINS 4"), std::string::npos);
}

}  // namespace
}  // namespace fracaleido::bench
