// box_fold: p = clamp(p, -limit, limit) * 2 - p. GPU twin: shaders/fractal/box_fold.glsl.
#include <cmath>

#include <glm/common.hpp>

#include "fractal/operator.h"

namespace fracaleido::fractal::operators {
namespace {

constexpr ParamSpec kParams[] = {
    {.key = "limit",
     .kind = ParamKind::Number,
     .required = false,
     .defaultValue = {1, 0, 0},
     .range = {NumberRange::Kind::Greater, 0, 0},
     .meaning = "`p = clamp(p, -limit, limit) * 2 - p`."},
};

PackedOperator pack(const OperatorValues& v) { return {glm::vec4(v[0].x, 0, 0, 0), glm::vec4(0), glm::vec4(0)}; }

void apply(const PackedOperator& d, glm::vec3& p, float& /*dr*/) {
  const float limit = d[0].x;
  p = glm::clamp(p, glm::vec3(-limit), glm::vec3(limit)) * 2.0f - p;
}

// Each component moves by at most 2 limit: |op(p)| >= |p| - 2 limit sqrt(3).
std::optional<NormBound> bound(const OperatorValues& v) {
  return NormBound{.shrink = 2.0f * std::abs(v[0].x) * std::sqrt(3.0f), .radius = 0};
}

}  // namespace

// clamp (0); * 2 (3); - p (3).
extern const OperatorDescriptor kBoxFold{
    .name = "box_fold", .params = kParams, .pack = pack, .apply = apply, .bound = bound, .flops = {6, 6}};

}  // namespace fracaleido::fractal::operators
