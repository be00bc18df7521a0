// rotation: p = R p, R turning by `angle` degrees counter-clockwise about the unit axis
// (right-hand rule). GPU twin: shaders/fractal/rotation.glsl.
#include "fractal/operator.h"

namespace fracaleido::fractal::operators {
namespace {

constexpr ParamSpec kParams[] = {
    {.key = "axis",
     .kind = ParamKind::Direction,
     .required = true,
     .defaultValue = {0, 0, 1},
     .meaning = "Axis of the rotation."},
    {.key = "angle",
     .kind = ParamKind::Angle,
     .required = true,
     .defaultValue = {0, 0, 0},
     .meaning = "Counter-clockwise about the axis (right-hand rule): 90 about +z maps +x to +y."},
};

// The matrix's columns, built once per frame on the CPU.
PackedOperator pack(const OperatorValues& v) {
  const glm::mat3 m = rotationMatrix(v[0], v[1].x);
  return {glm::vec4(m[0], 0), glm::vec4(m[1], 0), glm::vec4(m[2], 0)};
}

void apply(const PackedOperator& d, glm::vec3& p, float& /*dr*/) {
  // The products in the shader's order (it forbids fusing them with `precise`).
  p = glm::vec3(d[0]) * p.x + glm::vec3(d[1]) * p.y + glm::vec3(d[2]) * p.z;
}

// A rotation keeps |p|.
std::optional<NormBound> bound(const OperatorValues&) { return NormBound{}; }

}  // namespace

// d0*p.x + d1*p.y + d2*p.z: 3 vector-by-scalar products (9), 2 vector sums (6).
extern const OperatorDescriptor kRotation{
    .name = "rotation", .params = kParams, .pack = pack, .apply = apply, .bound = bound, .flops = {15, 15}};

}  // namespace fracaleido::fractal::operators
