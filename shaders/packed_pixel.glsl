// A pixel (or block) position in one uint, x | y << 16, as the hit list and the block list keep
// them. Guarded: both lists include it, and a pass may include both.
#ifndef FRAC_PACKED_PIXEL
#define FRAC_PACKED_PIXEL
uint packPixel(ivec2 pixel) { return uint(pixel.x) | (uint(pixel.y) << 16u); }
ivec2 unpackPixel(uint packed) { return ivec2(int(packed & 0xffffu), int(packed >> 16u)); }

// Whether `pixel` lies in `tile` (xy its first pixel, zw its size).
bool inTile(ivec2 pixel, ivec4 tile) {
  ivec2 local = pixel - tile.xy;
  return all(greaterThanEqual(local, ivec2(0))) && all(lessThan(local, tile.zw));
}
#endif
