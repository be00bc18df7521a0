#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// AO blur pass: one axis of a separable cross-bilateral filter over the HBAO image
// (after HBAO+'s CrossBilateralWeight). Each tap r pixels away weighs
//   w = exp2(-r^2 falloff - (sharpness * dz)^2 - (sharpness * dn)^2),  falloff = 1 / (2 sigma^2), sigma = (R + 1) / 2
// with dz the depth difference relative to the centre's depth (scale-free: fractal scenes
// come at every scale) and dn = (1 - dot(n, n_tap)) / 2 the normal difference: a fractal
// surface is discontinuous almost everywhere, and depth alone lets AO bleed across creases
// whose two sides meet at the same depth (depth alone made the blurred AO agree less with the
// DE-based reference than no blur at all: docs/performance.md, "Figures behind the code"). Background taps are skipped.
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

//@include "frame_blocks.glsl"
//@inject BINDINGS
layout(push_constant) uniform BlurBlock { BlurPush push; };

//@include "gbuffer.glsl"
//@include "hit_list.glsl"

void main() {
  // Over the hit list (push.axis.z 1; the march wrote the misses' texels) or the tile.
  ivec2 pixel;
  if (!passPixel(push.axis.z != 0, push.tile, pixel)) return;

  vec4 centre = imageLoad(aoIn, pixel);
  if (isinf(centre.y)) {
    imageStore(aoOut, pixel, centre);
    return;
  }
  vec3 n = octDecode(centre.zw);
  int radius = min(u.aoCounts.z, FRAC_MAX_BLUR_RADIUS);
  float sigma = 0.5 * (float(radius) + 1.0);
  float falloff = 1.0 / (2.0 * sigma * sigma);
  float sharpness = perPixel.ao.w;
  ivec2 size = u.sizes.xy;

  float sum = centre.x, weights = 1.0;
  for (int r = 1; r <= radius; ++r) {
    for (int side = -1; side <= 1; side += 2) {
      ivec2 q = pixel + side * r * push.axis.xy;
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      vec4 tap = imageLoad(aoIn, q);
      if (isinf(tap.y)) continue;
      float dz = sharpness * (tap.y - centre.y) / centre.y;
      float dn = sharpness * 0.5 * (1.0 - dot(n, octDecode(tap.zw)));
      float w = exp2(-float(r * r) * falloff - dz * dz - dn * dn);
      sum += w * tap.x;
      weights += w;
    }
  }
  imageStore(aoOut, pixel, vec4(sum / weights, centre.yzw));
}
