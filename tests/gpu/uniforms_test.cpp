// packFrameUniforms: the frame block's fixed arrays refuse what they cannot hold (a caller's
// bug: the timeline never makes more), and the lights and gradient stops land in their slots.
#include "render/uniforms.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace fracaleido::render {
namespace {

TEST(PackFrameUniforms, LightsAndGradientStopsInTheirSlotsAndNoMoreThanTheyHold) {
  scene::FrameState frame;
  scene::LightState point;
  point.point = true;
  point.position = {1, 2, 3};
  point.color = {0.5f, 1, 0.25f};
  point.intensity = 2;
  point.shadows = true;
  point.shadowSoftnessDegrees = 90;  // tan(45 degrees) = 1
  frame.lights = {scene::LightState{}, point};
  frame.coloring.gradient = {{0, {0, 0, 0}}, {1, {1, 0.5f, 0}}};
  const abi::FrameUniforms u = packFrameUniforms(frame);
  EXPECT_EQ(u.lightColor.w, 2.0f);
  EXPECT_EQ(u.lights[1].w, -1.0f) << "no shadows";
  EXPECT_EQ(u.lights[2], glm::vec4(1, 2, 3, 1));
  EXPECT_EQ(glm::vec3(u.lights[3]), glm::vec3(1, 2, 0.5f));
  EXPECT_NEAR(u.lights[3].w, 1.0f, 1e-6f) << "tan(softness / 2)";
  EXPECT_EQ(u.shadowImages, glm::vec4(1, 0, 0, 0)) << "a light of 0-3 has shadows, none of 4-7";
  frame.lights = {scene::LightState{}, scene::LightState{}, scene::LightState{}, scene::LightState{}, point};
  EXPECT_EQ(packFrameUniforms(frame).shadowImages, glm::vec4(0, 1, 0, 0));
  frame.lights = {point};
  EXPECT_EQ(u.paletteC.w, 2.0f);
  EXPECT_EQ(u.gradientStops[1], glm::vec4(1, 0.5f, 0, 1));

  frame.lights.assign(scene::kMaxLights + 1, scene::LightState{});
  EXPECT_THROW(packFrameUniforms(frame), InternalError);
  frame.lights.clear();
  EXPECT_THROW(packFrameUniforms(frame), InternalError);
  frame.lights = {scene::LightState{}};
  frame.coloring.gradient.assign(fractal::kMaxGradientStops + 1, {0.5f, {1, 1, 1}});
  EXPECT_THROW(packFrameUniforms(frame), InternalError);
}

}  // namespace
}  // namespace fracaleido::render
