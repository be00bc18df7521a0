// plane_fold: reflects p through the plane dot(p, n) = distance when p is on its negative side.
// GPU twin: shaders/fractal/plane_fold.glsl.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "fractal/operator.h"

namespace fracaleido::fractal::operators {
namespace {

constexpr ParamSpec kParams[] = {
    {.key = "normal",
     .kind = ParamKind::Direction,
     .required = true,
     .defaultValue = {0, 0, 1},
     .meaning = "Reflects p through the plane `dot(p,n) = distance` with this normal when p is on its negative "
                "side: `t = dot(p,n) - distance; if (t < 0) p -= 2 t n`."},
    {.key = "distance",
     .kind = ParamKind::Number,
     .required = false,
     .defaultValue = {0, 0, 0},
     .meaning = "The plane's signed distance from the origin along the normal; 0 folds through the origin.",
     .packedAt = 3,
     .foldedFlops = 1},
};

PackedOperator pack(const OperatorValues& v) { return {glm::vec4(v[0], v[1].x), glm::vec4(0), glm::vec4(0)}; }

void apply(const PackedOperator& d, glm::vec3& p, float& /*dr*/) {
  // Reflects where dot(p, n) < distance; elsewhere it subtracts a zero, as the shader writes it.
  const glm::vec3 n(d[0]);
  p -= 2.0f * std::min(glm::dot(p, n) - d[0].w, 0.0f) * n;
}

// The fold is p -> R(p - d n) + d n with R the reflection through the parallel plane through
// the origin, which keeps the norm: |p'| >= |p - d n| - |d| >= |p| - 2|d|. For d >= 0 the norm
// never shrinks: |p'|^2 = |p|^2 - 4 t d with t = dot(p, n) - d < 0 where it folds.
std::optional<NormBound> bound(const OperatorValues& v) {
  const float distance = v[1].x;
  return NormBound{distance < 0.0f ? 2.0f * std::abs(distance) : 0.0f, 0.0f};
}

}  // namespace

// t = dot(p, n) - distance (5 + 1); p -= 2*min(t, 0)*n (1 + 3 + 3).
extern const OperatorDescriptor kPlaneFold{
    .name = "plane_fold", .params = kParams, .pack = pack, .apply = apply, .bound = bound, .flops = {13, 13}};

}  // namespace fracaleido::fractal::operators
