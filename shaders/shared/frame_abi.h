// The one definition of the data C++ hands the compute shaders. Included by engine/render
// (C++, with static_asserts on the layout) and by the shaders (GLSL, std140 uniform block).
// Every member is a 16-byte vector so std140 and C++ agree without padding rules.
#ifndef FRACALEIDO_FRAME_ABI_H
#define FRACALEIDO_FRAME_ABI_H

#define FRAC_MAX_OPERATORS 32
#define FRAC_OPERATOR_SLOTS 3  // vec4s per operator; must equal fractal::kOperatorSlots
#define FRAC_WORKGROUP_SIZE 8  // 8x8 workgroups measured best on lavapipe (stack.md section 3)

#ifdef __cplusplus
#include <cstdint>
#include <glm/vec4.hpp>
namespace fracaleido::abi {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
#endif

struct FrameUniforms {
  vec4 cameraPosition;  // xyz: world position; w: unused
  vec4 cameraForward;   // xyz: unit view axis; w: tan(fov/2)
  vec4 cameraRight;     // xyz: unit right; w: aspect (width / height)
  vec4 cameraUp;        // xyz: unit up (orthogonal); w: unused
  vec4 march;           // x: cone factor (pixel_angle / detail); y: max distance; zw: unused
  ivec4 sizes;          // x: width; y: height; z: max steps; w: iterations
  vec4 fractal;         // xyz: offset; w: scale
  ivec4 flags;          // x: 1 if offset is the position; y: coloring mode (0 solid, 1 orbit trap); zw: unused
  vec4 lightDirection;  // xyz: unit direction the light travels; w: intensity
  vec4 lightColor;      // rgb: linear colour; w: unused
  vec4 shading;         // x: ambient; y: diffuse; z: specular; w: shininess
  vec4 albedo;          // rgb: linear solid colour; w: unused
  vec4 trapColors[3];   // rgb: linear orbit-trap colours c1, c2, c3
  vec4 operatorData[FRAC_MAX_OPERATORS * FRAC_OPERATOR_SLOTS];
};

// Push constants of the tiled passes: which part of the image this dispatch covers.
struct TilePush {
  ivec4 tile;  // xy: first pixel of the tile; zw: tile size in pixels
};

#ifdef __cplusplus
static_assert(sizeof(FrameUniforms) == 16 * (15 + FRAC_MAX_OPERATORS * FRAC_OPERATOR_SLOTS));
static_assert(sizeof(TilePush) == 16);
}  // namespace fracaleido::abi
#endif

#endif  // FRACALEIDO_FRAME_ABI_H
