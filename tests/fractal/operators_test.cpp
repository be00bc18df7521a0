#include "fractal/operator.h"

#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "../doc_table.h"
#include "core/errors.h"
#include "fractal/operator_table.h"

namespace fracaleido::fractal {
namespace {

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-6f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

}  // namespace

TEST(Operators, NamesRoundTrip) {
  for (std::string_view name : operatorNames()) {
    const OperatorDescriptor* op = findOperator(name);
    ASSERT_NE(op, nullptr) << name;
    EXPECT_EQ(op->name, name);
  }
  EXPECT_EQ(findOperator("plane-fold"), nullptr);
  EXPECT_THROW(operatorNamed("plane-fold"), InternalError);
}

// Every descriptor is complete: functions set, parameters that fit the value array, atMost
// naming a number of the same operator, and a default for each parameter within its range.
TEST(Operators, DescriptorsAreComplete) {
  for (const OperatorDescriptor* op : operatorDescriptors()) {
    SCOPED_TRACE(std::string(op->name));
    EXPECT_NE(op->pack, nullptr);
    EXPECT_NE(op->apply, nullptr);
    EXPECT_NE(op->bound, nullptr);
    EXPECT_GT(op->flops.executed, 0);
    EXPECT_LE(op->flops.executed, op->flops.allArms);
    EXPECT_LE(op->params.size(), static_cast<size_t>(kMaxOperatorParams));
    for (const ParamSpec& p : op->params) {
      EXPECT_FALSE(p.meaning.empty()) << p.key;
      if (p.range.kind == NumberRange::Kind::Greater) {
        EXPECT_GT(p.defaultValue.x, p.range.low) << p.key;
      }
      if (!p.atMost.empty()) {
        const int other = paramIndex(*op, p.atMost);
        ASSERT_GE(other, 0) << p.key;
        EXPECT_LE(p.defaultValue.x, op->params[static_cast<size_t>(other)].defaultValue.x) << p.key;
      }
    }
  }
}

// The CPU twin of each operator reads the packed slots, as its GLSL function does: packing and
// applying by hand gives what apply(Operator) gives.
TEST(Operators, ApplyReadsThePackedSlots) {
  for (const OperatorDescriptor* op : operatorDescriptors()) {
    const Operator o = makeOperator(*op);
    glm::vec3 p(0.3f, -0.7f, 0.2f), q = p;
    float dr = 1.5f, dq = 1.5f;
    apply(o, p, dr);
    op->apply(op->pack(o.values), q, dq);
    EXPECT_EQ(p, q) << op->name;
    EXPECT_EQ(dr, dq) << op->name;
  }
}

TEST(Operators, MakeOperatorTakesValuesInOrderAndDefaultsTheRest) {
  const Operator sphere = makeOperator("sphere_fold", {0.3f});
  EXPECT_EQ(sphere.number("min_radius2"), 0.3f);
  EXPECT_EQ(sphere.number("fixed_radius2"), 1.0f);
  EXPECT_THROW(sphere.number("limit"), InternalError);
  EXPECT_THROW(makeOperator("box_fold", {1.0f, 2.0f}), InternalError);
}

TEST(Operators, PlaneFoldReflectsOnlyTheNegativeSide) {
  const Operator fold = makeOperator("plane_fold", {glm::normalize(glm::vec3(1, 1, 0))});
  glm::vec3 p(-1, 0, 2);
  float dr = 3;
  apply(fold, p, dr);
  expectNear(p, {0, 1, 2});  // (x, y) -> (-y, -x)
  EXPECT_EQ(dr, 3);
  glm::vec3 q(2, -1, 0);  // positive side: unchanged
  apply(fold, q, dr);
  expectNear(q, {2, -1, 0});
}

TEST(Operators, PlaneFoldWithADistanceReflectsThroughTheOffsetPlane) {
  // The plane z = 1/3 (the Menger sponge's): z -> 2/3 - z below it, unchanged above.
  const Operator fold = makeOperator("plane_fold", {glm::vec3(0, 0, 1), 1.0f / 3.0f});
  glm::vec3 p(0.5f, -2, 0);
  float dr = 2;
  apply(fold, p, dr);
  expectNear(p, {0.5f, -2, 2.0f / 3.0f});
  EXPECT_EQ(dr, 2);
  glm::vec3 q(1, 1, 0.5f);
  apply(fold, q, dr);
  expectNear(q, {1, 1, 0.5f});
  // A negative distance: the plane z = -1, so z = -3 -> 1.
  glm::vec3 r(0, 0, -3);
  apply(makeOperator("plane_fold", {glm::vec3(0, 0, 1), -1.0f}), r, dr);
  expectNear(r, {0, 0, 1});
}

TEST(Operators, TranslateAddsTheOffsetAndKeepsTheDerivative) {
  const Operator move = makeOperator("translate", {glm::vec3(2, -1, 0.5f)});
  glm::vec3 p(1, 1, 1);
  float dr = 5;
  apply(move, p, dr);
  EXPECT_EQ(p, glm::vec3(3, 0, 1.5f));
  EXPECT_EQ(dr, 5);
}

TEST(Operators, NormBoundsOfTheNewOperatorsHoldAtRandomPoints) {
  // |op(p)| >= |p| - shrink wherever |p| >= radius, dr unchanged: the bounding sphere's premise.
  const Operator ops[] = {makeOperator("translate", {glm::vec3(0.7f, -0.2f, 1.1f)}),
                          makeOperator("plane_fold", {glm::normalize(glm::vec3(1, 2, -1)), -0.6f}),
                          makeOperator("plane_fold", {glm::normalize(glm::vec3(1, 2, -1)), 0.6f})};
  EXPECT_FLOAT_EQ(ops[0].descriptor->bound(ops[0].values)->shrink, glm::length(glm::vec3(0.7f, -0.2f, 1.1f)));
  EXPECT_FLOAT_EQ(ops[1].descriptor->bound(ops[1].values)->shrink, 1.2f);
  EXPECT_FLOAT_EQ(ops[2].descriptor->bound(ops[2].values)->shrink, 0.0f);  // a positive distance never shrinks |p|
  for (const Operator& op : ops) {
    const NormBound bound = *op.descriptor->bound(op.values);
    float tightest = 1e30f;
    for (int i = 0; i < 20000; ++i) {
      const float a = float(i) * 0.618034f, b = float(i % 101) / 101.0f * 2 - 1, r = 0.01f + float(i % 13) * 0.4f;
      const glm::vec3 p = r * glm::vec3(std::cos(6.2831853f * a) * std::sqrt(1 - b * b),
                                        std::sin(6.2831853f * a) * std::sqrt(1 - b * b), b);
      if (glm::length(p) < bound.radius) continue;
      glm::vec3 q = p;
      float dr = 1;
      apply(op, q, dr);
      EXPECT_EQ(dr, 1);
      tightest = std::min(tightest, glm::length(q) - (glm::length(p) - bound.shrink));
    }
    EXPECT_GE(tightest, -1e-5f) << op.name();
    EXPECT_LT(tightest, 0.05f) << op.name() << ": the bound is far from tight";
  }
}

TEST(Operators, RotationIsCounterClockwiseAboutTheAxis) {
  glm::vec3 p(1, 0, 0);
  float dr = 1;
  apply(makeOperator("rotation", {glm::vec3(0, 0, 1), 90.0f}), p, dr);
  expectNear(p, {0, 1, 0});
  glm::vec3 q(0, 1, 0);
  apply(makeOperator("rotation", {glm::vec3(1, 0, 0), 90.0f}), q, dr);  // +y -> +z about +x
  expectNear(q, {0, 0, 1});
  glm::vec3 r(1, 2, 3);
  apply(makeOperator("rotation", {glm::normalize(glm::vec3(1, 1, 1)), 120.0f}), r, dr);  // cycles the axes
  expectNear(r, {3, 1, 2}, 1e-5f);
}

TEST(Operators, BoxFoldMirrorsAtTheLimit) {
  glm::vec3 p(1.5f, -0.5f, -3.0f);
  float dr = 1;
  apply(makeOperator("box_fold", {1.0f}), p, dr);
  expectNear(p, {0.5f, -0.5f, 1.0f});
}

TEST(Operators, SphereFoldScalesPointAndDerivative) {
  const Operator fold = makeOperator("sphere_fold", {0.25f, 1.0f});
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
  const Operator rotation = makeOperator("rotation", {glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f)), 37.0f});
  const PackedOperator slots = pack(rotation);
  const glm::mat3 m{glm::vec3(slots[0]), glm::vec3(slots[1]), glm::vec3(slots[2])};
  glm::vec3 p(0.4f, 1.1f, -0.7f);
  float dr = 1;
  const glm::vec3 viaMatrix = m * p;
  apply(rotation, p, dr);
  expectNear(viaMatrix, p);
}

TEST(Operators, PackedParametersFollowTheGlslLayout) {
  EXPECT_EQ(pack(makeOperator("plane_fold", {glm::vec3(0, 1, 0)}))[0], glm::vec4(0, 1, 0, 0));
  EXPECT_EQ(pack(makeOperator("box_fold", {1.5f}))[0], glm::vec4(1.5f, 0, 0, 0));
  EXPECT_EQ(pack(makeOperator("sphere_fold", {0.25f, 1.0f}))[0], glm::vec4(0.25f, 1.0f, 4.0f, 0));
}

// docs/timeline-format.md's operator table is the one the descriptors make: a new or changed
// operator cannot leave the documentation behind.
TEST(Operators, DocumentationTableIsTheDescriptors) {
  EXPECT_TRUE(
      testing::docsHoldTable("timeline-format.md", operatorTableMarkdown(), "fractal::operatorTableMarkdown()"));
}

}  // namespace fracaleido::fractal
