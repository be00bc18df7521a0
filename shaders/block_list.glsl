// The cone's blocks of one tile that the march has to march (march_cone.comp appends them,
// march.comp runs over them): a block drops out when none of its pixels would take a step of
// its own, every ray already done where it starts (it misses the bounding sphere, or its cone
// took it to the far side or used up its steps); those pixels read as a miss with no steps (their
// gSurface texels lack the sample's stamp: gbuffer.glsl), and with AOVs the cone pass writes
// the steps share of those whose ray entered the sphere. Why a list: lavapipe's compiler (gallivm) runs every SIMD row of the march
// through the whole loop body at least once, the DE included, even when all its lanes are done
// at the start (hit_list.glsl says more), so a frame of sky still cost a march. Over the list, a row is all sky only where its block's rays all end at once.
//
// header[FRAC_BLOCK_LIST_GROUPS + 0..2]: the march's workgroup counts (vkCmdDispatchIndirect):
//               x grows by one for every FRAC_MARCH_GROUP_BLOCKS blocks, y and z stay 1;
// header[FRAC_BLOCK_LIST_COUNT]: the number of blocks;
// header[FRAC_RAY_LIST_GROUPS(k) + 0..2], header[FRAC_RAY_LIST_COUNT(k)]: the same for list k
//               of the rays that a march in parts leaves going (march.comp: the first part
//               fills list 0, rest part k reads list k and fills list k + 1), x growing by one
//               for every FRAC_MARCH_GROUP_RAYS rays;
// blocks[i]:    block i, in blocks of the frame, x | y << 16.
// The host starts each tile with every count 0 and every y and z 1 (render/frame_renderer.cpp).
//@include "packed_pixel.glsl"
layout(std430, set = 0, binding = FRAC_BLOCK_LIST_BINDING) restrict buffer BlockList {
  uint header[FRAC_BLOCK_LIST_HEADER];
  uint blocks[];
} blockList;

// How many of the list slots [first, first + count) begin a workgroup of `perGroup` slots: by
// that many the workgroup count of the pass over the list grows (the block list's, the lists
// of rays going on, the hit list's).
uint groupsBegun(uint first, uint count, uint perGroup) {
  return (first + count + perGroup - 1u) / perGroup - (first + perGroup - 1u) / perGroup;
}
