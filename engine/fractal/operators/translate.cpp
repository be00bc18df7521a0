// translate: p += offset (the classic "z += 2" steps of the Menger sponge and the Sierpinski
// tetrahedron, between folds). GPU twin: shaders/fractal/translate.glsl.
#include <glm/geometric.hpp>

#include "fractal/operator.h"

namespace fracaleido::fractal::operators {
namespace {

constexpr ParamSpec kParams[] = {
    {.key = "offset",
     .kind = ParamKind::Vector,
     .required = true,
     .defaultValue = {0, 0, 0},
     .meaning = "Added to p: `p += offset`."},
};

PackedOperator pack(const OperatorValues& v) { return {glm::vec4(v[0], 0), glm::vec4(0), glm::vec4(0)}; }

void apply(const PackedOperator& d, glm::vec3& p, float& /*dr*/) { p += glm::vec3(d[0]); }

// |p + o| >= |p| - |o| everywhere (the triangle inequality); dr unchanged.
std::optional<NormBound> bound(const OperatorValues& v) { return NormBound{glm::length(v[0]), 0.0f}; }

}  // namespace

// p += offset (3).
extern const OperatorDescriptor kTranslate{
    .name = "translate", .params = kParams, .pack = pack, .apply = apply, .bound = bound, .flops = {3, 3}};

}  // namespace fracaleido::fractal::operators
