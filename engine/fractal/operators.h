#pragma once
// The KIFS operators of the seed, each defined once here (CPU reference, GLM) and once in
// shaders/fractal/<name>.glsl (GPU); tests/fractal and tests/gpu check the two agree.
// Semantics: ../shared/design.md, "Semantics that come from the seed".
#include <array>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace fracaleido::fractal {

enum class OperatorKind { PlaneFold, Rotation, BoxFold, SphereFold };

inline constexpr std::array<std::string_view, 4> kOperatorNames = {"plane_fold", "rotation", "box_fold",
                                                                   "sphere_fold"};

// "plane_fold", ... : the timeline key and the GLSL function / file name.
std::string_view operatorName(OperatorKind kind);
std::optional<OperatorKind> operatorFromName(std::string_view name);

// Reflect through the plane with unit normal `normal` when p is on its negative side.
struct PlaneFold {
  glm::vec3 normal{0, 0, 1};  // unit length (normalised on load)
};
// p = R p, R turning by angleDegrees counter-clockwise about the unit axis (right-hand rule).
struct Rotation {
  glm::vec3 axis{0, 0, 1};  // unit length
  float angleDegrees = 0;
};
// p = clamp(p, -limit, limit) * 2 - p
struct BoxFold {
  float limit = 1;
};
// Mandelbox sphere fold with SQUARED radii (the seed's GUI: "Minimal Radius Squared").
struct SphereFold {
  float minRadius2 = 0.25f;    // 0 < minRadius2 <= fixedRadius2
  float fixedRadius2 = 1.0f;
};

using Operator = std::variant<PlaneFold, Rotation, BoxFold, SphereFold>;

OperatorKind kindOf(const Operator& op);

// Rotation matrix for Rotation: 90 degrees about +z maps +x to +y.
glm::mat3 rotationMatrix(glm::vec3 unitAxis, float angleDegrees);

// Each operator's parameters as the GPU sees them: kOperatorSlots vec4s per operator, in the
// layout its GLSL function reads (see shaders/fractal/*.glsl).
inline constexpr int kOperatorSlots = 3;
using PackedOperator = std::array<glm::vec4, kOperatorSlots>;
PackedOperator pack(const Operator& op);

// CPU reference of each operator: transforms p and the running derivative dr in place.
void apply(const PlaneFold& op, glm::vec3& p, float& dr);
void apply(const Rotation& op, glm::vec3& p, float& dr);
void apply(const BoxFold& op, glm::vec3& p, float& dr);
void apply(const SphereFold& op, glm::vec3& p, float& dr);
void apply(const Operator& op, glm::vec3& p, float& dr);

}  // namespace fracaleido::fractal
