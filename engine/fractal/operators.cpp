#include "fractal/operators.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace fracaleido::fractal {

std::string_view operatorName(OperatorKind kind) { return kOperatorNames[static_cast<size_t>(kind)]; }

std::optional<OperatorKind> operatorFromName(std::string_view name) {
  for (size_t i = 0; i < kOperatorNames.size(); ++i)
    if (kOperatorNames[i] == name) return static_cast<OperatorKind>(i);
  return std::nullopt;
}

OperatorKind kindOf(const Operator& op) { return static_cast<OperatorKind>(op.index()); }

glm::mat3 rotationMatrix(glm::vec3 a, float angleDegrees) {
  // Rodrigues' formula, written out so the convention is visible: R = cI + s[a]x + (1-c) a a^T.
  const float angle = angleDegrees * glm::pi<float>() / 180.0f;
  const float c = std::cos(angle), s = std::sin(angle), k = 1.0f - c;
  // glm is column-major: m[column][row].
  glm::mat3 m;
  m[0] = {c + k * a.x * a.x, k * a.x * a.y + s * a.z, k * a.x * a.z - s * a.y};
  m[1] = {k * a.x * a.y - s * a.z, c + k * a.y * a.y, k * a.y * a.z + s * a.x};
  m[2] = {k * a.x * a.z + s * a.y, k * a.y * a.z - s * a.x, c + k * a.z * a.z};
  return m;
}

PackedOperator pack(const Operator& op) {
  PackedOperator slots{};
  std::visit(
      [&](const auto& o) {
        using T = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<T, PlaneFold>) {
          slots[0] = glm::vec4(o.normal, 0);
        } else if constexpr (std::is_same_v<T, Rotation>) {
          const glm::mat3 m = rotationMatrix(o.axis, o.angleDegrees);
          for (int c = 0; c < 3; ++c) slots[static_cast<size_t>(c)] = glm::vec4(m[c], 0);  // columns
        } else if constexpr (std::is_same_v<T, BoxFold>) {
          slots[0] = glm::vec4(o.limit, 0, 0, 0);
        } else {
          slots[0] = glm::vec4(o.minRadius2, o.fixedRadius2, o.fixedRadius2 / o.minRadius2, 0);
        }
      },
      op);
  return slots;
}

void apply(const PlaneFold& op, glm::vec3& p, float& /*dr*/) {
  // Reflects where dot(p, n) < 0; elsewhere it subtracts a zero: as the shader writes it
  // (shaders/fractal/plane_fold.glsl).
  p -= 2.0f * std::min(glm::dot(p, op.normal), 0.0f) * op.normal;
}

void apply(const Rotation& op, glm::vec3& p, float& /*dr*/) { p = rotationMatrix(op.axis, op.angleDegrees) * p; }

void apply(const BoxFold& op, glm::vec3& p, float& /*dr*/) {
  p = glm::clamp(p, glm::vec3(-op.limit), glm::vec3(op.limit)) * 2.0f - p;
}

void apply(const SphereFold& op, glm::vec3& p, float& dr) {
  // fixed/min inside the inner sphere, fixed/r2 between the spheres, 1 outside: as the shader
  // writes it (shaders/fractal/sphere_fold.glsl), the same k as the three cases.
  const float k = std::clamp(op.fixedRadius2 / glm::dot(p, p), 1.0f, op.fixedRadius2 / op.minRadius2);
  p *= k;
  dr *= k;
}

void apply(const Operator& op, glm::vec3& p, float& dr) {
  std::visit([&](const auto& o) { apply(o, p, dr); }, op);
}

}  // namespace fracaleido::fractal
