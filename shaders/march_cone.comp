#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Cone pass, before each march tile: one cone per block of FRAC_CONE_BLOCK x FRAC_CONE_BLOCK
// pixels (cone marching: one coarse ray whose cone holds all of the block's rays) marches the
// stretch of ray that the block's pixels share, and writes where they may start (coneImage:
// x the distance t, y the cone's DE evaluations). Most pixels of a KIFS frame pass close to a
// thin fractal and miss it; without this pass each of them took the same long steps through
// empty space as its 15 neighbours (devils-axis 1280x720: DE evaluations 7.2 M -> 2.6 M).
//
// Why no pixel would have stopped before the hand-over: a pixel's ray at distance t lies
// within t * k of the cone's axis at the same t (k: the largest chord between the axis and the
// block's rays). With d_i the DE at the axis point c(t_i) and the DE 1-Lipschitz, as sphere
// tracing already assumes, the DE at the pixel's point p(t) is at least d_i - |p(t) - c(t_i)|
// >= d_i - t k - (t - t_i). The pixel march stops where its DE falls below t * cone (the pixel
// cone, march.x); so no pixel stops before t_{i+1} = (d_i + t_i) / (1 + k + cone), where the
// cone steps to. It hands over when that step gets short next to the DE (near a surface),
// when it leaves the bounding sphere, or at max_distance. From there the pixels' samples lie
// elsewhere along their rays than when they marched from the sphere, so a hit lands elsewhere
// within its hit threshold, as with over-relaxation (docs/shading.md has the tolerance).
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

//@include "frame_blocks.glsl"
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D coneImage;
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "distance.glsl"
//@include "camera.glsl"

// The hand-over: when the cone's next step would be less than this share of its DE. Near a
// surface the cone's steps shrink towards nothing while each pixel's own step stays its whole
// DE. Measured on devils-axis and moonflake at 1280x720: 0.3, 0.5 and 0.65 within 5 % of each
// other, 0.5 the fastest; 4x4 blocks as fast as 8x8 and faster than 2x2.
const float kHandOver = 0.5;

void main() {
  // The blocks this tile's pixels fall in (the blocks are the frame's; a block a tile edge
  // cuts is marched by both tiles, alike).
  ivec2 firstBlock = push.tile.xy / FRAC_CONE_BLOCK;
  ivec2 lastBlock = (push.tile.xy + push.tile.zw - 1) / FRAC_CONE_BLOCK;
  ivec2 block = firstBlock + ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThan(block, lastBlock))) return;

  // The block's rays pass through pixel + jitter for its pixels: a square of side BLOCK - 1.
  vec2 first = vec2(block * FRAC_CONE_BLOCK) + push.jitter.xy;
  vec2 last = first + vec2(FRAC_CONE_BLOCK - 1);
  vec3 axis = primaryRay(0.5 * (first + last));
  float k = 0.0;  // the widest chord: the largest angle to a point of a convex region is at a corner
  k = max(k, distance(axis, primaryRay(first)));
  k = max(k, distance(axis, primaryRay(last)));
  k = max(k, distance(axis, primaryRay(vec2(first.x, last.y))));
  k = max(k, distance(axis, primaryRay(vec2(last.x, first.y))));
  k *= 1.001;  // rounding of the directions
  float spread = k + perPixel.march.x;

  // Where a pixel of the block can be inside the bounding sphere: a pixel's point at t is
  // within t * k of the axis, so inside the sphere grown by k times the farthest such t.
  vec3 origin = perPixel.cameraPosition.xyz;
  float t = 0.0;
  float end = perPixel.march.y;
  float radius = perPixel.cameraPosition.w;
  if (radius > 0.0) {
    float grown = radius + k * (length(origin) + radius);
    float b = dot(origin, axis);
    float disc = b * b - (dot(origin, origin) - grown * grown);
    float root = sqrt(max(disc, 0.0));
    t = max(0.0, -b - root);
    end = disc >= 0.0 ? min(end, -b + root) : 0.0;
  }

  int steps = 0;  // DE evaluations
  bool coneOn = perPixel.cameraUp.w != 0.0;
  if (!coneOn) t = 0.0;  // every pixel starts where its own ray enters the sphere
  for (int i = 0; i < u.sizes.z; ++i) {
    if (!coneOn || t >= end) break;
    float d = distanceEstimate(origin + t * axis);
    ++steps;
    float next = (d + t) / (1.0 + spread);
    if (next - t < kHandOver * d) break;
    t = next;
  }
  // The pixels count the cone's evaluations as theirs, shared out (march.comp).
  ivec2 frameBlocks = (u.sizes.xy + FRAC_CONE_BLOCK - 1) / FRAC_CONE_BLOCK;
  if (all(lessThan(block, frameBlocks))) imageStore(coneImage, block, vec4(t, float(steps), 0.0, 0.0));
}
