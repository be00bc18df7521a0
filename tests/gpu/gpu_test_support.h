#pragma once
// Shared by the GPU tests: one validated Vulkan context per test process, a shader compiler
// without a disk cache (tests compile from source), the seed's presets, and a fixture that
// fails any test during which the validation layer reported an error.
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gpu/context.h"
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
  params.operators = {fractal::PlaneFold{glm::normalize(glm::vec3(0.71f, 0.71f, 0))},
                      fractal::PlaneFold{glm::normalize(glm::vec3(0.71f, 0, 0.71f))},
                      fractal::PlaneFold{glm::normalize(glm::vec3(0, 0.71f, 0.71f))},
                      fractal::SphereFold{0.25f, 1.0f}};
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

}  // namespace fracaleido::testing
