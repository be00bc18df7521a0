#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// The distance estimate for mesh export (engine/export): at every corner of voxel blocks, or at
// given points. push.tile.x: how many results; push.tile.y: corners per block side, each input
// a block (xyz its first corner, w the voxel size) whose side^3 corners are written x fastest;
// 0: each input is a point (xyz).
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_LIST_WORKGROUP) in;

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms u; };
layout(std430, set = 0, binding = 1) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform TileBlock { TilePush push; };

//@include "distance.glsl"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= uint(push.tile.x)) return;
  uint side = uint(push.tile.y);
  vec3 p;
  if (side == 0u) {
    p = inputs[index].xyz;
  } else {
    uint perBlock = side * side * side;
    uint corner = index % perBlock;
    vec4 block = inputs[index / perBlock];
    p = block.xyz + vec3(uvec3(corner % side, (corner / side) % side, corner / (side * side))) * block.w;
  }
  results[index] = distanceEstimate(p);
}
