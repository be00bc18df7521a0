// The march's hits of one tile, for the surface pass (surface.comp). What the march would
// otherwise do at a hit, the normal's six DE taps, the trap values and the DE-based AO, ran
// for every SIMD row on lavapipe, hit or not: its compiler (gallivm) executes both sides of
// every `if` under a lane mask and never branches around a block whose lanes are all off
// (only loops end early, once all their lanes are done). So the march lists its hits and the
// surface pass, dispatched indirectly over the list, gives every lane a hit.
//
// header[0..2]: the surface pass's workgroup counts (vkCmdDispatchIndirect), x grown by one
//               for every FRAC_SURFACE_WORKGROUP * FRAC_SURFACE_HITS hits (y, z stay 1);
// header[3]:    the number of hits; pixels[i]: hit i's pixel, x | y << 16.
// The host resets it to {0, 1, 1, 0} before each tile (render/frame_renderer.cpp).
layout(std430, set = 0, binding = FRAC_HIT_LIST_BINDING) restrict buffer HitList {
  uint header[FRAC_HIT_LIST_HEADER];
  uint pixels[];
} hitList;

uint packPixel(ivec2 pixel) { return uint(pixel.x) | (uint(pixel.y) << 16u); }
ivec2 unpackPixel(uint packed) { return ivec2(int(packed & 0xffffu), int(packed >> 16u)); }
