#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// Cone pass, before each march tile: one cone per block of FRAC_CONE_BLOCK x FRAC_CONE_BLOCK
// pixels (cone marching: one coarse ray whose cone holds all of the block's rays) marches the
// stretch of ray that the block's pixels share, and writes where they may start (coneImage,
// the listed blocks' texels: x the distance t, y the cone's DE evaluations). Most pixels of a
// KIFS frame pass close to a thin fractal and miss it; without this pass each of them took the
// same long steps through empty space as its 15 neighbours (what it saves: docs/shading.md,
// "Performance of the march").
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
//
// Then it lists the blocks the march has to march (block_list.glsl; listOrShare).
//@include "shared/frame_abi.h"
//@inject STEPS_AOV
//@inject CONE_CHAINS
//@inject GLOW
layout(local_size_x = FRAC_WORKGROUP_SIZE, local_size_y = FRAC_WORKGROUP_SIZE) in;

//@include "frame_blocks.glsl"
//@inject BINDINGS
layout(push_constant) uniform PassBlock { PassPush push; };

//@include "gbuffer.glsl"
//@include "distance.glsl"
//@include "camera.glsl"
//@include "simd_rows.glsl"
//@include "ray_start.glsl"
//@include "block_list.glsl"

// The hand-over: when the cone's next step would be less than this share of its DE. Near a
// surface the cone's steps shrink towards nothing while each pixel's own step stays its whole
// DE. 0.5 and 4x4 blocks measured fastest (docs/performance.md, "Figures behind the code").
const float kHandOver = 0.5;

// One block's cone: its axis, its spread (the widest chord to the block's rays plus the pixel
// cone) and how far it has come.
struct Cone {
  vec3 axis;
  float chord;   // the widest chord between the axis and the block's rays
  float spread;
  float t;
  float end;  // where no ray of the block can be inside the bounding sphere any more, or max_distance
  int steps;  // DE evaluations
  bool done;
};

Cone startCone(ivec2 block, bool coneOn) {
  // The block's rays pass through pixel + jitter for its pixels: a square of side BLOCK - 1.
  vec2 first = vec2(block * FRAC_CONE_BLOCK) + push.jitter.xy;
  vec2 last = first + vec2(FRAC_CONE_BLOCK - 1);
  Cone c;
  c.axis = pinholeDirection(0.5 * (first + last));
  float k = 0.0;  // the widest chord: the largest angle to a point of a convex region is at a corner
  k = max(k, distance(c.axis, pinholeDirection(first)));
  k = max(k, distance(c.axis, pinholeDirection(last)));
  k = max(k, distance(c.axis, pinholeDirection(vec2(first.x, last.y))));
  k = max(k, distance(c.axis, pinholeDirection(vec2(last.x, first.y))));
  k *= 1.001;  // rounding of the directions
  c.chord = k;
  c.spread = k + perPixel.march.x;

  // Where a pixel of the block can be inside the bounding sphere: a pixel's point at t is
  // within t * k of the axis, so inside the sphere grown by k times the farthest such t.
  vec3 origin = perPixel.cameraPosition.xyz;
  c.t = 0.0;
  c.end = perPixel.march.y;
  float radius = perPixel.cameraPosition.w;
  if (radius > 0.0) {
    float grown = radius + k * (length(origin) + radius);
    float b = dot(origin, c.axis);
    float disc = b * b - (dot(origin, origin) - grown * grown);
    float root = sqrt(max(disc, 0.0));
    c.t = max(0.0, -b - root);
    c.end = disc >= 0.0 ? min(c.end, -b + root) : 0.0;
  }
  if (!coneOn) c.t = 0.0;  // every pixel starts where its own ray enters the sphere
  c.steps = 0;
  c.done = !coneOn || c.t >= c.end;
  return c;
}

// One step of a cone that is not done, with the DE `d` at its axis point. With glow
// (FRAC_GLOW), it hands over too where the DE falls within the glow's reach, so that each
// pixel's own steps find how close its ray passes (march.comp, gGlow).
void advanceCone(inout Cone c, float d) {
  ++c.steps;
  float next = (d + c.t) / (1.0 + c.spread);
  if (next - c.t < kHandOver * d || (FRAC_GLOW != 0 && d < u.glowReach.x)) {
    c.done = true;
    return;
  }
  c.t = next;
  c.done = c.t >= c.end;
}

// Whether every ray of the block enters the bounding sphere ahead of the camera (rayStart's
// `inside`, ray_start.glsl), so that its pixels' shares need no ray of their own: a ray lies
// within `chord` of the axis, so its line passes the centre within |origin| * chord of the
// axis's line, and dot(origin, dir) is within |origin| * chord of the axis's. With room for
// rounding (1 % of the radius; cameras within 100 radii, beyond which rayStart's
// b * b - (|o|^2 - r^2) loses too much to cancellation); else every pixel asks rayStart.
bool everyRayEnters(Cone c) {
  float radius = perPixel.cameraPosition.w;
  if (radius <= 0.0) return true;  // no sphere: rayStart takes every ray
  vec3 origin = perPixel.cameraPosition.xyz;
  float away = length(origin), spread = away * c.chord;
  if (away < 0.99 * radius - spread) return true;  // inside the sphere: every ray leaves it ahead
  float b = dot(origin, c.axis);
  float pass = sqrt(max(dot(origin, origin) - b * b, 0.0));  // the centre from the axis's line
  return away < 100.0 * radius && pass + spread < 0.99 * radius && b + spread < 0.0;
}

// The block goes on the march's list unless none of its rays can take a step: when its cone
// used up the steps, or went on to where it leaves the bounding sphere grown by the block's
// spread (startCone) or to max_distance, every pixel's ray is past its own end where it starts
// (ray_start.glsl): a pixel's ray lies within t * k of the axis, so it leaves the true sphere
// before the axis leaves the grown one, with room to spare for rounding (k itself is taken
// 0.1 % wide). Else what its pixels' texels read as (an earlier sample's texel, or the
// renderer's clear: a miss, no steps; gbuffer.glsl; its t is read nowhere) is what the march
// would have written, except where a pixel's ray enters the sphere and takes
// its share of the cone's steps (the steps AOV): those texels are written here, when the frame
// has AOVs (FRAC_STEPS_AOV; without, nothing reads a miss's steps; everyRayEnters says when they need no ray each). Loops, not `if`s, keep the
// rows with nothing to write from paying for it: only a loop ends early for a SIMD row
// (block_list.glsl).
bool listed(Cone c) { return push.modes.x != 0 || (c.steps < u.sizes.z && c.t < c.end); }

// The first of `count` consecutive slots of the block list for this invocation's listed blocks
// (one atomic an invocation: a lane's blocks stay together on the list, and the march's SIMD
// row of eight rays a lane takes four consecutive ones, a 2x2 square of them).
uint reserveBlocks(uint count) {
  uint first = 0u;
  if (count > 0u) {
    first = atomicAdd(blockList.header[FRAC_BLOCK_LIST_COUNT], count);
    uint groups = groupsBegun(first, count, uint(FRAC_MARCH_GROUP_BLOCKS));
    if (groups > 0u) atomicAdd(blockList.header[FRAC_BLOCK_LIST_GROUPS], groups);
  }
  return first;
}

// A block of the tile that has handed over: its cone texel, and then its list slot (the next of
// the invocation's) or, with AOVs, its pixels' shares.
void listOrShare(ivec2 block, Cone c, inout uint slot) {
  if (listed(c)) {
    blockList.blocks[slot++] = packPixel(block);
    return;
  }
  if (FRAC_STEPS_AOV == 0) return;
  vec2 cone = vec2(c.t, float(c.steps));
  int blockPixels = framePixelsOfBlock(block);
  // Every ray enters: each pixel its share, as rayStart works it out (t is a miss's, read nowhere).
  bool entering = everyRayEnters(c);
  float share = cone.y / float(blockPixels);
  for (int i = 0; i < FRAC_CONE_BLOCK * FRAC_CONE_BLOCK && c.steps > 0 && entering; ++i) {
    ivec2 pixel = block * FRAC_CONE_BLOCK + ivec2(i % FRAC_CONE_BLOCK, i / FRAC_CONE_BLOCK);
    if (inTile(pixel, push.tile)) imageStore(gSurface, pixel, vec4(0.0, infinity(), share, -float(push.modes.w)));
  }
  for (int i = 0; i < FRAC_CONE_BLOCK * FRAC_CONE_BLOCK && c.steps > 0 && !entering; ++i) {
    ivec2 pixel = block * FRAC_CONE_BLOCK + ivec2(i % FRAC_CONE_BLOCK, i / FRAC_CONE_BLOCK);
    CameraRay ray = cameraRay(pixel, push.jitter);
    RayStart start = rayStart(ray.origin, ray.dir, perPixel.march.y, cone, blockPixels);
    if (start.coneShare > 0.0 && inTile(pixel, push.tile))
      imageStore(gSurface, pixel, vec4(start.t, infinity(), start.coneShare, -float(push.modes.w)));
  }
}

// The cone of block `first + offset`, done at once where the block lies beyond `lastBlock`.
Cone startConeAt(ivec2 first, ivec2 offset, ivec2 lastBlock, bool coneOn, out ivec2 block, out bool has) {
  block = first + offset;
  has = all(lessThanEqual(block, lastBlock));
  Cone c = startCone(block, coneOn);
  c.done = c.done || !has;
  return c;
}

// A listed block's cone texel, for the march (the pixels count its evaluations as theirs,
// shared out: march.comp), and whether it asks for a slot on the list. Nothing reads the texel
// of a block that is not listed (listOrShare works from the cone itself).
uint storeCone(ivec2 block, bool has, Cone c) {
  bool listing = has && listed(c);
  if (listing) imageStore(coneImage, block, vec4(c.t, float(c.steps), 0.0, 0.0));
  return uint(listing);
}

void main() {
  // The blocks this tile's pixels fall in (the blocks are the frame's; a block a tile edge
  // cuts is marched by both tiles, alike). Each invocation marches FRAC_CONE_CHAINS of them
  // (render::coneChainsFor): where the march takes eight rays (a CPU device with enough work
  // planned) eight, two columns of four, with distanceEstimateOct, as march.comp marches eight
  // pixels (eight dependency chains), their order a-h 2x2 squares, the top one first, the order they take
  // on the list; else two, one above the other, with distanceEstimatePair.
  ivec2 firstBlock = push.tile.xy / FRAC_CONE_BLOCK;
  ivec2 lastBlock = (push.tile.xy + push.tile.zw - 1) / FRAC_CONE_BLOCK;
  ivec2 cell = ivec2(gl_WorkGroupID.xy * gl_WorkGroupSize.xy + invocationInGroup());
  ivec2 first = firstBlock + cell * (FRAC_CONE_CHAINS == 8 ? ivec2(2, 4) : ivec2(1, 2));
  if (any(greaterThan(first, lastBlock))) return;
  bool coneOn = perPixel.cameraUp.w != 0.0;
  vec3 origin = perPixel.cameraPosition.xyz;
#if FRAC_CONE_CHAINS == 2
  ivec2 blockA, blockB;
  bool hasA, hasB;
  Cone a = startConeAt(first, ivec2(0, 0), lastBlock, coneOn, blockA, hasA);
  Cone b = startConeAt(first, ivec2(0, 1), lastBlock, coneOn, blockB, hasB);
  for (int i = 0; i < u.sizes.z; ++i) {
    if (a.done && b.done) break;
    vec2 dist = distanceEstimatePair(origin + a.t * a.axis, origin + b.t * b.axis);
    if (!a.done) advanceCone(a, dist.x);
    if (!b.done) advanceCone(b, dist.y);
  }
  uint slot = reserveBlocks(storeCone(blockA, hasA, a) + storeCone(blockB, hasB, b));
  if (hasA) listOrShare(blockA, a, slot);
  if (hasB) listOrShare(blockB, b, slot);
#else
  ivec2 blockA, blockB, blockC, blockD, blockE, blockF, blockG, blockH;
  bool hasA, hasB, hasC, hasD, hasE, hasF, hasG, hasH;
  Cone a = startConeAt(first, ivec2(0, 0), lastBlock, coneOn, blockA, hasA);
  Cone b = startConeAt(first, ivec2(1, 0), lastBlock, coneOn, blockB, hasB);
  Cone c = startConeAt(first, ivec2(0, 1), lastBlock, coneOn, blockC, hasC);
  Cone d = startConeAt(first, ivec2(1, 1), lastBlock, coneOn, blockD, hasD);
  Cone e = startConeAt(first, ivec2(0, 2), lastBlock, coneOn, blockE, hasE);
  Cone f = startConeAt(first, ivec2(1, 2), lastBlock, coneOn, blockF, hasF);
  Cone g = startConeAt(first, ivec2(0, 3), lastBlock, coneOn, blockG, hasG);
  Cone h = startConeAt(first, ivec2(1, 3), lastBlock, coneOn, blockH, hasH);
  for (int i = 0; i < u.sizes.z; ++i) {
    if (a.done && b.done && c.done && d.done && e.done && f.done && g.done && h.done) break;
    vec4 last;
    vec4 dist = distanceEstimateOct(origin + a.t * a.axis, origin + b.t * b.axis, origin + c.t * c.axis,
                                    origin + d.t * d.axis, origin + e.t * e.axis, origin + f.t * f.axis,
                                    origin + g.t * g.axis, origin + h.t * h.axis, last);
    if (!a.done) advanceCone(a, dist.x);
    if (!b.done) advanceCone(b, dist.y);
    if (!c.done) advanceCone(c, dist.z);
    if (!d.done) advanceCone(d, dist.w);
    if (!e.done) advanceCone(e, last.x);
    if (!f.done) advanceCone(f, last.y);
    if (!g.done) advanceCone(g, last.z);
    if (!h.done) advanceCone(h, last.w);
  }
  uint count = storeCone(blockA, hasA, a) + storeCone(blockB, hasB, b) + storeCone(blockC, hasC, c) +
               storeCone(blockD, hasD, d) + storeCone(blockE, hasE, e) + storeCone(blockF, hasF, f) +
               storeCone(blockG, hasG, g) + storeCone(blockH, hasH, h);
  uint slot = reserveBlocks(count);
  if (hasA) listOrShare(blockA, a, slot);
  if (hasB) listOrShare(blockB, b, slot);
  if (hasC) listOrShare(blockC, c, slot);
  if (hasD) listOrShare(blockD, d, slot);
  if (hasE) listOrShare(blockE, e, slot);
  if (hasF) listOrShare(blockF, f, slot);
  if (hasG) listOrShare(blockG, g, slot);
  if (hasH) listOrShare(blockH, h, slot);
#endif
}
