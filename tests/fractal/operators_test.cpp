#include "fractal/operators.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace fracaleido::fractal {
namespace {

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-6f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

}  // namespace

TEST(Operators, NamesRoundTrip) {
  for (std::string_view name : kOperatorNames) {
    const auto kind = operatorFromName(name);
    ASSERT_TRUE(kind.has_value()) << name;
    EXPECT_EQ(operatorName(*kind), name);
  }
  EXPECT_FALSE(operatorFromName("plane-fold").has_value());
}

TEST(Operators, PlaneFoldReflectsOnlyTheNegativeSide) {
  const PlaneFold fold{glm::normalize(glm::vec3(1, 1, 0))};
  glm::vec3 p(-1, 0, 2);
  float dr = 3;
  apply(fold, p, dr);
  expectNear(p, {0, 1, 2});  // (x, y) -> (-y, -x)
  EXPECT_EQ(dr, 3);
  glm::vec3 q(2, -1, 0);  // positive side: unchanged
  apply(fold, q, dr);
  expectNear(q, {2, -1, 0});
}

TEST(Operators, RotationIsCounterClockwiseAboutTheAxis) {
  glm::vec3 p(1, 0, 0);
  float dr = 1;
  apply(Rotation{{0, 0, 1}, 90}, p, dr);
  expectNear(p, {0, 1, 0});
  glm::vec3 q(0, 1, 0);
  apply(Rotation{{1, 0, 0}, 90}, q, dr);  // +y -> +z about +x
  expectNear(q, {0, 0, 1});
  glm::vec3 r(1, 2, 3);
  apply(Rotation{glm::normalize(glm::vec3(1, 1, 1)), 120}, r, dr);  // cycles the axes
  expectNear(r, {3, 1, 2}, 1e-5f);
}

TEST(Operators, BoxFoldMirrorsAtTheLimit) {
  glm::vec3 p(1.5f, -0.5f, -3.0f);
  float dr = 1;
  apply(BoxFold{1}, p, dr);
  expectNear(p, {0.5f, -0.5f, 1.0f});
}

TEST(Operators, SphereFoldScalesPointAndDerivative) {
  const SphereFold fold{0.25f, 1.0f};
  glm::vec3 inner(0.1f, 0, 0);  // r2 = 0.01 < min: linear scaling by fixed/min = 4
  float dr = 1;
  apply(fold, inner, dr);
  expectNear(inner, {0.4f, 0, 0});
  EXPECT_FLOAT_EQ(dr, 4);
  glm::vec3 middle(0, 0.8f, 0);  // r2 = 0.64: inversion by fixed/r2
  dr = 1;
  apply(fold, middle, dr);
  expectNear(middle, {0, 0.8f / 0.64f, 0});
  EXPECT_FLOAT_EQ(dr, 1 / 0.64f);
  glm::vec3 outer(0, 0, 2);  // r2 >= fixed: unchanged
  dr = 1;
  apply(fold, outer, dr);
  expectNear(outer, {0, 0, 2});
  EXPECT_FLOAT_EQ(dr, 1);
}

TEST(Operators, PackedRotationHoldsTheMatrixColumns) {
  const Rotation rotation{glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f)), 37};
  const PackedOperator slots = pack(rotation);
  const glm::mat3 m{glm::vec3(slots[0]), glm::vec3(slots[1]), glm::vec3(slots[2])};
  glm::vec3 p(0.4f, 1.1f, -0.7f);
  float dr = 1;
  const glm::vec3 viaMatrix = m * p;
  apply(rotation, p, dr);
  expectNear(viaMatrix, p);
}

TEST(Operators, PackedParametersFollowTheGlslLayout) {
  EXPECT_EQ(pack(PlaneFold{{0, 1, 0}})[0], glm::vec4(0, 1, 0, 0));
  EXPECT_EQ(pack(BoxFold{1.5f})[0], glm::vec4(1.5f, 0, 0, 0));
  EXPECT_EQ(pack(SphereFold{0.25f, 1.0f})[0], glm::vec4(0.25f, 1.0f, 4.0f, 0));
}

}  // namespace fracaleido::fractal
