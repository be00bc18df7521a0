#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Diagnostic kernel: the distance estimate and orbit-trap weights at given points, so tests
// can hold the GPU against the CPU reference (engine/fractal).
//@include "shared/frame_abi.h"
layout(local_size_x = 64) in;

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms u; };
layout(std430, set = 0, binding = 1) readonly buffer Points { vec4 points[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform TileBlock { TilePush push; };  // tile.x: number of points

//@include "distance.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= uint(push.tile.x)) return;
  vec3 p = points[index].xyz;
  results[index] = vec4(distanceEstimate(p), orbitTrapWeights(p));
}
