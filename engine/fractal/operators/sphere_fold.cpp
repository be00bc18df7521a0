// sphere_fold: the Mandelbox sphere fold with SQUARED radii (the seed's GUI: "Minimal Radius
// Squared"). GPU twin: shaders/fractal/sphere_fold.glsl.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "fractal/operator.h"

namespace fracaleido::fractal::operators {
namespace {

constexpr ParamSpec kParams[] = {
    {.key = "min_radius2",
     .kind = ParamKind::Number,
     .required = false,
     .defaultValue = {0.25f, 0, 0},
     .range = {NumberRange::Kind::Greater, 0, 0},
     .atMost = "fixed_radius2",
     .meaning = "The **squared** inner radius (the seed's \"Minimal Radius Squared\"; Mandelbulber states radii "
                "unsquared)."},
    {.key = "fixed_radius2",
     .kind = ParamKind::Number,
     .required = false,
     .defaultValue = {1.0f, 0, 0},
     .range = {NumberRange::Kind::Greater, 0, 0},
     .meaning = "The **squared** fixed radius. Inside `min_radius2` p scales by fixed/min; between the two it is "
                "inverted (`p *= fixed_radius2 / r²`)."},
};

// d0.x = min_radius2, d0.y = fixed_radius2, d0.z = their ratio fixed/min.
PackedOperator pack(const OperatorValues& v) {
  return {glm::vec4(v[0].x, v[1].x, v[1].x / v[0].x, 0), glm::vec4(0), glm::vec4(0)};
}

void apply(const PackedOperator& d, glm::vec3& p, float& dr) {
  // fixed/min inside the inner sphere, fixed/r2 between the spheres, 1 outside: the seed's
  // three cases as one clamp, as the shader writes it.
  const float k = std::clamp(d[0].y / glm::dot(p, p), 1.0f, d[0].z);
  p *= k;
  dr *= k;
}

// The identity (k = 1) outside sqrt(fixed_radius2).
std::optional<NormBound> bound(const OperatorValues& v) { return NormBound{.shrink = 0, .radius = std::sqrt(v[1].x)}; }

}  // namespace

// r2 = dot(p, p) (5); k = clamp(fixed / r2, ...) (1); p *= k (3); dr *= k (1).
extern const OperatorDescriptor kSphereFold{
    .name = "sphere_fold", .params = kParams, .pack = pack, .apply = apply, .bound = bound, .flops = {10, 10}};

}  // namespace fracaleido::fractal::operators
