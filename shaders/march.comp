#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// March pass: sphere-trace one ray per pixel of the tile's listed blocks (block_list.glsl), for
// one anti-aliasing sample, and write gSurface (gbuffer.glsl) and the sample's hit list
// (hit_list.glsl), whose hits the surface pass (surface.comp) gives their normals, trap values
// and, in `ao.mode: de`, their AO. The pixels of the blocks not listed keep the renderer's
// clear of gSurface (or the cone pass's steps share), and a miss's AO texels are the
// renderer's clear value (render/frame_renderer.cpp).
//
// Each invocation marches FRAC_MARCH_RAYS pixels (2 or 4), one above the other, in one loop
// whose DE evaluates all the points at once (distanceEstimatePair, distanceEstimateQuad): the
// DE is one long chain of dependent operations, and a CPU core (lavapipe runs 8 invocations
// per SIMD register) running one chain waits on each result; independent chains fill those
// waits (devils-axis 1280x720: two rays 1.37x faster than one, four 1.12x faster than two,
// the pixels unchanged). Dispatched indirectly over the block list (block_list.glsl) of the
// cone pass (march_cone.comp), whose image says where each 4x4 block's rays start.
//@include "shared/frame_abi.h"
//@inject MARCH_RAYS
#define FRAC_HIT_LIST_BINDING 4
#define FRAC_BLOCK_LIST_BINDING 5
// A block's 16 pixels take 16 / FRAC_MARCH_RAYS invocations.
#define FRAC_BLOCK_INVOCATIONS (FRAC_CONE_BLOCK * FRAC_CONE_BLOCK / FRAC_MARCH_RAYS)
layout(local_size_x = FRAC_MARCH_GROUP_BLOCKS * FRAC_BLOCK_INVOCATIONS) in;

//@include "frame_blocks.glsl"
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D gSurface;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D coneImage;  // march_cone.comp
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "gbuffer.glsl"
//@include "hit_list.glsl"
//@include "distance.glsl"
//@include "camera.glsl"
//@include "ray_start.glsl"
//@include "block_list.glsl"

// One ray's march state. The stop rules of the seed: hit when the DE falls below the pixel
// cone at t; miss beyond max_distance or when the steps run out. Over-relaxed (Keinert et al.
// 2014, "Enhanced Sphere Tracing"): step omega * dist. The DE's sphere around each sample is
// empty, so the relaxed step is safe while consecutive spheres overlap; when they do not (by
// at least the hit threshold, so that a relaxed step never jumps the shell the seed's march
// would stop in), go back to the plain step from the previous sample and march plainly from
// there on. CPU twin: fractal::march.
struct Ray {
  vec3 dir;
  float t;
  float end;         // where the march gives up: max_distance, or where it leaves the bounding sphere
  float previous;    // the DE at the previous accepted sample
  float stepLength;  // the last step taken
  float omega;       // over-relaxation; 1 after a fallback
  int steps;         // this ray's own DE evaluations
  int budget;        // as RayStart's (ray_start.glsl)
  float coneShare;   // as RayStart's
  bool hit;
  bool done;
};

// `cone`, `blockPixels`: the ray's block's cone texel and pixel count, as rayStart takes them.
Ray startRay(vec3 origin, vec3 dir, float maxDistance, vec2 cone, int blockPixels) {
  RayStart start = rayStart(origin, dir, maxDistance, cone, blockPixels);
  Ray r;
  r.dir = dir;
  r.t = start.t;
  r.end = start.end;
  r.previous = 0.0;
  r.stepLength = 0.0;
  r.omega = u.march.w;
  r.steps = 0;
  r.budget = start.budget;
  r.coneShare = start.coneShare;
  r.hit = false;
  r.done = start.done;
  return r;
}

// One step of a ray that is not done, with the DE `dist` at its current t.
void advance(inout Ray r, float dist, float coneFactor) {
  r.steps += 1;
  if (r.omega > 1.0 && dist + r.previous < r.stepLength + r.t * coneFactor) {
    r.t += r.previous - r.stepLength;
    r.stepLength = r.previous;
    r.omega = 1.0;
  } else if (dist < r.t * coneFactor) {
    r.hit = true;
    r.done = true;
    return;
  } else if (r.t + dist > r.end) {  // the miss is decided on the plain step, as the seed's
    r.t += dist;
    r.done = true;
    return;
  } else {
    r.previous = dist;
    r.stepLength = r.omega * dist;
    r.t += r.stepLength;
  }
  r.done = r.steps >= r.budget;  // out of steps: a miss
}

// A marched ray's gSurface texel; a hit also goes on the sample's hit list (hit_list.glsl).
void writeSurface(Ray r, ivec2 pixel) {
  if (!r.hit) {  // no gNormal, gTrap: read only where gSurface says hit (gbuffer.glsl)
    imageStore(gSurface, pixel, vec4(r.t, infinity(), float(r.steps) + r.coneShare, 0.0));
    return;
  }
  float depth = r.t * dot(r.dir, perPixel.cameraForward.xyz);
  imageStore(gSurface, pixel, vec4(r.t, depth, float(r.steps) + r.coneShare, 1.0));
  uint slot = atomicAdd(hitList.header[FRAC_HIT_LIST_COUNT], 1u);
  hitList.pixels[slot] = packPixel(pixel);
  if ((slot - hitList.header[FRAC_HIT_LIST_TILE_START]) % uint(FRAC_SURFACE_WORKGROUP * FRAC_SURFACE_HITS) == 0u)
    atomicAdd(hitList.header[FRAC_HIT_LIST_GROUPS], 1u);
}

void main() {
  // This invocation's block (block_list.glsl) and, in it, its FRAC_MARCH_RAYS pixels
  // (render::marchRaysFor): that many rows of one column, from row FRAC_MARCH_RAYS * (lane / 4).
  // lavapipe runs 8 consecutive invocations as the lanes of one SIMD row, and a row runs as
  // long as its slowest lane: so a row is one block (two rays) or two (four), rays that all
  // start where their cone handed over, alike (step 9 of docs/shading.md, with two rays: the
  // march 126 -> 119 ms against a row of 8 columns by 2 rows, devils-axis 1280x720). Pixels
  // outside the tile are not marched (a block that a tile edge cuts is listed by both tiles).
  uint slot = gl_WorkGroupID.x * FRAC_MARCH_GROUP_BLOCKS + gl_LocalInvocationIndex / FRAC_BLOCK_INVOCATIONS;
  if (slot >= blockList.header[FRAC_BLOCK_LIST_COUNT]) return;
  int lane = int(gl_LocalInvocationIndex % FRAC_BLOCK_INVOCATIONS);
  ivec2 block = unpackPixel(blockList.blocks[slot]);
  ivec2 pixel = block * FRAC_CONE_BLOCK + ivec2(lane % FRAC_CONE_BLOCK, (lane / FRAC_CONE_BLOCK) * FRAC_MARCH_RAYS);
  bool hasA = inTile(pixel, push.tile), hasB = inTile(pixel + ivec2(0, 1), push.tile);
  vec3 origin = perPixel.cameraPosition.xyz;
  float coneFactor = perPixel.march.x;
  float maxDistance = perPixel.march.y;
  vec2 cone = imageLoad(coneImage, block).xy;
  int blockPixels = framePixelsOfBlock(block);
  Ray a = startRay(origin, primaryRay(vec2(pixel) + push.jitter.xy), maxDistance, cone, blockPixels);
  Ray b = startRay(origin, primaryRay(vec2(pixel + ivec2(0, 1)) + push.jitter.xy), maxDistance, cone, blockPixels);
  a.done = a.done || !hasA;
  b.done = b.done || !hasB;
  // While one ray goes on, the others' chains evaluate points nobody reads. (The step count
  // alone ends each loop, so lavapipe can specialise it on it.)
#if FRAC_MARCH_RAYS == 4
  bool hasC = inTile(pixel + ivec2(0, 2), push.tile), hasD = inTile(pixel + ivec2(0, 3), push.tile);
  Ray c = startRay(origin, primaryRay(vec2(pixel + ivec2(0, 2)) + push.jitter.xy), maxDistance, cone, blockPixels);
  Ray d = startRay(origin, primaryRay(vec2(pixel + ivec2(0, 3)) + push.jitter.xy), maxDistance, cone, blockPixels);
  c.done = c.done || !hasC;
  d.done = d.done || !hasD;
  for (int step = 0; step < u.sizes.z; ++step) {
    if (a.done && b.done && c.done && d.done) break;
    vec4 dist = distanceEstimateQuad(origin + a.t * a.dir, origin + b.t * b.dir, origin + c.t * c.dir,
                                     origin + d.t * d.dir);
    if (!a.done) advance(a, dist.x, coneFactor);
    if (!b.done) advance(b, dist.y, coneFactor);
    if (!c.done) advance(c, dist.z, coneFactor);
    if (!d.done) advance(d, dist.w, coneFactor);
  }
  if (hasA) writeSurface(a, pixel);
  if (hasB) writeSurface(b, pixel + ivec2(0, 1));
  if (hasC) writeSurface(c, pixel + ivec2(0, 2));
  if (hasD) writeSurface(d, pixel + ivec2(0, 3));
#else
  for (int step = 0; step < u.sizes.z; ++step) {
    if (a.done && b.done) break;
    vec2 dist = distanceEstimatePair(origin + a.t * a.dir, origin + b.t * b.dir);
    if (!a.done) advance(a, dist.x, coneFactor);
    if (!b.done) advance(b, dist.y, coneFactor);
  }
  if (hasA) writeSurface(a, pixel);
  if (hasB) writeSurface(b, pixel + ivec2(0, 1));
#endif
}
