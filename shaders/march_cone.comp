#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Cone pass, before the march: one cone per block of FRAC_CONE_BLOCK x FRAC_CONE_BLOCK pixels
// (cone marching: one coarse ray whose cone holds all of the block's rays) marches the stretch of ray that every pixel of the block shares, and writes where the block's pixels
// may start (coneImage: x the distance t, y the cone's DE evaluations). Most of a frame's
// pixels pass close to a thin fractal and miss it; without this pass each of them takes the
// same dozen long steps through empty space that its neighbours take.
//
// Why it keeps the image: a point of a pixel's ray at distance t lies within t * k of the cone
// axis' point at the same t (k: the largest chord between the axis and the block's rays, whose
// directions all lie in the square the block's corners span). With the DE d_i at the axis
// point c(t_i) and the DE 1-Lipschitz, as the march already assumes of it, the DE at a pixel's
// p(t) is at least d_i - |p(t) - c(t_i)| >= d_i - t k - (t - t_i). The pixel march would stop
// (hit) where its DE falls below t * cone (the pixel cone, march.x); so no pixel stops before
// t_{i+1} = (d_i + t_i) / (1 + k + cone), and the cone steps there. It hands over when its
// step gets small next to the DE (near a surface), or when it leaves the bounding sphere.
// The pixels then march from the hand-over t: their samples lie elsewhere along the ray, so a
// hit lands elsewhere within the hit threshold, as with over-relaxation.
//@include "shared/frame_abi.h"
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

//@include "frame_blocks.glsl"
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D coneImage;
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "distance.glsl"
//@include "camera.glsl"

// The hand-over: when the cone's next step would be less than this share of the DE, the
// pixels' own steps (the whole DE each) are worth more than the cone's shared one.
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
  for (int i = 0; i < u.sizes.z; ++i) {
    if (t >= end) break;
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
