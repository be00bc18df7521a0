#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Diagnostic kernel: the GLSL functions of distance.glsl, ambient_occlusion_de.glsl and
// palette.glsl at given inputs, so tests can hold the GPU against their CPU twins
// (engine/fractal). Per point, in: position (xyz; w: a palette argument t) and a unit normal
// (xyz; w: the DE slope there); out: three vec4s
//   [0] x DE, yzw orbit-trap weights;  [1] x/y/z origin/plane/point trap, w DE-based AO;
//   [2] rgb paletteColor(t), w 0.
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_LIST_WORKGROUP) in;

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms u; };
layout(std430, set = 0, binding = 1) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform TileBlock { TilePush push; };  // tile.x: number of points

//@include "distance.glsl"
//@include "ambient_occlusion_de.glsl"
//@include "palette.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= uint(push.tile.x)) return;
  vec4 position = inputs[2 * index];
  vec4 normal = inputs[2 * index + 1];
  vec3 p = position.xyz;
  vec3 traps;
  float distance = distanceEstimateTrapped(p, traps);
  float ao = deAmbientOcclusion(p, normal.xyz, normal.w, u.ao.x, u.aoCounts.y, u.ao.y);
  results[3 * index] = vec4(distance, orbitTrapWeights(p));
  results[3 * index + 1] = vec4(traps, ao);
  vec3 palette = paletteColor(u.paletteA.xyz, u.paletteB.xyz, u.paletteC.xyz, u.paletteD.xyz, position.w);
  results[3 * index + 2] = vec4(palette, 0.0);
}
