// plane_fold: reflects p through the plane through the origin with unit normal n when p is on
// its negative side. GPU twin: shaders/fractal/plane_fold.glsl.
#include <algorithm>

#include <glm/geometric.hpp>

#include "fractal/operator.h"

namespace fracaleido::fractal::operators {
namespace {

constexpr ParamSpec kParams[] = {
    {.key = "normal",
     .kind = ParamKind::Direction,
     .required = true,
     .defaultValue = {0, 0, 1},
     .meaning = "Reflects p through the plane through the origin with this normal when p is on its negative "
                "side: `t = dot(p,n); if (t < 0) p -= 2 t n`."},
};

PackedOperator pack(const OperatorValues& v) { return {glm::vec4(v[0], 0), glm::vec4(0), glm::vec4(0)}; }

void apply(const PackedOperator& d, glm::vec3& p, float& /*dr*/) {
  // Reflects where dot(p, n) < 0; elsewhere it subtracts a zero, as the shader writes it.
  const glm::vec3 n(d[0]);
  p -= 2.0f * std::min(glm::dot(p, n), 0.0f) * n;
}

// A reflection through a plane through the origin keeps |p|.
std::optional<NormBound> bound(const OperatorValues&) { return NormBound{}; }

}  // namespace

// t = dot(p, n) (5); p -= 2*min(t, 0)*n (1 + 3 + 3).
extern const OperatorDescriptor kPlaneFold{
    .name = "plane_fold", .params = kParams, .pack = pack, .apply = apply, .bound = bound, .flops = {12, 12}};

}  // namespace fracaleido::fractal::operators
