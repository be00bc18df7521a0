#pragma once
// Shared by the GPU tests: one validated Vulkan context per test process, a shader compiler
// without a disk cache (tests compile from source), the seed's presets, and a fixture that
// fails any test during which the validation layer reported an error.
#include <cstring>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/frame_buffers.h"
#include "fractal/distance_estimator.h"
#include "gpu/context.h"
#include "render/frame_renderer.h"
#include "scene/frame_state.h"
#include "shader/compiler.h"

namespace fracaleido::testing {

// Validation on (the point of these tests); automatic device choice (lavapipe here).
inline gpu::Context& sharedContext() {
  static gpu::Context context(gpu::ContextOptions{.device = "", .validation = true});
  return context;
}

inline const shader::ShaderCompiler& sharedCompiler() {
  static const shader::ShaderCompiler compiler(std::nullopt);
  return compiler;
}

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override { errorsBefore_ = sharedContext().validationCounts().errors; }
  void TearDown() override {
    EXPECT_EQ(sharedContext().validationCounts().errors - errorsBefore_, 0)
        << "the Vulkan validation layer reported errors during this test (printed on stderr)";
  }
  gpu::Context& context() { return sharedContext(); }
  const shader::ShaderCompiler& compiler() { return sharedCompiler(); }

 private:
  int errorsBefore_ = 0;
};

// The seed's Devils Hedron (squared sphere-fold radii), 12 iterations.
inline fractal::FractalParams devilsHedronParams() {
  fractal::FractalParams params;
  params.iterations = 12;
  params.scale = 2;
  params.offset = {-1, -1, -1};
  params.operators = {fractal::makeOperator("plane_fold", {glm::normalize(glm::vec3(0.71f, 0.71f, 0))}),
                      fractal::makeOperator("plane_fold", {glm::normalize(glm::vec3(0.71f, 0, 0.71f))}),
                      fractal::makeOperator("plane_fold", {glm::normalize(glm::vec3(0, 0.71f, 0.71f))}),
                      fractal::makeOperator("sphere_fold", {0.25f, 1.0f})};
  return params;
}

// A frame of `params` seen from (0, 0, 3.2) looking at the origin, fov 60.
inline scene::FrameState frameOf(fractal::FractalParams params, glm::ivec2 resolution) {
  scene::FrameState frame;
  frame.resolution = resolution;
  frame.fractal = std::move(params);
  frame.camera.position = {0, 0, 3.2f};
  frame.camera.lookAt = {0, 0, 0};
  frame.camera.fovDegrees = 60;
  frame.march.maxSteps = 200;
  frame.march.maxDistance = glm::length(frame.camera.position) + 25.0f;  // `auto`
  return frame;
}

inline fractal::OperatorStack stackOf(const fractal::FractalParams& params) {
  return fractal::stackOf(params.operators);
}

// One frame from a fresh renderer.
// The CPU reference march's settings for `frame` as the GPU marches it: the same step limit,
// far plane, pixel cone, over-relaxation and bounding sphere.
inline fractal::MarchSettings cpuMarchSettings(const scene::FrameState& frame, float cone) {
  return {frame.march.maxSteps, frame.march.maxDistance, cone, frame.march.overRelaxation,
          fractal::boundingRadius(frame.fractal, frame.march.maxDistance * cone)};
}

inline FrameBuffers renderOnce(const scene::FrameState& frame, render::RendererOptions options = {}) {
  render::FrameRenderer renderer(sharedContext(), sharedCompiler(), stackOf(frame.fractal), frame.resolution, options);
  return renderer.render(frame);
}

// Whether pixel i of a one-sample frame is a hit (A is the coverage), and its normal and
// position from the N and P AOVs.
inline bool gpuHit(const FrameBuffers& f, size_t i) { return f.rgba[4 * i + 3] == 1.0f; }
inline glm::vec3 aovVector(const FrameBuffers& f, size_t row, size_t i) {
  const std::vector<float>& plane = f.aovs[row];
  return {plane[3 * i], plane[3 * i + 1], plane[3 * i + 2]};
}
inline glm::vec3 gpuNormal(const FrameBuffers& f, size_t i) { return aovVector(f, aov::kNormal, i); }
inline glm::vec3 gpuPosition(const FrameBuffers& f, size_t i) { return aovVector(f, aov::kPosition, i); }

// Every plane bit for bit: the colour, each AOV of core/aovs.h's table, the background.
inline bool sameBuffers(const FrameBuffers& a, const FrameBuffers& b) {
  const auto same = [](const std::vector<float>& x, const std::vector<float>& y) {
    // An empty plane (no AOVs, a uniform background) has no data(): memcmp must not see it.
    return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0);
  };
  bool aovs = true;
  for (size_t row = 0; row < kAovs.size(); ++row) aovs = aovs && same(a.aovs[row], b.aovs[row]);  // every row, P too
  return a.width == b.width && a.height == b.height && same(a.rgba, b.rgba) && aovs && same(a.background, b.background);
}

}  // namespace fracaleido::testing
