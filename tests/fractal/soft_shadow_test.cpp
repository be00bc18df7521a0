// The soft-shadow twin (fractal/soft_shadow.h) on the Menger sponge, whose faces and tunnels
// are where one can say by hand what is lit and what is not.
#include "fractal/soft_shadow.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace fracaleido::fractal {
namespace {

// timelines/menger-sponge.yaml: the sponge fills [-1, 1]^3; the tunnel through the middle of
// each face is 2/3 wide.
FractalParams mengerSponge() {
  FractalParams params;
  params.iterations = 8;
  params.scale = 3;
  params.offset = {-2, -2, -2};
  for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, -1, 0),
                            glm::vec3(1, 0, -1), glm::vec3(0, 1, -1)})
    params.operators.push_back(makeOperator("plane_fold", {glm::normalize(n), 0.0f}));
  params.operators.push_back(makeOperator("plane_fold", {glm::vec3(0, 0, 1), 0.3333333f}));
  return params;
}

constexpr float kCone = 0.002f;  // the hit threshold per unit of distance from the "camera"

struct SurfacePoint {
  glm::vec3 position;
  glm::vec3 normal;
  float threshold;
};

// Where a ray from `from` along `dir` meets the sponge, as the march finds it.
SurfacePoint hitFrom(const DistanceEstimator& de, glm::vec3 from, glm::vec3 dir) {
  MarchSettings settings;
  settings.maxSteps = 500;
  settings.coneFactor = kCone;
  const MarchResult r = march(de, from, glm::normalize(dir), settings);
  EXPECT_TRUE(r.hit);
  const glm::vec3 p = from + r.t * glm::normalize(dir);
  return {p, de.normal(p, normalStep(r.t, kCone)), r.t * kCone};
}

float shadowAt(const DistanceEstimator& de, const SurfacePoint& hit, glm::vec3 toLight, float softnessDegrees) {
  const ShadowRay ray =
      shadowRayTowards(hit.position, hit.normal, hit.threshold, false, -glm::normalize(toLight), 30.0f);
  ShadowSettings settings;
  settings.maxSteps = 500;
  settings.tanHalfSoftness = std::tan(glm::radians(softnessDegrees) / 2.0f);
  return softShadow(de, ray, settings);
}

TEST(SoftShadow, TheTopFaceLitFromAboveIsOpen) {
  const DistanceEstimator de(mengerSponge());
  const SurfacePoint top = hitFrom(de, {0.8f, 3.0f, 0.75f}, {0, -1, 0});
  EXPECT_NEAR(top.position.y, 1.0f, 0.01f);
  EXPECT_GT(top.normal.y, 0.99f);
  for (const float softness : {0.0f, 2.0f, 8.0f}) EXPECT_EQ(shadowAt(de, top, {0.2f, 1.0f, 0.1f}, softness), 1.0f);
}

TEST(SoftShadow, ATunnelWallLitAcrossTheTunnelIsInTheOppositeWallsShadow) {
  // The wall x = 1/3 of the vertical tunnel through the top face, facing -x, 0.1 below the top.
  const DistanceEstimator de(mengerSponge());
  const SurfacePoint wall = hitFrom(de, {0.0f, 0.9f, 0.1f}, {1, 0, 0});
  EXPECT_NEAR(wall.position.x, 1.0f / 3.0f, 0.01f);
  EXPECT_LT(wall.normal.x, -0.99f);
  // Towards a light across the tunnel and down into the far wall: occluded, hard or soft ...
  const glm::vec3 acrossAndDown(-1.0f, -0.3f, 0.05f);
  for (const float softness : {0.0f, 2.0f, 8.0f}) EXPECT_EQ(shadowAt(de, wall, acrossAndDown, softness), 0.0f);
  const MarchSettings fine{.maxSteps = 5000, .maxDistance = 3.0f, .coneFactor = 1e-3f};
  EXPECT_TRUE(march(de, wall.position + 2.0f * wall.threshold * wall.normal, glm::normalize(acrossAndDown), fine).hit)
      << "the far wall is there";
  // ... across and up, out over the top face (which the ray clears by 0.1): lit when hard,
  // while a soft light's penumbra grows as the ray passes over the top's edge.
  const glm::vec3 acrossAndUp(-1.0f, 0.45f, 0.0f);
  EXPECT_EQ(shadowAt(de, wall, acrossAndUp, 0.0f), 1.0f);
  const float soft2 = shadowAt(de, wall, acrossAndUp, 2.0f), soft20 = shadowAt(de, wall, acrossAndUp, 20.0f),
              soft60 = shadowAt(de, wall, acrossAndUp, 60.0f);
  EXPECT_EQ(soft2, 1.0f);
  EXPECT_GE(soft20, soft60);
  EXPECT_LT(soft60, 0.9f);
  EXPECT_GT(soft60, 0.0f);
  // Facing away from the light: in its own shadow, with no step taken.
  EXPECT_EQ(shadowAt(de, wall, {1.0f, 0.2f, 0.0f}, 2.0f), 0.0f);
}

TEST(SoftShadow, APointLightBeforeTheOccluderLightsThePoint) {
  // The same wall point, a point light inside the tunnel between it and the far wall: nothing
  // lies between them, though the directional light the same way is occluded.
  const DistanceEstimator de(mengerSponge());
  const SurfacePoint wall = hitFrom(de, {0.0f, 0.9f, 0.1f}, {1, 0, 0});
  const glm::vec3 towards = glm::normalize(glm::vec3(-1.0f, -0.3f, 0.05f));
  const ShadowSettings hard{.maxSteps = 500, .boundingRadius = 0.0f, .tanHalfSoftness = 0.0f};
  const ShadowRay point =
      shadowRayTowards(wall.position, wall.normal, wall.threshold, true, wall.position + 0.3f * towards, 30.0f);
  EXPECT_NEAR(point.end, 0.3f, 0.01f);
  EXPECT_EQ(softShadow(de, point, hard), 1.0f);
  const ShadowRay beyond =
      shadowRayTowards(wall.position, wall.normal, wall.threshold, true, wall.position + 2.0f * towards, 30.0f);
  EXPECT_EQ(softShadow(de, beyond, hard), 0.0f);
}

TEST(SoftShadow, TheBoundingSphereEndsTheRay) {
  // Outside the sphere and moving away: lit at once; the same ray without the sphere marches on.
  const DistanceEstimator de(mengerSponge());
  const ShadowRay ray = shadowRayTowards({0, 0, 3}, {0, 0, 1}, 1e-3f, false, {0, 0, -1}, 30.0f);
  EXPECT_EQ(softShadow(de, ray, {.maxSteps = 500, .boundingRadius = 2.0f, .tanHalfSoftness = 1.0f}), 1.0f);
  EXPECT_LT(softShadow(de, ray, {.maxSteps = 500, .boundingRadius = 0.0f, .tanHalfSoftness = 1.0f}), 1.0f)
      << "the penumbra of a light 90 degrees wide sees the sponge from 2 units off";
}

}  // namespace
}  // namespace fracaleido::fractal
