// The march's hits of one anti-aliasing sample, for the passes that only hits need: what the
// march would otherwise do at a hit (the normal's six DE taps, the trap values, the DE-based
// AO), HBAO and its blur ran for every SIMD row on lavapipe, hit or not: its compiler (gallivm)
// executes both sides of every `if` under a lane mask and never branches around a block whose
// lanes are all off (only loops end early, once all their lanes are done). Dispatched over the
// list, every lane has a hit.
//
// header[FRAC_HIT_LIST_GROUPS + 0..2]: the surface pass's workgroup counts for the tile being
//               marched (vkCmdDispatchIndirect): x grows by one for every FRAC_SURFACE_WORKGROUP *
//               FRAC_SURFACE_HITS hits of the tile, y and z stay 1;
// header[FRAC_HIT_LIST_COUNT]: the number of hits; header[FRAC_HIT_LIST_TILE_START]: the first of
//               them that the tile being marched made (the host sets it before each tile);
//               header[5..7] unused;
// pixels[i]:    hit i's pixel, x | y << 16.
// The host starts each sample at {0, 1, 1, 0, 0} (render/frame_renderer.cpp). Where a frame has
// more pixels than one storage buffer holds, the list is of one tile at a time, and HBAO and
// its blur run over the whole frame (render::hitListCovers).
//@include "packed_pixel.glsl"
layout(std430, set = 0, binding = FRAC_HIT_LIST_BINDING) restrict buffer HitList {
  uint header[FRAC_HIT_LIST_HEADER];
  uint pixels[];
} hitList;

// The pixel of a pass dispatched over the whole list (workgroups of 64 in rows of workgroups;
// see render::hitGroupsFor): false past its end.
bool listedHit(out ivec2 pixel) {
  uint index = (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * uint(FRAC_LIST_WORKGROUP) +
               gl_LocalInvocationIndex;
  uint count = hitList.header[FRAC_HIT_LIST_COUNT];
  pixel = unpackPixel(hitList.pixels[min(index, max(count, 1u) - 1u)]);
  return index < count;
}

// This invocation's pixel in a pass that runs over the listed hits (`overList`) or over every
// pixel of `tile` (xy first pixel, zw size; 2D dispatch): false where it has none.
bool passPixel(bool overList, ivec4 tile, out ivec2 pixel) {
  if (overList) return listedHit(pixel);
  pixel = tile.xy + ivec2(gl_GlobalInvocationID.xy);
  return inTile(pixel, tile);
}
