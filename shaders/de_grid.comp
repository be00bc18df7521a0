#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// The distance estimate for mesh export (engine/export): at every corner of voxel blocks, or at
// given points. push.tile.x: how many results; push.tile.y: corners per block side (0: each
// input is a point, xyz). With blocks, inputs[0] is the lattice (xyz its origin, w the voxel
// size) and each input after it a block (xyz its integer coordinates, in blocks of side - 1
// voxels), whose side^3 corners are written x fastest. A corner's position comes from its
// lattice index alone, so a corner that two blocks share is the same point, bit for bit.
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
    ivec3 block = ivec3(inputs[1u + index / perBlock].xyz);
    ivec3 lattice = block * int(side - 1u) + ivec3(uvec3(corner % side, (corner / side) % side, corner / (side * side)));
    p = inputs[0].xyz + vec3(lattice) * inputs[0].w;
  }
  results[index] = distanceEstimate(p);
}
