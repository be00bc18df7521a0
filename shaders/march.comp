#version 450
#extension GL_GOOGLE_cpp_style_line_directive : require
// March pass: sphere-trace one ray per pixel of the tile's listed blocks (block_list.glsl), for
// one anti-aliasing sample, and write gSurface (gbuffer.glsl) and the sample's hit list
// (hit_list.glsl), whose hits the surface pass (surface.comp) gives their normals, trap values
// and, in `ao.mode: de`, their AO. The pixels of the blocks not listed read as misses with no
// steps (texels without this sample's stamp, gbuffer.glsl) or get the cone pass's steps share,
// and a miss's AO texels are the renderer's clear value (render/frame_renderer.cpp). Without
// the steps AOV (FRAC_STEPS_AOV 0) a miss writes no texel at all (writeSurface).
//
// Each invocation marches FRAC_MARCH_RAYS pixels (2, 4 or 8) of one block in one loop whose DE
// evaluates all the points at once (distanceEstimatePair, distanceEstimateQuad,
// distanceEstimateOct): the DE is one long chain of dependent operations, and a CPU core
// (lavapipe runs 8 invocations per SIMD register) running one chain waits on each result;
// independent chains fill those waits (the pixels unchanged). Dispatched indirectly over the block list
// (block_list.glsl) of the cone pass (march_cone.comp), whose image says where each 4x4
// block's rays start.
//
// With eight rays an invocation the march comes in parts, two pipelines of this template
// (FRAC_MARCH_PHASE; render::marchesInParts). A SIMD row of 64 rays runs as long as its
// longest ray, and a few long rays (those that graze an edge) would keep most lanes of their
// rows idle. The first part (phase 1) stops after FRAC_MARCH_FIRST_ROUNDS rounds of
// FRAC_MARCH_ROUND_TURNS turns (with FRAC_MARCH_EARLY, after the second round, as soon as
// few of its row's rays still go, up to FRAC_MARCH_FIRST_ROUNDS_EARLY rounds) and saves each
// ray still going, exactly, to a list in the continuation image; the rest parts (phase 2, one
// pipeline dispatched FRAC_MARCH_REST_PARTS times, indirectly over the list before each)
// march them on packed 64 to a row, FRAC_MARCH_REST_TURNS turns each, saving the rays still
// going to the next list, and the last to the end. Every pixel as one march makes it, bit for
// bit (docs/shading.md, "Performance of the march", steps 16, 18, 19 and 21). Phase 0 is the
// one march.
//@include "shared/frame_abi.h"
//@inject MARCH_RAYS
//@inject MARCH_PHASE
//@inject MARCH_EARLY
//@inject SUBGROUP_APPEND
//@inject STEPS_AOV
//@inject GLOW
#if FRAC_MARCH_EARLY || FRAC_SUBGROUP_APPEND
#extension GL_KHR_shader_subgroup_arithmetic : require
#endif
#if FRAC_SUBGROUP_APPEND
#extension GL_KHR_shader_subgroup_ballot : require
#endif
#if FRAC_MARCH_PHASE != 0 && FRAC_MARCH_RAYS != 8
#error "the march comes in parts only with eight rays an invocation"
#endif
// A block's 16 pixels take 16 / FRAC_MARCH_RAYS invocations.
#define FRAC_BLOCK_INVOCATIONS (FRAC_CONE_BLOCK * FRAC_CONE_BLOCK / FRAC_MARCH_RAYS)
layout(local_size_x = FRAC_MARCH_GROUP_BLOCKS * FRAC_BLOCK_INVOCATIONS) in;

//@include "frame_blocks.glsl"
//@inject BINDINGS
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
struct MarchedRay {
  vec3 dir;
  float t;
  float end;         // where the march gives up: max_distance, or where it leaves the bounding sphere
  float previous;    // the DE at the previous accepted sample
  float stepLength;  // the last step taken
  float omega;       // over-relaxation; 1 after a fallback
  int steps;         // this ray's own DE evaluations
  int budget;        // as RayStart's (ray_start.glsl)
  int firstRounds;   // a ray that went on after the first part: that part's rounds (restartSteps)
  float coneShare;   // as RayStart's
  float closest;     // the smallest DE it has seen (FRAC_GLOW: gGlow)
  bool hit;
  bool done;
};

// `cone`, `blockPixels`: the ray's block's cone texel and pixel count, as rayStart takes them.
MarchedRay startRay(CameraRay ray, float maxDistance, vec2 cone, int blockPixels) {
  RayStart start = rayStart(ray.origin, ray.dir, maxDistance, cone, blockPixels);
  MarchedRay r;
  r.dir = ray.dir;
  r.t = start.t;
  r.end = start.end;
  r.previous = 0.0;
  r.stepLength = 0.0;
  r.omega = u.march.w;
  r.steps = 0;
  r.firstRounds = 0;
  r.budget = start.budget;
  r.coneShare = start.coneShare;
  r.closest = infinity();
  r.hit = false;
  r.done = start.done;
  return r;
}

// One step of a ray that is not done, with the DE `dist` at its current t.
void advance(inout MarchedRay r, float dist, float coneFactor) {
  r.steps += 1;
#if FRAC_GLOW
  r.closest = min(r.closest, dist);
#endif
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

// Slots on the hit list and the lists of rays going on: each invocation asks for as many
// consecutive slots as it has hits (rays to save) and gets the first. With FRAC_SUBGROUP_APPEND
// (render: the device has subgroup arithmetic and ballots) one atomic a SIMD row takes the
// row's, and the lanes share them out in lane order; else one a lane. lavapipe runs an atomic
// one lane at a time, and the two threads' atomics on one counter pass its cache line between
// the cores. The lists' order is no one's concern: each hit, each saved ray, is
// taken on by itself. Called by every invocation still running (uniform control flow).
uint reserveHits(uint count) {
  const uint perGroup = uint(FRAC_SURFACE_WORKGROUP * FRAC_SURFACE_HITS);
  uint tileStart = hitList.header[FRAC_HIT_LIST_TILE_START];
#if FRAC_SUBGROUP_APPEND
  uint rowCount = subgroupAdd(count), first = 0u;
  if (subgroupElect() && rowCount > 0u) {
    first = atomicAdd(hitList.header[FRAC_HIT_LIST_COUNT], rowCount);
    uint groups = groupsBegun(first - tileStart, rowCount, perGroup);
    if (groups > 0u) atomicAdd(hitList.header[FRAC_HIT_LIST_GROUPS], groups);
  }
  return subgroupBroadcastFirst(first) + subgroupExclusiveAdd(count);
#else
  uint first = 0u;
  if (count > 0u) {
    first = atomicAdd(hitList.header[FRAC_HIT_LIST_COUNT], count);
    uint groups = groupsBegun(first - tileStart, count, perGroup);
    if (groups > 0u) atomicAdd(hitList.header[FRAC_HIT_LIST_GROUPS], groups);
  }
  return first;
#endif
}

// reserveHits for list `list` of the rays going on (none: -1, no slots).
uint reserveRays(int list, uint count) {
  if (list < 0) return 0u;
  const uint perGroup = uint(FRAC_MARCH_GROUP_RAYS);
#if FRAC_SUBGROUP_APPEND
  uint rowCount = subgroupAdd(count), first = 0u;
  if (subgroupElect() && rowCount > 0u) {
    first = atomicAdd(blockList.header[FRAC_RAY_LIST_COUNT(list)], rowCount);
    uint groups = groupsBegun(first, rowCount, perGroup);
    if (groups > 0u) atomicAdd(blockList.header[FRAC_RAY_LIST_GROUPS(list)], groups);
  }
  return subgroupBroadcastFirst(first) + subgroupExclusiveAdd(count);
#else
  uint first = 0u;
  if (count > 0u) {
    first = atomicAdd(blockList.header[FRAC_RAY_LIST_COUNT(list)], count);
    uint groups = groupsBegun(first, count, perGroup);
    if (groups > 0u) atomicAdd(blockList.header[FRAC_RAY_LIST_GROUPS(list)], groups);
  }
  return first;
#endif
}

// A marched ray's gSurface texel; a hit also goes on the sample's hit list (hit_list.glsl), in
// slot `hitSlot`, the next of the invocation's (reserveHits). A miss writes its texel only for
// the steps AOV (FRAC_STEPS_AOV), the one reader of a miss's steps: without, the texel it leaves
// (an earlier sample's, or the renderer's clear) reads as a miss all the same (gbuffer.glsl), and
// the stores of two thirds of the marched rays are saved (lavapipe stores a texel one lane at a
// time).
void writeSurface(MarchedRay r, ivec2 pixel, inout uint hitSlot) {
#if FRAC_GLOW
  imageStore(gGlow, pixel, vec4(r.closest, 0.0, 0.0, 0.0));  // hit or miss, every marched ray glows
#endif
  if (!r.hit) {  // no gNormal, gTrap: read only where gSurface says hit (gbuffer.glsl)
    if (FRAC_STEPS_AOV == 0) return;
    imageStore(gSurface, pixel, vec4(r.t, infinity(), float(r.steps) + r.coneShare, -float(push.modes.w)));
    return;
  }
  float depth = r.t * dot(r.dir, perPixel.cameraForward.xyz);
  imageStore(gSurface, pixel, vec4(r.t, depth, float(r.steps) + r.coneShare, float(push.modes.w)));
  hitList.pixels[hitSlot++] = packPixel(pixel);
}

#if FRAC_MARCH_PHASE != 0
// A continued ray's texel: its pixel in the tile and the first part's rounds ((x + y *
// FRAC_CONTINUATION_PITCH) * 8 + rounds - 1, exact as a float: tiles are no larger than the
// pitch, a ray goes on after 8 rounds at most), t, the previous DE, and the last step, negative
// once the ray has fallen back to plain steps (omega 1; -0 for a step of 0, so the sign bit
// says it). Its steps follow from those rounds and its list (restartSteps): a ray still going
// after a part took a step in each of its turns; the rest of its state comes from rayStart
// again, as the first part had it. The image is FRAC_CONTINUATION_WIDTH texels wide, a power
// of two: lavapipe divides integers one lane at a time, and the image's own width would have
// cost a division a ray.
ivec2 continuationTexel(int list, uint slot) {
  int firstRow = (list & 1) * (imageSize(continuation).y / 2);
  return ivec2(int(slot % uint(FRAC_CONTINUATION_WIDTH)), firstRow + int(slot / uint(FRAC_CONTINUATION_WIDTH)));
}

// The steps a ray of list `list` has taken: the first part's turns and those of the rest
// parts before the list's.
int restartSteps(int list, int firstRounds) {
  return firstRounds * FRAC_MARCH_ROUND_TURNS + list * FRAC_MARCH_REST_TURNS;
}

// In slot `slot` of list `list`, the next of the invocation's (reserveRays).
void saveRay(MarchedRay r, ivec2 pixel, int list, inout uint slot) {
  ivec2 local = pixel - push.tile.xy;
  float step = r.omega == 1.0 ? -r.stepLength : r.stepLength;
  imageStore(continuation, continuationTexel(list, slot++),
             vec4(float((local.x + local.y * FRAC_CONTINUATION_PITCH) * 8 + r.firstRounds - 1), r.t, r.previous, step));
#if FRAC_GLOW
  imageStore(gGlow, pixel, vec4(r.closest, 0.0, 0.0, 0.0));  // the next part goes on from it (resumeRay)
#endif
}

// Continued ray `slot` of list `list`, or a ray that is done with no pixel past the list's end.
MarchedRay resumeRay(int list, uint slot, float maxDistance, out ivec2 pixel, out bool has) {
  has = slot < blockList.header[FRAC_RAY_LIST_COUNT(list)];
  vec4 saved = imageLoad(continuation, continuationTexel(list, has ? slot : 0u));
  int code = int(saved.x), local = code >> 3;
  pixel = push.tile.xy + ivec2(local & (FRAC_CONTINUATION_PITCH - 1), local / FRAC_CONTINUATION_PITCH);
  ivec2 block = pixel / FRAC_CONE_BLOCK;
  MarchedRay r = startRay(cameraRay(pixel, push.jitter), maxDistance, imageLoad(coneImage, block).xy,
                   framePixelsOfBlock(block));
  r.t = saved.y;
  r.previous = saved.z;
  r.stepLength = abs(saved.w);
  r.omega = floatBitsToUint(saved.w) >= 0x80000000u ? 1.0 : u.march.w;
  r.firstRounds = (code & 7) + 1;
  r.steps = restartSteps(list, r.firstRounds);
#if FRAC_GLOW
  r.closest = imageLoad(gGlow, pixel).x;  // what the parts before saw (saveRay)
#endif
  r.done = !has;
  return r;
}
#endif

// The list this dispatch saves the rays still going to (-1: none, they are done): the first
// part's to list 0, rest part k's (push.modes.z) to list k + 1, the last part none.
int nextList() {
#if FRAC_MARCH_PHASE == 1
  return 0;
#elif FRAC_MARCH_PHASE == 2
  return push.modes.z + 1 < FRAC_MARCH_REST_PARTS ? push.modes.z + 1 : -1;
#else
  return -1;
#endif
}

#if FRAC_MARCH_RAYS == 2
// Up to `turns` turns of two rays, the DE of both points at once (distanceEstimatePair).
void marchPair(inout MarchedRay a, inout MarchedRay b, vec3 origin, float coneFactor, int turns) {
  for (int step = 0; step < turns; ++step) {
    if (a.done && b.done) break;
    vec2 dist = distanceEstimatePair(origin + a.t * a.dir, origin + b.t * b.dir);
    if (!a.done) advance(a, dist.x, coneFactor);
    if (!b.done) advance(b, dist.y, coneFactor);
  }
}
#elif FRAC_MARCH_RAYS == 4
// Up to `turns` turns of four rays, the DE of all four points at once (distanceEstimateQuad).
// While one ray goes on, the others' chains evaluate points nobody reads. (The step count
// alone ends each loop, so lavapipe can specialise it on it.)
void marchQuad(inout MarchedRay a, inout MarchedRay b, inout MarchedRay c, inout MarchedRay d, vec3 origin, float coneFactor, int turns) {
  for (int step = 0; step < turns; ++step) {
    if (a.done && b.done && c.done && d.done) break;
    vec4 dist = distanceEstimateQuad(origin + a.t * a.dir, origin + b.t * b.dir, origin + c.t * c.dir,
                                     origin + d.t * d.dir);
    if (!a.done) advance(a, dist.x, coneFactor);
    if (!b.done) advance(b, dist.y, coneFactor);
    if (!c.done) advance(c, dist.z, coneFactor);
    if (!d.done) advance(d, dist.w, coneFactor);
  }
}
#elif FRAC_MARCH_RAYS == 8
// marchQuad for eight rays, through distanceEstimateOct.
void marchOct(inout MarchedRay a, inout MarchedRay b, inout MarchedRay c, inout MarchedRay d, inout MarchedRay e, inout MarchedRay f, inout MarchedRay g, inout MarchedRay h,
              vec3 origin, float coneFactor, int turns) {
  for (int step = 0; step < turns; ++step) {
    if (a.done && b.done && c.done && d.done && e.done && f.done && g.done && h.done) break;
    vec4 last;
    vec4 dist = distanceEstimateOct(origin + a.t * a.dir, origin + b.t * b.dir, origin + c.t * c.dir,
                                    origin + d.t * d.dir, origin + e.t * e.dir, origin + f.t * f.dir,
                                    origin + g.t * g.dir, origin + h.t * h.dir, last);
    if (!a.done) advance(a, dist.x, coneFactor);
    if (!b.done) advance(b, dist.y, coneFactor);
    if (!c.done) advance(c, dist.z, coneFactor);
    if (!d.done) advance(d, dist.w, coneFactor);
    if (!e.done) advance(e, last.x, coneFactor);
    if (!f.done) advance(f, last.y, coneFactor);
    if (!g.done) advance(g, last.z, coneFactor);
    if (!h.done) advance(h, last.w, coneFactor);
  }
}
#endif

// After the loop: whether a ray of the tile moves on to the next part (still going, and there
// is one), else it writes its texel (finish).
bool goesOn(MarchedRay r, bool has, int next) { return has && !r.done && next >= 0; }

// The slots a ray asks for (reserveRays, reserveHits): one on the next list, or one on the hit list.
void countSlots(MarchedRay r, bool has, int next, inout uint saves, inout uint hits) {
  if (goesOn(r, has, next)) {
    ++saves;
  } else if (has && r.hit) {
    ++hits;
  }
}

// The ray's end of this dispatch, in the next of the invocation's slots.
void finish(MarchedRay r, ivec2 pixel, bool has, int next, inout uint saveSlot, inout uint hitSlot) {
#if FRAC_MARCH_PHASE != 0
  if (goesOn(r, has, next)) {
    saveRay(r, pixel, next, saveSlot);
    return;
  }
#endif
  if (has) writeSurface(r, pixel, hitSlot);
}

#if FRAC_MARCH_PHASE == 1
// The first part's rounds at most (FRAC_MARCH_ROUND_TURNS turns each).
int firstRounds() { return FRAC_MARCH_EARLY != 0 ? FRAC_MARCH_FIRST_ROUNDS_EARLY : FRAC_MARCH_FIRST_ROUNDS; }

// With FRAC_MARCH_EARLY, from the third round on, whether so few of the SIMD row's rays still
// go (half of them at most: 32 of 64 on lavapipe) that the row should leave them to the rest
// parts rather than run on for them. A row of several rays a lane ran as long as its longest
// ray; the first part's fixed turns (FRAC_MARCH_FIRST_ROUNDS rounds) were too many for rows
// whose rays end early and too few for those whose rays go on together (docs/shading.md,
// step 19). The sum is uniform over the subgroup, so the row leaves the loop as one.
bool fewStillGo(MarchedRay a, MarchedRay b, MarchedRay c, MarchedRay d, MarchedRay e, MarchedRay f, MarchedRay g, MarchedRay h) {
#if FRAC_MARCH_EARLY
  int going = int(!a.done) + int(!b.done) + int(!c.done) + int(!d.done) + int(!e.done) + int(!f.done) +
              int(!g.done) + int(!h.done);
  return subgroupAdd(going) <= int(4u * gl_SubgroupSize);  // half the row's rays, eight a lane
#else
  return false;
#endif
}
#endif

void main() {
  // This invocation's block (block_list.glsl) and, in it, its FRAC_MARCH_RAYS pixels
  // (render::marchRaysFor): with two or four, that many rows of one column, from row
  // FRAC_MARCH_RAYS * (lane / 4); with eight, the four rows of two columns. lavapipe runs 8
  // consecutive invocations as the lanes of one SIMD row, and a row runs as long as its slowest
  // lane: so a row is one block (two rays), two (four) or four (eight), rays that all start
  // where their cone handed over, alike (step 9 of docs/shading.md). Pixels outside
  // the tile are not marched (a block that a tile edge cuts is listed by both tiles).
  // One origin for the invocation's rays, the pinhole's (camera.glsl cameraRay): the march
  // loops keep each ray's direction and t only.
  vec3 origin = perPixel.cameraPosition.xyz;
  float coneFactor = perPixel.march.x;
  float maxDistance = perPixel.march.y;
#if FRAC_MARCH_PHASE == 2
  // Eight continued rays of this part's list (push.modes.z), in the order they came.
  int list = push.modes.z;
  uint first = (gl_WorkGroupID.x * gl_WorkGroupSize.x + gl_LocalInvocationIndex) * 8u;
  if (first >= blockList.header[FRAC_RAY_LIST_COUNT(list)]) return;
  ivec2 pixel, pixelB, pixelC, pixelD, pixelE, pixelF, pixelG, pixelH;
  bool hasA, hasB, hasC, hasD, hasE, hasF, hasG, hasH;
  MarchedRay a = resumeRay(list, first, maxDistance, pixel, hasA);
  MarchedRay b = resumeRay(list, first + 1u, maxDistance, pixelB, hasB);
  MarchedRay c = resumeRay(list, first + 2u, maxDistance, pixelC, hasC);
  MarchedRay d = resumeRay(list, first + 3u, maxDistance, pixelD, hasD);
  MarchedRay e = resumeRay(list, first + 4u, maxDistance, pixelE, hasE);
  MarchedRay f = resumeRay(list, first + 5u, maxDistance, pixelF, hasF);
  MarchedRay g = resumeRay(list, first + 6u, maxDistance, pixelG, hasG);
  MarchedRay h = resumeRay(list, first + 7u, maxDistance, pixelH, hasH);
#else
  uint slot = gl_WorkGroupID.x * FRAC_MARCH_GROUP_BLOCKS + gl_LocalInvocationIndex / FRAC_BLOCK_INVOCATIONS;
  if (slot >= blockList.header[FRAC_BLOCK_LIST_COUNT]) return;
  int lane = int(gl_LocalInvocationIndex % FRAC_BLOCK_INVOCATIONS);
  ivec2 block = unpackPixel(blockList.blocks[slot]);
#if FRAC_MARCH_RAYS == 8
  ivec2 pixel = block * FRAC_CONE_BLOCK + ivec2(2 * lane, 0);  // rays a-d its first column, e-h the next
#else
  ivec2 pixel = block * FRAC_CONE_BLOCK + ivec2(lane % FRAC_CONE_BLOCK, (lane / FRAC_CONE_BLOCK) * FRAC_MARCH_RAYS);
#endif
  ivec2 pixelB = pixel + ivec2(0, 1);
  bool hasA = inTile(pixel, push.tile), hasB = inTile(pixelB, push.tile);
  vec2 cone = imageLoad(coneImage, block).xy;
  int blockPixels = framePixelsOfBlock(block);
  MarchedRay a = startRay(cameraRay(pixel, push.jitter), maxDistance, cone, blockPixels);
  MarchedRay b = startRay(cameraRay(pixelB, push.jitter), maxDistance, cone, blockPixels);
  a.done = a.done || !hasA;
  b.done = b.done || !hasB;
#if FRAC_MARCH_RAYS >= 4
  ivec2 pixelC = pixel + ivec2(0, 2), pixelD = pixel + ivec2(0, 3);
  bool hasC = inTile(pixelC, push.tile), hasD = inTile(pixelD, push.tile);
  MarchedRay c = startRay(cameraRay(pixelC, push.jitter), maxDistance, cone, blockPixels);
  MarchedRay d = startRay(cameraRay(pixelD, push.jitter), maxDistance, cone, blockPixels);
  c.done = c.done || !hasC;
  d.done = d.done || !hasD;
#endif
#if FRAC_MARCH_RAYS == 8
  ivec2 pixelE = pixel + ivec2(1, 0), pixelF = pixel + ivec2(1, 1);
  ivec2 pixelG = pixel + ivec2(1, 2), pixelH = pixel + ivec2(1, 3);
  bool hasE = inTile(pixelE, push.tile), hasF = inTile(pixelF, push.tile);
  bool hasG = inTile(pixelG, push.tile), hasH = inTile(pixelH, push.tile);
  MarchedRay e = startRay(cameraRay(pixelE, push.jitter), maxDistance, cone, blockPixels);
  MarchedRay f = startRay(cameraRay(pixelF, push.jitter), maxDistance, cone, blockPixels);
  MarchedRay g = startRay(cameraRay(pixelG, push.jitter), maxDistance, cone, blockPixels);
  MarchedRay h = startRay(cameraRay(pixelH, push.jitter), maxDistance, cone, blockPixels);
  e.done = e.done || !hasE;
  f.done = f.done || !hasF;
  g.done = g.done || !hasG;
  h.done = h.done || !hasH;
#endif
#endif
  const int next = nextList();
#if FRAC_MARCH_PHASE == 1
  // Rounds of turns; a ray still going after the last took a step in each turn of each.
  int rounds = 0;
  for (; rounds < firstRounds(); ++rounds) {
    if (a.done && b.done && c.done && d.done && e.done && f.done && g.done && h.done) break;
    if (rounds >= 2 && fewStillGo(a, b, c, d, e, f, g, h)) break;
    marchOct(a, b, c, d, e, f, g, h, origin, coneFactor, FRAC_MARCH_ROUND_TURNS);
  }
  a.firstRounds = b.firstRounds = c.firstRounds = d.firstRounds = rounds;
  e.firstRounds = f.firstRounds = g.firstRounds = h.firstRounds = rounds;
#elif FRAC_MARCH_PHASE == 2
  marchOct(a, b, c, d, e, f, g, h, origin, coneFactor, next >= 0 ? FRAC_MARCH_REST_TURNS : u.sizes.z);
#else
  int turns = u.sizes.z;
#if FRAC_MARCH_RAYS == 2
  marchPair(a, b, origin, coneFactor, turns);
#elif FRAC_MARCH_RAYS == 4
  marchQuad(a, b, c, d, origin, coneFactor, turns);
#else
  marchOct(a, b, c, d, e, f, g, h, origin, coneFactor, turns);
#endif
#endif
  uint saves = 0u, hits = 0u;
  countSlots(a, hasA, next, saves, hits);
  countSlots(b, hasB, next, saves, hits);
#if FRAC_MARCH_RAYS >= 4
  countSlots(c, hasC, next, saves, hits);
  countSlots(d, hasD, next, saves, hits);
#endif
#if FRAC_MARCH_RAYS == 8
  countSlots(e, hasE, next, saves, hits);
  countSlots(f, hasF, next, saves, hits);
  countSlots(g, hasG, next, saves, hits);
  countSlots(h, hasH, next, saves, hits);
#endif
  uint saveSlot = reserveRays(next, saves), hitSlot = reserveHits(hits);
  finish(a, pixel, hasA, next, saveSlot, hitSlot);
  finish(b, pixelB, hasB, next, saveSlot, hitSlot);
#if FRAC_MARCH_RAYS >= 4
  finish(c, pixelC, hasC, next, saveSlot, hitSlot);
  finish(d, pixelD, hasD, next, saveSlot, hitSlot);
#endif
#if FRAC_MARCH_RAYS == 8
  finish(e, pixelE, hasE, next, saveSlot, hitSlot);
  finish(f, pixelF, hasF, next, saveSlot, hitSlot);
  finish(g, pixelG, hasG, next, saveSlot, hitSlot);
  finish(h, pixelH, hasH, next, saveSlot, hitSlot);
#endif
}
