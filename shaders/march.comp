#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// March pass: sphere-trace one ray per pixel of a tile, for one anti-aliasing sample, and
// write gSurface (gbuffer.glsl) and the sample's hit list (hit_list.glsl), whose hits the surface
// pass (surface.comp) gives their normals, trap values and, in `ao.mode: de`, their AO. A miss's
// AO texels are the renderer's clear value (render/frame_renderer.cpp).
//
// Each invocation marches FRAC_MARCH_RAYS pixels (2 or 4), one above the other, in one loop
// whose DE evaluates all the points at once (distanceEstimatePair, distanceEstimateQuad): the
// DE is one long chain of dependent operations, and a CPU core (lavapipe runs 8 invocations
// per SIMD register) running one chain waits on each result; independent chains fill those
// waits (devils-axis 1280x720: two rays 1.37x faster than one, four 1.12x faster than two,
// the pixels unchanged). Dispatch with render::marchGroupsFor, after the cone pass
// (march_cone.comp), whose image says where each 4x4 block's rays start.
//@include "shared/frame_abi.h"
//@inject MARCH_RAYS
#define FRAC_HIT_LIST_BINDING 4
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

//@include "frame_blocks.glsl"
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D gSurface;
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D coneImage;  // march_cone.comp
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "gbuffer.glsl"
//@include "hit_list.glsl"
//@include "distance.glsl"
//@include "camera.glsl"
//@include "simd_rows.glsl"

// Which block of the tile (8 columns by 8 pairs of rows) this workgroup marches. lavapipe
// hands each of its worker threads one contiguous run of workgroup indices (lp_cs_tpool.c:
// num_iters / num_threads each), so with the identity mapping one thread gets the top of the
// tile and another the bottom, and whoever got the sky idles while the other marches the
// surface. A Weyl sequence (index * stride mod count, stride coprime to count near count /
// golden ratio: push.order.x, render::workGroupStride) is a bijection that spreads every
// contiguous run of indices evenly over the whole tile. The product stays below 2^32 up to
// 65536 workgroups (the default 512-pixel tile has 2048); beyond, identity.
uvec2 scrambledWorkGroup() {
  uvec2 groups = gl_NumWorkGroups.xy;
  uint count = groups.x * groups.y;
  uint index = gl_WorkGroupID.y * groups.x + gl_WorkGroupID.x;
  if (count > 65536u || count < 3u) return gl_WorkGroupID.xy;
  uint block = index * uint(push.order.x) % count;
  return uvec2(block % groups.x, block / groups.x);
}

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
  int budget;        // the steps it may take: max_steps less those of its block's cone
  float coneShare;   // its share of the cone's evaluations (the steps AOV counts them)
  bool hit;
  bool done;
};

// Only the stretch of the ray inside the fractal's bounding sphere (fractal::boundingRadius:
// no hit outside it) is marched, from where the ray enters or where its block's cone handed
// over (march_cone.comp), whichever is later; a ray that misses the sphere is sky at once,
// with no steps.
Ray startRay(vec3 origin, vec3 dir, float maxDistance, ivec2 pixel) {
  Ray r;
  r.dir = dir;
  r.t = 0.0;
  r.end = maxDistance;
  r.previous = 0.0;
  r.stepLength = 0.0;
  r.omega = u.march.w;
  r.steps = 0;
  r.hit = false;
  bool inside = true;
  float radius = perPixel.cameraPosition.w;
  if (radius > 0.0) {
    float b = dot(origin, dir);
    float disc = b * b - (dot(origin, origin) - radius * radius);
    float root = sqrt(max(disc, 0.0));
    inside = disc >= 0.0 && -b + root >= 0.0;
    r.t = max(0.0, -b - root);
    r.end = min(r.end, -b + root);
  }
  ivec2 block = min(pixel, u.sizes.xy - 1) / FRAC_CONE_BLOCK;  // the lower ray of a last odd row is outside
  vec2 cone = imageLoad(coneImage, block).xy;
  ivec2 blockPixels = min(ivec2(FRAC_CONE_BLOCK), u.sizes.xy - block * FRAC_CONE_BLOCK);
  r.t = max(r.t, cone.x);
  r.budget = u.sizes.z - int(cone.y);
  r.coneShare = inside ? cone.y / float(blockPixels.x * blockPixels.y) : 0.0;
  r.done = !inside || r.t >= r.end || r.budget <= 0;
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
  // This invocation's FRAC_MARCH_RAYS pixels (render::marchRaysFor): that many rows of its
  // column of the tile, from row FRAC_MARCH_RAYS * y. Written out for each count, not as an
  // array of rays: lavapipe kept the array in memory (the march 15 % slower than two rays).
  ivec2 cell = ivec2(scrambledWorkGroup() * gl_WorkGroupSize.xy + invocationInGroup());
  ivec2 first = ivec2(cell.x, FRAC_MARCH_RAYS * cell.y);
  if (any(greaterThanEqual(first, push.tile.zw))) return;
  ivec2 pixel = push.tile.xy + first;
  bool hasB = first.y + 1 < push.tile.w;  // a tile's last rows may be fewer than FRAC_MARCH_RAYS
  vec3 origin = perPixel.cameraPosition.xyz;
  float coneFactor = perPixel.march.x;
  float maxDistance = perPixel.march.y;
  Ray a = startRay(origin, primaryRay(vec2(pixel) + push.jitter.xy), maxDistance, pixel);
  Ray b = startRay(origin, primaryRay(vec2(pixel + ivec2(0, 1)) + push.jitter.xy), maxDistance, pixel + ivec2(0, 1));
  b.done = b.done || !hasB;
  // While one ray goes on, the others' chains evaluate points nobody reads. (The step count
  // alone ends each loop, so lavapipe can specialise it on it.)
#if FRAC_MARCH_RAYS == 4
  bool hasC = first.y + 2 < push.tile.w, hasD = first.y + 3 < push.tile.w;
  Ray c = startRay(origin, primaryRay(vec2(pixel + ivec2(0, 2)) + push.jitter.xy), maxDistance, pixel + ivec2(0, 2));
  Ray d = startRay(origin, primaryRay(vec2(pixel + ivec2(0, 3)) + push.jitter.xy), maxDistance, pixel + ivec2(0, 3));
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
  writeSurface(a, pixel);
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
  writeSurface(a, pixel);
  if (hasB) writeSurface(b, pixel + ivec2(0, 1));
#endif
}
